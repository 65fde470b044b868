#include "controller/corridor_lane.hpp"

#include <algorithm>
#include <cmath>

#include "core/braking.hpp"

namespace walkmate {

bool corridor_lane_clear(const LocalClearanceMap& clearance, const Pose2& map_T_base, const Twist2& u_c,
                         double pushed_speed_mps, double T, double stop_distance_m, double max_accel_mps2) noexcept {
  const double v = norm(u_c.linear());
  if (!(v > 1e-3) || !(T > 0.0) || !(max_accel_mps2 > 0.0) || !std::isfinite(pushed_speed_mps)) return false;
  const double zone = stopping_zone_m(std::max(v, pushed_speed_mps), T, stop_distance_m, max_accel_mps2);
  const SweepResult lane = clearance.sweep(map_T_base, u_c.linear(), DirectionFrame::base, zone);
  return !lane.hit || lane.distance >= zone;
}

}  // namespace walkmate
