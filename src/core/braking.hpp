#pragma once
// The stopping lane and its inverse, shared by every guard that bounds a speed by the room ahead
// (the stop zone, the approach and blind-lead limits, the way round, the follow law's proxemic
// rule, the proxemic guard's wall limit): one formula for how far a base needs to stop.
#include <cmath>

namespace walkmate {

/// The lane (m) a base at speed v needs to react for T and then brake at a, plus the stop
/// distance: stop_distance + v T + v^2 / (2 a).
inline double stopping_zone_m(double v, double T, double stop_distance_m, double max_accel_mps2) noexcept {
  return stop_distance_m + v * T + v * v / (2.0 * max_accel_mps2);
}

/// Its inverse: the speed v whose zone beyond the stop distance is `room` (m, >= 0),
/// v T + v^2 / (2 a) = room (T = 0: the speed it can brake from within `room`).
inline double speed_for_room_mps(double room, double T, double max_accel_mps2) noexcept {
  return max_accel_mps2 * (-T + std::sqrt(T * T + 2.0 * room / max_accel_mps2));
}

}  // namespace walkmate
