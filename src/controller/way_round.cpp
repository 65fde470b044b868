#include "controller/way_round.hpp"

#include <algorithm>

#include "controller/approach_limit.hpp"

namespace walkmate {

bool way_round_opens(const LocalClearanceMap& clearance, const PlannerConfig& pc, const Pose2& map_T_base,
                     const Twist2& u_h, const Twist2& u_c, bool corridor_valid) noexcept {
  constexpr double kObstacleRadiusM = 0.15;  // the hits around the lane's contact point (as the stop zone)
  if (!corridor_valid || !(norm(u_c.linear()) > 1e-3) || !(norm(u_h.linear()) > 1e-3)) return false;
  // A corridor that turns back on the push is a detour the person did not ask for, not a way round.
  if (dot(u_c.linear(), u_h.linear()) <= 0.0) return false;
  const auto zone_for = [&](const Twist2& t) {
    const double v = std::min(pc.limits.max_speed, norm(t.linear()));
    return stopping_zone_m(v, pc.control.stop_zone_time_s, pc.control.stop_distance_m, pc.limits.max_accel);
  };
  const SweepResult pushed = clearance.sweep_unmapped(map_T_base, u_h.linear(), DirectionFrame::base, zone_for(u_h));
  if (!pushed.hit || clearance.unmapped_age(pushed.obstacle_point, kObstacleRadiusM) < kStaticObstacleS) return false;
  return !clearance.sweep_unmapped(map_T_base, u_c.linear(), DirectionFrame::base, zone_for(u_c)).hit;
}

}  // namespace walkmate
