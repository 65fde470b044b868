#pragma once
// Follow mode's approach limit (FollowerConfig::approach_time_s), after Nav2's collision
// monitor "approach" model. The blend weighs only the nearest obstacle, so among passers-by and
// clutter it could drive at walking pace toward the second nearest. Along the command's
// direction the footprint must have free travel, in the local clearance map, for
//   stop_distance + v T + v^2 / (2 max_accel);
// a shorter lane scales the command's linear part down to the speed whose zone that lane is
// (its direction kept: the blend's choice of where to go stands; the safety layer then
// decelerates to it within the limits).
#include <cmath>

#include "walkmate/clearance/local_clearance_map.hpp"
#include "walkmate/core/geometry.hpp"

namespace walkmate {

/// The lane (m) a base at speed v needs to react for T and then brake at a, plus the stop
/// distance: stop_distance + v T + v^2 / (2 a). The stop zone and the approach limit share it.
inline double stopping_zone_m(double v, double T, double stop_distance_m, double max_accel_mps2) noexcept {
  return stop_distance_m + v * T + v * v / (2.0 * max_accel_mps2);
}

/// Its inverse: the speed v whose zone beyond the stop distance is `room` (m, >= 0),
/// v T + v^2 / (2 a) = room. The approach limit and the blind-lead limit share it.
inline double speed_for_room_mps(double room, double T, double max_accel_mps2) noexcept {
  return max_accel_mps2 * (-T + std::sqrt(T * T + 2.0 * room / max_accel_mps2));
}

/// Scales `proposed` (base frame) in place; true when it did. T <= 0 switches it off.
/// noexcept and allocation-free (one footprint sweep).
bool approach_limited(Twist2& proposed, double T, const LocalClearanceMap& clearance, double stop_distance_m,
                      double max_accel_mps2, const Pose2& map_T_base) noexcept;

}  // namespace walkmate
