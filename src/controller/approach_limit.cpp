#include "controller/approach_limit.hpp"

#include <algorithm>
#include <cmath>

namespace walkmate {

bool approach_limited(Twist2& proposed, double T, const LocalClearanceMap& clearance, double stop_distance_m,
                      double max_accel_mps2, const Pose2& map_T_base) noexcept {
  const double v = norm(proposed.linear());
  if (!(T > 0.0) || !(v > 1e-3) || !(max_accel_mps2 > 0.0)) return false;
  const double a = max_accel_mps2, d0 = stop_distance_m;
  const double zone = stopping_zone_m(v, T, d0, a);
  const SweepResult lane = clearance.sweep(map_T_base, proposed.linear(), DirectionFrame::base, zone);
  if (!lane.hit || lane.distance >= zone) return false;
  const double allowed = speed_for_room_mps(std::max(0.0, lane.distance - d0), T, a);
  const double k = std::clamp(allowed / v, 0.0, 1.0);
  proposed.vx *= k;
  proposed.vy *= k;
  return true;
}

}  // namespace walkmate
