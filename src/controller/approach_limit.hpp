#pragma once
// Follow mode's approach limit (FollowerConfig::approach_time_s), after Nav2's collision
// monitor "approach" model. The blend weighs only the nearest obstacle, so among passers-by and
// clutter it could drive at walking pace toward the second nearest. Along the command's
// direction the footprint must have free travel, in the local clearance map, for
//   stop_distance + v T + v^2 / (2 max_accel);
// a shorter lane scales the command's linear part down to the speed whose zone that lane is
// (its direction kept: the blend's choice of where to go stands; the safety layer then
// decelerates to it within the limits).
#include "core/braking.hpp"
#include "walkmate/clearance/local_clearance_map.hpp"
#include "walkmate/core/geometry.hpp"

namespace walkmate {

/// Scales `proposed` (base frame) in place; true when it did. T <= 0 switches it off.
/// noexcept and allocation-free (one footprint sweep).
bool approach_limited(Twist2& proposed, double T, const LocalClearanceMap& clearance, double stop_distance_m,
                      double max_accel_mps2, const Pose2& map_T_base) noexcept;

}  // namespace walkmate
