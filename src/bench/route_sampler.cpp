#include "bench/route_sampler.hpp"

#include <algorithm>
#include <cmath>

namespace walkmate::bench {

namespace {

// How far a straight leg may stray from the searched cell path (m): legs follow the corridor
// rather than cutting across rooms.
constexpr double kLegDeviation = 0.35;
// Consecutive legs turning less than this are one leg (rad).
constexpr double kMinTurn = 0.2;

double deviation(const std::vector<Vec2>& pts, std::size_t i, std::size_t k) {
  const Vec2 a = pts[i], d = normalized(pts[k] - a);
  double worst = 0.0;
  for (std::size_t m = i + 1; m < k; ++m) worst = std::max(worst, std::fabs(cross(d, pts[m] - a)));
  return worst;
}

// Greedy string pulling over the cell path: each leg goes as far as it stays clear and close.
std::vector<Vec2> straighten(const MapSpace& space, const std::vector<Vec2>& pts) {
  std::vector<Vec2> out{pts.front()};
  const double required = space.search().required_distance();
  std::size_t i = 0;
  while (i + 1 < pts.size()) {
    std::size_t best = i + 1;
    for (std::size_t k = i + 2; k < pts.size(); ++k) {
      if (deviation(pts, i, k) > kLegDeviation || !space.segment_clear(pts[i], pts[k], required)) break;
      best = k;
    }
    out.push_back(pts[best]);
    i = best;
  }
  return out;
}

// Joins legs that hardly turn and drops turning points closer than a metre to the last one.
std::vector<Vec2> merge_legs(const MapSpace& space, std::vector<Vec2> poly) {
  const double required = space.search().required_distance();
  bool changed = true;
  while (changed && poly.size() > 2) {
    changed = false;
    for (std::size_t i = 1; i + 1 < poly.size(); ++i) {
      const Vec2 in = poly[i] - poly[i - 1], out = poly[i + 1] - poly[i];
      const double turn = std::fabs(std::atan2(cross(in, out), dot(in, out)));
      if ((turn < kMinTurn || norm(in) < 1.0) && space.segment_clear(poly[i - 1], poly[i + 1], required)) {
        poly.erase(poly.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
        break;
      }
    }
  }
  // A last leg shorter than a metre is a wiggle at the goal, not a turn.
  while (poly.size() > 2 && norm(poly.back() - poly[poly.size() - 2]) < 1.0) {
    if (space.segment_clear(poly[poly.size() - 3], poly.back(), required)) {
      poly.erase(poly.end() - 2);
    } else {
      poly.pop_back();
    }
  }
  return poly;
}

// Cuts a polyline at arc length s.
std::vector<Vec2> cut(const std::vector<Vec2>& poly, double s) {
  std::vector<Vec2> out{poly.front()};
  double done = 0.0;
  for (std::size_t i = 1; i < poly.size(); ++i) {
    const double len = norm(poly[i] - poly[i - 1]);
    if (done + len >= s) {
      out.push_back(point_along(poly, s).position);
      return out;
    }
    out.push_back(poly[i]);
    done += len;
  }
  return out;
}

}  // namespace

std::vector<Vec2> SampledRoute::polyline() const {
  std::vector<Vec2> p{start};
  p.insert(p.end(), points.begin(), points.end());
  return p;
}

double SampledRoute::length() const { return polyline_length(polyline()); }

double SampledRoute::start_heading() const {
  const Vec2 d = points.front() - start;
  return std::atan2(d.y, d.x);
}

double polyline_length(const std::vector<Vec2>& polyline) {
  double len = 0.0;
  for (std::size_t i = 1; i < polyline.size(); ++i) len += norm(polyline[i] - polyline[i - 1]);
  return len;
}

PolylinePoint point_along(const std::vector<Vec2>& polyline, double s) {
  double done = 0.0;
  for (std::size_t i = 1; i < polyline.size(); ++i) {
    const Vec2 a = polyline[i - 1], b = polyline[i];
    const double len = norm(b - a);
    if (len <= 0.0) continue;
    if (done + len >= s || i + 1 == polyline.size()) {
      const double t = std::clamp((s - done) / len, 0.0, 1.0);
      return {a + (b - a) * t, (b - a) / len};
    }
    done += len;
  }
  return {polyline.back(), {1.0, 0.0}};
}

std::optional<SampledRoute> sample_route(const MapSpace& space, GeneratorRng& rng, const RouteLimits& limits,
                                         int attempts) {
  for (int attempt = 0; attempt < attempts; ++attempt) {
    const Vec2 start = space.roomy_point(rng.index(space.roomy_count()));
    Vec2 goal = start;
    bool have_goal = false;
    for (int g = 0; g < 30 && !have_goal; ++g) {
      goal = space.roomy_point(rng.index(space.roomy_count()));
      const double d = norm(goal - start);
      have_goal = d >= 0.6 * limits.min_length && d <= limits.max_length;
    }
    if (!have_goal) continue;
    const GridPath path = space.search().search(start, goal, 2.0, 1.0);
    if (!path.found || path.points.size() < 3) continue;
    std::vector<Vec2> cells = path.points;
    cells.front() = start;
    cells.back() = goal;
    std::vector<Vec2> poly = merge_legs(space, straighten(space, cells));
    if (poly.size() > static_cast<std::size_t>(limits.max_legs) + 1) poly.resize(static_cast<std::size_t>(limits.max_legs) + 1);
    if (polyline_length(poly) > limits.max_length) poly = cut(poly, limits.max_length);
    // A straight walk has one leg; late in the search it is split in the middle.
    if (poly.size() == 2 && attempt >= attempts / 2) poly.insert(poly.begin() + 1, (poly[0] + poly[1]) * 0.5);
    if (poly.size() < static_cast<std::size_t>(limits.min_legs) + 1) continue;
    if (polyline_length(poly) < limits.min_length) continue;
    if (space.clearance(poly.back()) < space.search().required_distance()) continue;
    SampledRoute r;
    r.start = poly.front();
    r.points.assign(poly.begin() + 1, poly.end());
    return r;
  }
  return std::nullopt;
}

}  // namespace walkmate::bench
