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
}  // namespace

ClearanceResult query_clearance(const CellMask& m, const DistanceField& field, const Footprint& fp,
                                const Pose2& map_T_base, double range_m) noexcept {
  ClearanceResult out;
  const Pose2 g = grid_T_base_of(m, map_T_base);
  PlacedPolygon poly;
  place(fp, g, poly);
  const double d0 = field.distance(map_T_base.position());
  const double ub = std::min(d0 + m.resolution, range_m);
  const double reach = ub + poly.radius;
  const double inv = 1.0 / m.resolution;
  const int c0 = cell_floor(poly.center.x - reach, inv), c1 = cell_floor(poly.center.x + reach, inv);
  const int r0 = cell_floor(poly.center.y - reach, inv), r1 = cell_floor(poly.center.y + reach, inv);
  double best = ub;
  bool found = false;
  PairResult pr, best_pr;
  const auto visit = [&](int c, int r) {
    if (!m.obstacle(c, r)) return;
    const Box b = m.box(c, r);
    // Cheap lower bounds first: from the circumscribed circle, then the separating axes.
    if (box_point_distance(b, poly.center) - poly.radius > best) return;
    int axis = 0;
    if (sat_separation(poly, b, axis) > best) return;
    exact_pair(poly, b, pr);
    // Only results within ub count: cells beyond it were not all scanned (the box has
    // radius ub + R), so a farther minimum would not be proven.
    if (pr.signed_distance <= best && (!found || pr.signed_distance < best)) {
      best = pr.signed_distance;
      best_pr = pr;
      out.cell_col = c;
      out.cell_row = r;
      found = true;
    }
  };
  // Each row visits only the cells the circle test above could pass (an annulus): not those
  // farther than best + R from the origin (best only shrinks), nor those nearer than the field
  // distance, which are free. The bounds carry a cell and a relative 1e-9 of slack beyond
  // rounding, so every cell left out is one visit() would pass over: the scan order and the
  // result are unchanged.
  const double inner = d0 - m.resolution;
  for (int r = r0; r <= r1; ++r) {
    const double dy = std::max({r * m.resolution - poly.center.y, poly.center.y - (r + 1) * m.resolution, 0.0});
    const double outer = (best + poly.radius) * (1.0 + 1e-9) + 1e-9;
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
  if (!found) {
    out.beyond_range = true;
    out.distance = std::max(ub, d0 - poly.radius);
    return out;
  }
  out.distance = best;
  out.in_collision = best <= 0.0;
  out.robot_point = m.map_T_grid.transform(best_pr.on_polygon);
  out.obstacle_point = m.map_T_grid.transform(best_pr.on_box);
  out.direction = m.map_T_grid.rotate_vector(best_pr.direction);
  return out;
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
