#include "bench/obstacle_placer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace walkmate::bench {

namespace {

// Radius of the disc that holds an obstacle (m).
double bounding_radius(const ObstacleSpec& o) {
  return o.type == ObstacleSpec::Type::box ? 0.5 * std::hypot(o.size_x, o.size_y) : o.radius;
}

bool covers(const ObstacleSpec& o, Vec2 p, double grow) {
  if (o.type == ObstacleSpec::Type::cylinder) return norm(p - o.pose.position()) <= o.radius + grow;
  const Vec2 q = o.pose.inverse_transform(p);
  return std::fabs(q.x) <= 0.5 * o.size_x + grow && std::fabs(q.y) <= 0.5 * o.size_y + grow;
}

// A field of the obstacles alone over a window that reaches `reach` past them; the search then
// takes the smaller of the map's and this distance in the box it is valid for.
struct LiveWindow {
  DistanceField field;
  Vec2 lo, hi;  // where the field is valid for the search's required distance
};

LiveWindow live_window(const MapSpace& space, const std::vector<ObstacleSpec>& obstacles) {
  const double res = space.grid().resolution();
  const double reach = space.search().required_distance() + 2.0 * res;
  Vec2 lo{1e300, 1e300}, hi{-1e300, -1e300};
  for (const ObstacleSpec& o : obstacles) {
    const double r = bounding_radius(o);
    lo = {std::min(lo.x, o.pose.x - r), std::min(lo.y, o.pose.y - r)};
    hi = {std::max(hi.x, o.pose.x + r), std::max(hi.y, o.pose.y + r)};
  }
  LiveWindow w;
  w.lo = lo - Vec2{reach, reach};
  w.hi = hi + Vec2{reach, reach};
  const Vec2 origin = w.lo - Vec2{reach, reach};
  const int cols = static_cast<int>(std::ceil((w.hi.x - w.lo.x + 2.0 * reach) / res));
  const int rows = static_cast<int>(std::ceil((w.hi.y - w.lo.y + 2.0 * reach) / res));
  OccupancyGrid grid(cols, rows, res, Pose2{origin.x, origin.y, 0.0}, Cell::free);
  // A cell is solid when any of it may be inside: its centre within half a diagonal.
  const double grow = 0.5 * std::sqrt(2.0) * res;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const Vec2 p = grid.cell_center(c, r);
      for (const ObstacleSpec& o : obstacles) {
        if (covers(o, p, grow)) {
          grid.set(c, r, Cell::occupied);
          break;
        }
      }
    }
  }
  w.field.build(grid, false, 5.0);
  return w;
}

std::string describe(const char* what, const ObstacleSpec& o, double offset) {
  char line[160];
  const char* where = std::fabs(offset) < 0.35 ? "on the route" : offset > 0 ? "left of the route" : "right of the route";
  if (o.type == ObstacleSpec::Type::cylinder) {
    std::snprintf(line, sizeof line, "%s r %.2f m at (%.2f, %.2f), %s (%.2f m)", what, o.radius, o.pose.x, o.pose.y,
                  where, offset);
  } else {
    std::snprintf(line, sizeof line, "%s %.2f x %.2f m at (%.2f, %.2f), %s (%.2f m)", what, o.size_x, o.size_y,
                  o.pose.x, o.pose.y, where, offset);
  }
  return line;
}

// One obstacle of a random kind near arc length s, `offset` to the left of the route's line.
ObstacleSpec make_obstacle(GeneratorRng& rng, Vec2 at, double heading, const char** what) {
  ObstacleSpec o;
  const double pick = rng.unit();
  if (pick < 0.35) {
    *what = "box";
    o.type = ObstacleSpec::Type::box;
    o.size_x = rng.uniform(0.3, 0.8);
    o.size_y = rng.uniform(0.3, 0.8);
    o.pose = Pose2{at.x, at.y, wrap_angle(heading + rng.uniform(-kPi, kPi))};
  } else if (pick < 0.65) {
    *what = "cylinder";
    o.type = ObstacleSpec::Type::cylinder;
    o.radius = rng.uniform(0.1, 0.35);
    o.pose = Pose2{at.x, at.y, 0.0};
  } else {
    // A chair as the shell meets it: the square its legs and seat stand on.
    *what = "chair";
    o.type = ObstacleSpec::Type::box;
    o.size_x = rng.uniform(0.42, 0.55);
    o.size_y = rng.uniform(0.42, 0.55);
    o.pose = Pose2{at.x, at.y, wrap_angle(heading + rng.uniform(-0.6, 0.6))};
  }
  return o;
}

