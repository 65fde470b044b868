#include "clearance/cell_queries.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace walkmate::clearance_detail {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

Pose2 grid_T_base_of(const CellMask& m, const Pose2& map_T_base) noexcept {
  // Same as map_T_grid.inverse() * map_T_base, without the yaw wrap's fmod on the hot path.
  const Vec2 p = rotate(map_T_base.position() - m.map_T_grid.position(), -m.map_T_grid.yaw);
  return {p.x, p.y, map_T_base.yaw - m.map_T_grid.yaw};
}

int cell_floor(double v, double inv_res) noexcept {
  const double c = std::floor(v * inv_res);
  return static_cast<int>(std::clamp(c, -1e8, 1e8));
}

// Calls visit(c, r) for the cells of the rows around poly that may lie within bound() + R of the
// base origin (an annulus, re-read per row as bound() only shrinks), skipping those nearer than
// the field distance d0, which are free, and none beyond reach. The bounds carry a cell and a
// relative 1e-9 of slack beyond rounding, so every cell left out is one the caller's circle test
// would pass over.
template <class Bound, class Visit>
void scan_reach(const CellMask& m, const PlacedPolygon& poly, double d0, double reach, Bound&& bound, Visit&& visit) {
  const double inv = 1.0 / m.resolution;
  const int c0 = cell_floor(poly.center.x - reach, inv), c1 = cell_floor(poly.center.x + reach, inv);
  const int r0 = cell_floor(poly.center.y - reach, inv), r1 = cell_floor(poly.center.y + reach, inv);
  const double inner = d0 - m.resolution;
  for (int r = r0; r <= r1; ++r) {
    const double dy = std::max({r * m.resolution - poly.center.y, poly.center.y - (r + 1) * m.resolution, 0.0});
    const double outer = (bound() + poly.radius) * (1.0 + 1e-9) + 1e-9;
    if (dy > outer) continue;
    const double half = std::sqrt(std::max(outer * outer - dy * dy, 0.0)) * (1.0 + 1e-9) + 1e-9;
    const int ca = std::max(c0, cell_floor(poly.center.x - half, inv) - 1);
    const int cb = std::min(c1, cell_floor(poly.center.x + half, inv) + 1);
    int sa = cb + 1, sb = cb;  // the free cells [sa, sb] of the row, none by default
    if (inner > dy) {
      const double hin = std::sqrt(inner * inner - dy * dy);
      sa = cell_floor(poly.center.x - hin, inv) + 1;
      sb = cell_floor(poly.center.x + hin, inv) - 1;
    }
    for (int c = ca; c <= cb; ++c) {
      if (c >= sa && c <= sb) {
        c = sb;
        continue;
      }
      visit(c, r);
    }
  }
}

// The result of the nearest cell, in the map frame; nothing found: beyond range with the lower bound.
ClearanceResult clearance_result(const CellMask& m, const PlacedPolygon& poly, double d0, double ub,
                                 const NearestCell& nearest) noexcept {
  ClearanceResult out;
  if (!nearest.found) {
    out.beyond_range = true;
    out.distance = std::max(ub, d0 - poly.radius);
    return out;
  }
  out.distance = nearest.distance;
  out.in_collision = nearest.distance <= 0.0;
  out.robot_point = m.map_T_grid.transform(nearest.pair.on_polygon);
  out.obstacle_point = m.map_T_grid.transform(nearest.pair.on_box);
  out.direction = m.map_T_grid.rotate_vector(nearest.pair.direction);
  out.cell_col = nearest.col;
  out.cell_row = nearest.row;
  return out;
}
}  // namespace

ClearanceResult query_clearance(const CellMask& m, const DistanceField& field, const Footprint& fp,
                                const Pose2& map_T_base, double range_m) noexcept {
  const Pose2 g = grid_T_base_of(m, map_T_base);
  PlacedPolygon poly;
  place(fp, g, poly);
  const double d0 = field.distance(map_T_base.position());
  const double ub = std::min(d0 + m.resolution, range_m);
  // Only results within ub count: cells beyond it were not all scanned (the box has radius
  // ub + R), so a farther minimum would not be proven.
  NearestCell best;
  best.distance = ub;
  PairResult pr;
  scan_reach(m, poly, d0, ub + poly.radius, [&] { return best.distance; }, [&](int c, int r) {
    if (!m.obstacle(c, r)) return;
    const Box b = m.box(c, r);
    // Cheap lower bounds first: from the circumscribed circle, then the separating axes.
    if (box_point_distance(b, poly.center) - poly.radius > best.distance) return;
    int axis = 0;
    if (sat_separation(poly, b, axis) > best.distance) return;
    exact_pair(poly, b, pr);
    if (pr.signed_distance <= best.distance && (!best.found || pr.signed_distance < best.distance)) {
      best.distance = pr.signed_distance;
      best.pair = pr;
      best.col = c;
      best.row = r;
      best.found = true;
    }
  });
  return clearance_result(m, poly, d0, ub, best);
}

