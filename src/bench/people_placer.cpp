#include "bench/people_placer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace walkmate::bench {

namespace {

constexpr double kRadius = 0.25;           // a pedestrian's body (m)
constexpr double kWallClearance = 0.3;     // their walk keeps this from the walls (m)
constexpr double kStartDelay = 2.0;        // the user sets off about this long after t = 0 (s)
// Free width (m) where an oncoming walker and the robot pass side by side: the walker's body,
// the shell's width (0.47 m) and 0.3 m to spare on each side of each.
constexpr double kPassingWidth = 2.0;

Vec2 left_normal(Vec2 d) { return {-d.y, d.x}; }

// Waypoints of a walk through points at speed v from time t0 (holding before t0).
std::vector<TimedWaypoint> timed(const std::vector<Vec2>& points, double v, double t0) {
  std::vector<TimedWaypoint> w;
  double t = t0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i > 0) t += std::max(0.1, norm(points[i] - points[i - 1]) / v);
    w.push_back({points[i].x, points[i].y, t});
  }
  return w;
}

bool walk_clear(const MapSpace& space, const std::vector<Vec2>& points) {
  for (std::size_t i = 1; i < points.size(); ++i) {
    if (!space.segment_clear(points[i - 1], points[i], kWallClearance)) return false;
  }
  return true;
}

// Stretches [from, to] of the route (arc lengths) where the way is at least `width` wide.
std::vector<std::pair<double, double>> wide_stretches(const MapSpace& space, const std::vector<Vec2>& poly,
                                                      double width) {
  std::vector<std::pair<double, double>> out;
  const double length = polyline_length(poly);
  double begin = -1.0;
  for (double s = 0.0;; s = std::min(length, s + 0.25)) {
    const PolylinePoint at = point_along(poly, s);
    const Vec2 n = left_normal(at.direction);
    const bool wide = space.free_run(at.position, n, 0.05, width) + space.free_run(at.position, -n, 0.05, width) >= width;
    if (wide && begin < 0.0) begin = s;
    if ((!wide || s >= length) && begin >= 0.0) {
      out.emplace_back(begin, s);
      begin = -1.0;
    }
    if (s >= length) break;
  }
  return out;
}

std::optional<PlacedPerson> oncoming(const MapSpace& space, GeneratorRng& rng, const SampledRoute& route,
                                     bool close) {
  const std::vector<Vec2> poly = route.polyline();
  // Only where the way is wide enough for the walker and the robot side by side: a walker who
  // never gives way would leave the robot no way past in a doorway.
  std::vector<std::pair<double, double>> stretches;
  for (const auto& st : wide_stretches(space, poly, kPassingWidth)) {
    if (st.second - st.first >= 5.0) stretches.push_back(st);
  }
  if (stretches.empty()) return std::nullopt;
  const auto [lo, hi] = rng.pick(stretches);
  const double from = std::min(hi, lo + rng.uniform(8.0, 16.0));
  const double side = rng.chance(0.5) ? 1.0 : -1.0;
  // Keeping to one side, as people do, leaves the robot the other; `close` passes near the line.
  const double offset = side * (close ? rng.uniform(0.45, 0.7) : rng.uniform(0.6, 1.0));
  // Back along the route from `from` to the stretch's start (and 3 m past the walk's start when
  // the stretch begins there), offset to the route's left by `offset` (right when negative), or
  // less where a corner leaves less room. The walker then stands aside there.
  const Vec2 d0 = normalized(poly[1] - poly[0]);
  const double past = lo > 0.0 ? 0.0 : std::min(3.0, space.free_run(poly[0], -d0, kWallClearance, 3.0));
  std::vector<Vec2> dense;
  for (double s = from; s > lo - past - 1e-9; s -= 0.5) {
    const PolylinePoint at = s >= 0.0 ? point_along(poly, s) : PolylinePoint{poly[0] + d0 * s, d0};
    const Vec2 n = left_normal(at.direction) * (offset >= 0.0 ? 1.0 : -1.0);
    // A little more room than the check below asks, for the straight steps between samples.
    const double room = space.free_run(at.position, n, kWallClearance + 0.1, std::fabs(offset));
    dense.push_back(at.position + n * std::min(std::fabs(offset), room));
  }
  // Only the points where the walk bends.
  std::vector<Vec2> path{dense.front()};
  for (std::size_t i = 1; i + 1 < dense.size(); ++i) {
    const Vec2 d = normalized(dense[i + 1] - path.back());
    if (std::fabs(cross(d, dense[i] - path.back())) > 0.02) path.push_back(dense[i]);
  }
  if (dense.size() > 1) path.push_back(dense.back());
  if (path.size() < 2 || !walk_clear(space, path)) return std::nullopt;
  const double v = rng.uniform(0.6, 1.2);
  const double t0 = rng.uniform(0.0, 8.0);
  PlacedPerson p;
  p.obstacle.type = ObstacleSpec::Type::moving;
  p.obstacle.radius = kRadius;
  p.obstacle.waypoints = timed(path, v, t0);
  char line[200];
  std::snprintf(line, sizeof line,
                "a pedestrian walks the route toward the robot from %.1f to %.1f m along it at %.2f m/s from t = %.1f s, "
                "up to %.2f m %s its line",
                from, lo, v, t0, std::fabs(offset), offset >= 0 ? "left of" : "right of");
  p.note = line;
  return p;
}

