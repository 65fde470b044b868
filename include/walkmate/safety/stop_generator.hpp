#pragma once
// The stop command: from the last command toward zero as fast as the limits allow, never
// faster (an abrupt stop can unbalance a person leaning on the robot) and never past zero.
#include "walkmate/core/geometry.hpp"
#include "walkmate/core/limits.hpp"

namespace walkmate {

/// One cycle of deceleration: the planar velocity shrinks along its direction by at most
/// max_accel * dt, the yaw rate by at most max_alpha * dt. dt <= 0 or non-finite keeps `from`;
/// a non-finite `from` gives zero (nothing better is known).
Twist2 decelerate(const Twist2& from, const MotionLimits& limits, double dt) noexcept;

/// Cycles (of dt) a stop from `from` takes at the limits.
int cycles_to_stop(const Twist2& from, const MotionLimits& limits, double dt) noexcept;

}  // namespace walkmate