// Keeps the walk's start (robot and person) and its goal clear of an obstacle.
bool away_from_ends(const SampledRoute& route, const ObstacleSpec& o) {
  const double r = bounding_radius(o);
  const Vec2 c = o.pose.position();
  const Vec2 back = normalized(route.points.front() - route.start);
  return norm(c - route.start) > r + 1.2 && norm(c - (route.start - back * 0.55)) > r + 0.8 &&
         norm(c - route.points.back()) > r + 0.9;
}

}  // namespace

WayRound check_way_round(MapSpace& space, const SampledRoute& route, const std::vector<ObstacleSpec>& obstacles) {
  const std::vector<Vec2> poly = route.polyline();
  if (obstacles.empty()) return WayRound::clear;
  const LiveWindow w = live_window(space, obstacles);
  space.search().set_live(&w.field, w.lo, w.hi);
  double length = 0.0;
  WayRound result = WayRound::clear;
  for (std::size_t i = 1; i < poly.size() && result == WayRound::clear; ++i) {
    const GridPath p = space.search().jump_point_search(poly[i - 1], poly[i]);
    if (!p.found) {
      result = WayRound::none;
    } else {
      length += p.length;
    }
  }
  space.search().set_live(nullptr, w.lo, w.hi);
  if (result == WayRound::clear && length > 1.5 * polyline_length(poly) + 2.0) result = WayRound::detour_too_long;
  return result;
}

std::optional<PlacedObstacles> place_obstacles(MapSpace& space, GeneratorRng& rng, const SampledRoute& route,
                                               int count, bool block) {
  const std::vector<Vec2> poly = route.polyline();
  const double length = polyline_length(poly);
  PlacedObstacles placed;
  if (block) {
    // Across the route where the free width is smallest among a few samples.
    for (int attempt = 0; attempt < 12; ++attempt) {
      const PolylinePoint at = point_along(poly, rng.uniform(2.5, length - 1.5));
      const Vec2 n{-at.direction.y, at.direction.x};
      const double left = space.free_run(at.position, n, 0.05, 3.0), right = space.free_run(at.position, -n, 0.05, 3.0);
      if (left + right > 3.0) continue;
      ObstacleSpec o;
      o.type = ObstacleSpec::Type::box;
      o.size_x = 0.5;
      o.size_y = left + right + 0.1;
      const Vec2 c = at.position + n * (0.5 * (left - right));
      o.pose = Pose2{c.x, c.y, std::atan2(at.direction.y, at.direction.x)};
      if (!away_from_ends(route, o)) continue;
      if (check_way_round(space, route, {o}) == WayRound::clear) continue;
      placed.obstacles.push_back(o);
      placed.notes.push_back(describe("box across the way", o, 0.0));
      placed.blocked = true;
      return placed;
    }
    return std::nullopt;
  }
  for (int attempt = 0; attempt < 25 * count && static_cast<int>(placed.obstacles.size()) < count; ++attempt) {
    const PolylinePoint at = point_along(poly, rng.uniform(2.5, length - 1.5));
    const Vec2 n{-at.direction.y, at.direction.x};
    const bool on_route = rng.chance(0.6);
    const double offset = on_route ? rng.uniform(-0.3, 0.3) : (rng.chance(0.5) ? 1.0 : -1.0) * rng.uniform(0.45, 1.0);
    const char* what = "";
    ObstacleSpec o = make_obstacle(rng, at.position + n * offset, std::atan2(at.direction.y, at.direction.x), &what);
    // Clear of the walls (furniture stands free) and of the walk's ends.
    if (space.clearance(o.pose.position()) < bounding_radius(o) + 0.05 || !away_from_ends(route, o)) continue;
    std::vector<ObstacleSpec> trial = placed.obstacles;
    trial.push_back(o);
    if (check_way_round(space, route, trial) != WayRound::clear) continue;
    placed.obstacles.push_back(o);
    placed.notes.push_back(describe(what, o, offset));
  }
  if (placed.obstacles.empty()) return std::nullopt;
  return placed;
}

}  // namespace walkmate::bench