std::optional<PlacedPerson> crossing(const MapSpace& space, GeneratorRng& rng, const SampledRoute& route,
                                     double user_speed) {
  const std::vector<Vec2> poly = route.polyline();
  const double length = polyline_length(poly);
  for (int attempt = 0; attempt < 10; ++attempt) {
    const double s = rng.uniform(3.0, std::max(3.5, length - 1.5));
    const PolylinePoint at = point_along(poly, s);
    const Vec2 n = left_normal(at.direction);
    const double left = space.free_run(at.position, n, kWallClearance, 4.0);
    const double right = space.free_run(at.position, -n, kWallClearance, 4.0);
    if (left + right < 1.2) continue;
    const bool from_left = rng.chance(0.5);
    const Vec2 a = at.position + n * (from_left ? left : -right), b = at.position + n * (from_left ? -right : left);
    const double v = rng.uniform(0.6, 1.1);
    // Crosses a few seconds before the robot would get there at the user's pace (the robot is
    // slower, if anything): ahead of it, not into its side.
    const double meet = kStartDelay + s / user_speed - rng.uniform(3.0, 8.0);
    const double t0 = std::max(0.0, meet - (from_left ? left : right) / v);
    PlacedPerson p;
    p.obstacle.type = ObstacleSpec::Type::moving;
    p.obstacle.radius = kRadius;
    p.obstacle.waypoints = timed({a, b}, v, t0);
    char line[160];
    std::snprintf(line, sizeof line, "a pedestrian crosses the route %.1f m along it from the %s at %.2f m/s (t = %.1f s)",
                  s, from_left ? "left" : "right", v, t0);
    p.note = line;
    return p;
  }
  return std::nullopt;
}

std::optional<PlacedPerson> standing(const MapSpace& space, GeneratorRng& rng, const SampledRoute& route,
                                     double user_speed) {
  const std::vector<Vec2> poly = route.polyline();
  const double length = polyline_length(poly);
  for (int attempt = 0; attempt < 10; ++attempt) {
    const double s = rng.uniform(3.0, std::max(3.5, length - 2.0));
    const PolylinePoint at = point_along(poly, s);
    const Vec2 n = left_normal(at.direction);
    const double left = space.free_run(at.position, n, kWallClearance, 2.5);
    const double right = space.free_run(at.position, -n, kWallClearance, 2.5);
    const Vec2 stand = at.position + n * rng.uniform(-0.15, 0.15);
    Vec2 aside;
    const char* from = "";
    if (std::max(left, right) >= 0.8) {
      aside = at.position + n * (left >= right ? 0.9 * left : -0.9 * right);
      from = left >= right ? "the left" : "the right";
    } else {
      const double ahead = std::min(length, s + 3.0);
      aside = point_along(poly, ahead).position;
      from = "ahead";
      if (norm(aside - stand) < 1.0) continue;
    }
    if (!walk_clear(space, {aside, stand})) continue;
    const double v = rng.uniform(0.6, 1.0);
    const double hold = rng.uniform(3.0, 10.0);
    const double step = norm(stand - aside) / v;
    // Steps in a few seconds before the robot gets there.
    const double t_in = std::max(0.0, kStartDelay + (s - 1.0) / user_speed - rng.uniform(2.0, 6.0));
    PlacedPerson p;
    p.obstacle.type = ObstacleSpec::Type::moving;
    p.obstacle.radius = kRadius;
    p.obstacle.waypoints = {{aside.x, aside.y, t_in},
                            {stand.x, stand.y, t_in + step},
                            {stand.x, stand.y, t_in + step + hold},
                            {aside.x, aside.y, t_in + 2.0 * step + hold}};
    char line[160];
    std::snprintf(line, sizeof line, "a person steps into the way %.1f m along the route from %s at t = %.1f s, stands %.1f s, leaves",
                  s, from, t_in, hold);
    p.note = line;
    return p;
  }
  return std::nullopt;
}

}  // namespace

const char* to_string(PersonRole r) noexcept {
  switch (r) {
    case PersonRole::oncoming: return "oncoming";
    case PersonRole::crossing: return "crossing";
    case PersonRole::standing: return "standing";
  }
  return "?";
}

std::optional<PlacedPerson> place_person(const MapSpace& space, GeneratorRng& rng, const SampledRoute& route,
                                         PersonRole role, double user_speed, bool close) {
  switch (role) {
    case PersonRole::oncoming: return oncoming(space, rng, route, close);
    case PersonRole::crossing: return crossing(space, rng, route, user_speed);
    case PersonRole::standing: return standing(space, rng, route, user_speed);
  }
  return std::nullopt;
}

}  // namespace walkmate::bench
