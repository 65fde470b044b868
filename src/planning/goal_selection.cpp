#include "planning/goal_selection.hpp"

#include <algorithm>
#include <cmath>

#include "walkmate/planning/path_planner.hpp"

namespace walkmate::planning_detail {

template <class Field>
bool snap_lookahead(const Field& field, double required, Vec2 from, Vec2 direction, double distance,
                    double snap_radius, Vec2& goal) noexcept {
  const Vec2 g = from + direction * distance;
  if (field.distance(g) >= required) {
    goal = g;
    return true;
  }
  const double res = field.resolution();
  for (double r = res; r <= snap_radius + 1e-9; r += res) {
    // Points on the ring at about one cell apart; the first clear one closest to the ray wins.
    const int n = std::max(8, static_cast<int>(std::ceil(2.0 * kPi * r / res)));
    const double base = std::atan2(direction.y, direction.x);
    for (int k = 0; k < n; ++k) {
      // Alternate sides of the ray (0, +1, -1, +2, ...) so the snap prefers points along it.
      const int j = (k + 1) / 2 * (k % 2 == 0 ? -1 : 1);
      const double a = base + 2.0 * kPi * j / n;
      const Vec2 p = g + Vec2{std::cos(a), std::sin(a)} * r;
      if (field.distance(p) >= required) {
        goal = p;
        return true;
      }
    }
  }
  return false;
}

template <class Field>
double ray_free_distance(const Field& field, double required, Vec2 from, Vec2 direction,
                         double distance) noexcept {
  const double step = 0.25 * field.resolution();
  double t = 0.0;
  if (field.distance(from) < required) return 0.0;
  while (t < distance) {
    const double next = std::min(distance, t + step);
    if (field.distance(from + direction * next) < required) break;
    t = next;
  }
  return t;
}

template bool snap_lookahead<DistanceField>(const DistanceField&, double, Vec2, Vec2, double, double, Vec2&) noexcept;
template bool snap_lookahead<PathPlanner>(const PathPlanner&, double, Vec2, Vec2, double, double, Vec2&) noexcept;
template double ray_free_distance<DistanceField>(const DistanceField&, double, Vec2, Vec2, double) noexcept;
template double ray_free_distance<PathPlanner>(const PathPlanner&, double, Vec2, Vec2, double) noexcept;

}  // namespace walkmate::planning_detail