ClearanceResult query_clearance_fcl(const CellMask& m, const DistanceField& field, const Footprint& fp,
                                    const FclNarrowPhase& narrow, const Pose2& map_T_base, double range_m,
                                    NarrowPhaseCounts* counts) noexcept {
  const Pose2 g = grid_T_base_of(m, map_T_base);
  PlacedPolygon poly;
  place(fp, g, poly);
  const double d0 = field.distance(map_T_base.position());
  const double ub = std::min(d0 + m.resolution, range_m);
  NearestCell best;
  best.distance = ub;  // as query_clearance(): nothing beyond ub is proven
  // Broad phase: the cells whose lower bound (circumscribed circle, separating axes) is within
  // the smallest upper bound seen (the distance to a point of the cell; in contact the
  // separating-axis depth), in a fixed buffer. FCL then runs nearest bound first and stops at
  // the first bound beyond its best, so it usually sees one to three cells.
  constexpr int kCapacity = 64;
  CellCandidate candidates[kCapacity];
  int n = 0;
  double bound = ub;
  const auto run_fcl = [&] {
    std::sort(candidates, candidates + n,
              [](const CellCandidate& a, const CellCandidate& b) { return a.lower_bound < b.lower_bound; });
    narrow.nearest(poly, g, candidates, n, best, counts);
    bound = std::min(bound, best.distance);
    n = 0;
  };
  scan_reach(m, poly, d0, ub + poly.radius, [&] { return bound; }, [&](int c, int r) {
    if (!m.obstacle(c, r)) return;
    const Box b = m.box(c, r);
    const double circle = box_point_distance(b, poly.center) - poly.radius;
    if (circle > bound) return;
    int axis = 0;
    const double sat = sat_separation(poly, b, axis);
    if (sat > bound) return;
    Vec2 unused;
    const Vec2 inside{std::clamp(poly.center.x, b.x0, b.x1), std::clamp(poly.center.y, b.y0, b.y1)};
    const double upper = sat <= 0.0 ? sat : point_distance(poly, inside, unused);
    if (n == kCapacity) {
      // Keep only the cells still within the bound; when they all are, FCL decides them now.
      int kept = 0;
      for (int i = 0; i < n; ++i)
        if (candidates[i].lower_bound <= bound) candidates[kept++] = candidates[i];
      n = kept;
      if (n == kCapacity) run_fcl();
    }
    candidates[n++] = CellCandidate{std::max(circle, sat), b, c, r};
    bound = std::min(bound, upper);
  });
  run_fcl();
  return clearance_result(m, poly, d0, ub, best);
}

bool query_collision(const CellMask& m, const DistanceField& field, const Footprint& fp,
                     const Pose2& map_T_base) noexcept {
  const double R = fp.circumscribed_radius();
  // The field never over-estimates: no obstacle within d0 of the origin, so none in the polygon.
  if (field.distance(map_T_base.position()) > R) return false;
  const Pose2 g = grid_T_base_of(m, map_T_base);
  PlacedPolygon poly;
  place(fp, g, poly);
  const double inv = 1.0 / m.resolution;
  const int c0 = cell_floor(poly.min_x, inv), c1 = cell_floor(poly.max_x, inv);
  const int r0 = cell_floor(poly.min_y, inv), r1 = cell_floor(poly.max_y, inv);
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      if (!m.obstacle(c, r)) continue;
      int axis = 0;
      if (sat_separation(poly, m.box(c, r), axis) <= 0.0) return true;
    }
  }
  return false;
}

SweepResult query_sweep(const CellMask& m, const Footprint& fp, const Pose2& map_T_base, Vec2 direction,
                        DirectionFrame frame, double max_distance_m) noexcept {
  SweepResult out;
  const Vec2 map_dir = frame == DirectionFrame::base ? map_T_base.rotate_vector(direction) : direction;
  out.direction = normalized(map_dir);
  if (squared_norm(out.direction) == 0.0 || !(max_distance_m >= 0.0)) return out;
  const Vec2 u = rotate(out.direction, -m.map_T_grid.yaw);
  const Pose2 g = grid_T_base_of(m, map_T_base);
  PlacedPolygon poly;
  place(fp, g, poly);
  const double L = std::min(max_distance_m, 1e4);
  double front = -kInf, back = kInf;  // the polygon's extent along u
  for (int i = 0; i < poly.count; ++i) {
    const double s = dot(poly.v[static_cast<std::size_t>(i)], u);
    front = std::max(front, s);
    back = std::min(back, s);
  }
  const double inv = 1.0 / m.resolution;
  const int c0 = cell_floor(poly.min_x + std::min(0.0, L * u.x), inv);
  const int c1 = cell_floor(poly.max_x + std::max(0.0, L * u.x), inv);
  const int r0 = cell_floor(poly.min_y + std::min(0.0, L * u.y), inv);
  const int r1 = cell_floor(poly.max_y + std::max(0.0, L * u.y), inv);
  const double half_diag = 0.5 * std::sqrt(2.0) * m.resolution;
  const double lateral_reach = poly.radius + half_diag;
  double best = L;
  bool hit = false;
  Vec2 on_poly, on_box, normal;
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      if (!m.obstacle(c, r)) continue;
      const Vec2 cc{(c + 0.5) * m.resolution, (r + 0.5) * m.resolution};
      const Vec2 rel = cc - poly.center;
      const double along = dot(rel, u);
      // Reject cells that the swept circle around the polygon cannot reach.
      if (std::fabs(cross(u, rel)) > lateral_reach) continue;
      const double cell_lo = dot(cc, u) - half_diag, cell_hi = dot(cc, u) + half_diag;
      if (cell_hi < back || cell_lo - front > best || along < -lateral_reach) continue;
      Vec2 a, b, n;
      const double t = sweep_pair(poly, u, m.box(c, r), best, a, b, n);
      if (t <= best && (!hit || t < best)) {
        best = t;
        hit = true;
        on_poly = a;
        on_box = b;
        normal = n;
        out.cell_col = c;
        out.cell_row = r;
      }
    }
  }
  out.distance = best;
  out.hit = hit;
  if (hit) {
    out.robot_point = m.map_T_grid.transform(on_poly);
    out.obstacle_point = m.map_T_grid.transform(on_box);
    out.normal = m.map_T_grid.rotate_vector(normal);
  }
  return out;
}

}  // namespace walkmate::clearance_detail
