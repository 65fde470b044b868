#include "controller/way_round.hpp"

namespace walkmate {

bool way_round_opens(const LocalClearanceMap& clearance, const PlannerConfig& pc, const Pose2& map_T_base,
                     const Twist2& u_h, const Twist2& u_c, bool corridor_valid) noexcept {
  if (!corridor_valid || !(norm(u_c.linear()) > 1e-3) || !(norm(u_h.linear()) > 1e-3)) return false;
  // A corridor that turns back on the push is a detour the person did not ask for, not a way round.
  if (dot(u_c.linear(), u_h.linear()) <= 0.0) return false;
  const SweepResult pushed =
      clearance.sweep_unmapped(map_T_base, u_h.linear(), DirectionFrame::base, stop_zone_lane_m(pc, norm(u_h.linear())));
  if (!pushed.hit || clearance.unmapped_age(pushed.obstacle_point, kStopZoneObstacleRadiusM) < kStaticObstacleS) return false;
  return !clearance.sweep_unmapped(map_T_base, u_c.linear(), DirectionFrame::base, stop_zone_lane_m(pc, norm(u_c.linear())))
              .hit;
}

}  // namespace walkmate
