#include "controller/way_round.hpp"

namespace walkmate {

namespace {
// The footprint translating at the base's heading along the corridor from the base (toward each
// point after its projection pr) for `reach` of path: blocked when it sweeps an unmapped
// obstacle; unseen (with the first such point) when a path point farther than `seen_from` lies
// outside every laser's view.
WayRound corridor_lane(const LocalClearanceMap& clearance, const Corridor& corridor, const CorridorProjection& pr,
                       const Pose2& map_T_base, double reach, double seen_from) noexcept {
  constexpr double kStepM = 0.1;
  Vec2 from = map_T_base.position();
  double done = 0.0;
  for (std::size_t i = pr.segment + 1; i < corridor.size && done < reach; ++i) {
    const Vec2 stretch = corridor.points[i].pose.position() - from;
    const double length = norm(stretch);
    if (!(length > 1e-6)) continue;
    const Vec2 along = stretch / length;
    const double l = std::min(length, reach - done);
    if (clearance.sweep_unmapped(Pose2{from.x, from.y, map_T_base.yaw}, along, DirectionFrame::map, l).hit) return {};
    for (double t = 0.0; t <= l; t += kStepM) {
      const Vec2 p = from + along * t;
      if (done + t >= seen_from && !clearance.in_laser_view(p)) return {WayRound::unseen, p};
    }
    from = from + along * l;
    done += l;
  }
  return {WayRound::opens, {}};
}
}  // namespace

WayRound way_round(const LocalClearanceMap& clearance, const PlannerConfig& pc, const Pose2& map_T_base,
                   double clearance_m, const Twist2& u_h, const Twist2& u_c, const Corridor* corridor,
                   const CorridorProjection& pr) noexcept {
  if (corridor == nullptr || corridor->size < 2 || !(norm(u_c.linear()) > 1e-3) || !(norm(u_h.linear()) > 1e-3)) return {};
  // A corridor that turns back on the push is a detour the person did not ask for, not a way round.
  if (dot(u_c.linear(), u_h.linear()) <= 0.0) return {};
  const SweepResult pushed =
      clearance.sweep_unmapped(map_T_base, u_h.linear(), DirectionFrame::base, stop_zone_lane_m(pc, norm(u_h.linear())));
  if (!pushed.hit || clearance.unmapped_held_s(pushed.obstacle_point, kStopZoneObstacleRadiusM) < kStaticObstacleS) return {};
  // Inside the stop distance the blend's rules for leaving move the base, not a way round:
  // squeezed against a person who stood, the base was led along them into a touch.
  if (clearance_m < pc.control.stop_distance_m) return {};
  const double to_obstacle = norm(pushed.obstacle_point - map_T_base.position());
  return corridor_lane(clearance, *corridor, pr, map_T_base, to_obstacle + stop_zone_lane_m(pc, norm(u_c.linear())),
                       to_obstacle);
}

}  // namespace walkmate
