#include "planning/corridor_builder.hpp"

#include <algorithm>
#include <cmath>

#include "walkmate/planning/path_planner.hpp"

namespace walkmate::planning_detail {

template <class Field>
void build_corridor(const std::vector<Pose2>& path, const Field& field, double circumscribed,
                    const PlanningConfig& config, Corridor& out) {
  out.size = 0;
  out.length = 0.0;
  if (path.empty()) return;
  double total = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) total += norm(path[i].position() - path[i - 1].position());
  const std::size_t cap = Corridor::kCapacity;
  // Vertices always stay (dropping one would cut a corner the planner validated); the in-between
  // samples share what is left of the capacity.
  const double room = static_cast<double>(cap > path.size() ? cap - path.size() : 1);
  const double spacing = std::max(config.corridor_spacing, total / room);
  const auto push = [&](const Pose2& p, double s) {
    if (out.size >= cap) return false;
    CorridorPoint& q = out.points[out.size++];
    q.pose = p;
    q.s = s;
    q.free_radius = field.distance(p.position());
    q.lateral_tolerance = std::max(0.0, q.free_radius - circumscribed - config.safety_margin);
    return true;
  };
  double s = 0.0;
  push(path.front(), 0.0);
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Pose2 a = path[i - 1], b = path[i];
    const double len = norm(b.position() - a.position());
    const int n = std::max(1, static_cast<int>(std::ceil(len / spacing)));
    bool ok = true;
    for (int k = 1; k <= n && ok; ++k) {
      const double t = static_cast<double>(k) / n;
      const Vec2 p = a.position() + (b.position() - a.position()) * t;
      ok = push({p.x, p.y, wrap_angle(a.yaw + wrap_angle(b.yaw - a.yaw) * t)}, s + len * t);
    }
    if (!ok) break;
    s += len;
  }
  out.length = out.points[out.size - 1].s;
  out.carrot_distance = config.carrot_distance;
  out.yaw_gain = config.yaw_gain;
  out.max_yaw_rate = config.max_yaw_rate;
  out.slow_down_distance = config.slow_down_distance;
}

template void build_corridor<DistanceField>(const std::vector<Pose2>&, const DistanceField&, double,
                                            const PlanningConfig&, Corridor&);
template void build_corridor<PathPlanner>(const std::vector<Pose2>&, const PathPlanner&, double,
                                          const PlanningConfig&, Corridor&);

bool box_touches_corridor(const Corridor& c, Vec2 lo, Vec2 hi, double circumscribed) noexcept {
  if (lo.x > hi.x || lo.y > hi.y) return true;  // "changed everywhere"
  for (std::size_t i = 0; i < c.size; ++i) {
    const Vec2 p = c.points[i].pose.position();
    const double r = c.points[i].free_radius + circumscribed;
    const double dx = std::max({lo.x - p.x, 0.0, p.x - hi.x}), dy = std::max({lo.y - p.y, 0.0, p.y - hi.y});
    if (dx * dx + dy * dy <= r * r) return true;
  }
  return false;
}

}  // namespace walkmate::planning_detail
