#pragma once
// Independent brute-force references for the footprint queries: plain segment geometry over every
// obstacle cell square near the pose, no separating axes, no culling by the distance field.
#include <algorithm>
#include <cmath>
#include <vector>

#include "walkmate/clearance/footprint.hpp"
#include "walkmate/map/occupancy_grid.hpp"

namespace walkmate::test {

struct Square {
  double x0, y0, x1, y1;
  bool contains(Vec2 p) const { return p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1; }
  std::vector<Vec2> corners() const { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }
};

inline double point_segment(Vec2 q, Vec2 a, Vec2 b) {
  const Vec2 e = b - a;
  const double t = std::clamp(dot(q - a, e) / squared_norm(e), 0.0, 1.0);
  return norm(q - (a + e * t));
}

inline bool segments_cross(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a), d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

inline bool polygon_contains(const std::vector<Vec2>& p, Vec2 q) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (cross(p[(i + 1) % p.size()] - p[i], q - p[i]) < 0) return false;
  }
  return true;
}

/// The footprint's vertices in the grid frame.
inline std::vector<Vec2> placed(const Footprint& fp, const OccupancyGrid& g, const Pose2& map_T_base) {
  std::vector<Vec2> out;
  for (const Vec2 v : fp.vertices()) out.push_back(g.map_T_grid().inverse_transform(map_T_base.transform(v)));
  return out;
}

inline bool intersects(const std::vector<Vec2>& p, const Square& s) {
  for (const Vec2 c : s.corners())
    if (polygon_contains(p, c)) return true;
  for (const Vec2 v : p)
    if (s.contains(v)) return true;
  const auto sc = s.corners();
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t k = 0; k < 4; ++k)
      if (segments_cross(p[i], p[(i + 1) % p.size()], sc[k], sc[(k + 1) % 4])) return true;
  return false;
}

/// Separation distance of disjoint convex shapes: minimum over edge pairs.
inline double separation(const std::vector<Vec2>& p, const Square& s) {
  const auto sc = s.corners();
  double best = 1e9;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2 a = p[i], b = p[(i + 1) % p.size()];
    for (std::size_t k = 0; k < 4; ++k) {
      const Vec2 c = sc[k], d = sc[(k + 1) % 4];
      best = std::min({best, point_segment(a, c, d), point_segment(b, c, d), point_segment(c, a, b),
                       point_segment(d, a, b)});
    }
  }
  return best;
}

/// Translational penetration depth by sampling directions (min over d of the overlap along d).
inline double penetration_depth(const std::vector<Vec2>& p, const Square& s, int samples = 7200) {
  double best = 1e9;
  const auto sc = s.corners();
  for (int k = 0; k < samples; ++k) {
    const double a = 2 * kPi * k / samples;
    const Vec2 d{std::cos(a), std::sin(a)};
    double pmax = -1e9, smin = 1e9;
    for (const Vec2 v : p) pmax = std::max(pmax, dot(v, d));
    for (const Vec2 c : sc) smin = std::min(smin, dot(c, d));
    best = std::min(best, pmax - smin);
  }
  return best;
}

struct BruteResult {
  double signed_distance = 1e9;  ///< min over cells; capped at `radius` when nothing is nearer
  bool collision = false;
};

/// Brute force over every obstacle cell (outside the grid included) whose square lies within
/// `radius` of the base origin. with_depth: also compute the penetration depth in contact.
inline BruteResult brute_clearance(const OccupancyGrid& g, const Footprint& fp, const Pose2& map_T_base,
                                   double radius, bool with_depth, bool unknown_is_obstacle = true) {
  const std::vector<Vec2> p = placed(fp, g, map_T_base);
  const Vec2 c = g.map_T_grid().inverse_transform(map_T_base.position());
  const double res = g.resolution();
  const int c0 = static_cast<int>(std::floor((c.x - radius) / res)), c1 = static_cast<int>(std::floor((c.x + radius) / res));
  const int r0 = static_cast<int>(std::floor((c.y - radius) / res)), r1 = static_cast<int>(std::floor((c.y + radius) / res));
  BruteResult out;
  out.signed_distance = radius;
  for (int r = r0; r <= r1; ++r) {
    for (int cc = c0; cc <= c1; ++cc) {
      const bool inside = g.contains(cc, r);
      if (inside) {
        const Cell v = g.at(cc, r);
        if (!(v == Cell::occupied || (v == Cell::unknown && unknown_is_obstacle))) continue;
      }
      const Square s{cc * res, r * res, (cc + 1) * res, (r + 1) * res};
      if (intersects(p, s)) {
        out.collision = true;
        const double d = with_depth ? -penetration_depth(p, s) : 0.0;
        out.signed_distance = std::min(out.signed_distance, d);
      } else if (!out.collision) {
        out.signed_distance = std::min(out.signed_distance, separation(p, s));
      }
    }
  }
  return out;
}

}  // namespace walkmate::test
