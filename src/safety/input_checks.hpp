#pragma once
// Validity of each StepInput source (pure functions; freshness is judged by the monitor).
#include "walkmate/control/step_io.hpp"
#include "walkmate/safety/safety_config.hpp"

namespace walkmate::safety {

/// Pose and velocity finite, velocity within the plausible range.
bool odometry_valid(const SafetyConfig& c, const Pose2& pose, const Twist2& velocity) noexcept;
/// The expected beam count; every range >= 0 (NaN, negative and -inf are invalid, +inf is
/// "no return").
bool laser_valid(const LaserFrame& f, int expected_beams) noexcept;
bool sonar_valid(const SonarReading& s) noexcept;
/// Every joint: angles finite and within the URDF range plus margin, current finite and within
/// [0, max_current_a] (the shunt reports an absolute value), temperature plausible, status 0..3.
bool joints_valid(const SafetyConfig& c, const JointSignals& j) noexcept;

}  // namespace walkmate::safety
