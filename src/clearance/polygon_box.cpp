#include "clearance/polygon_box.hpp"

#include <algorithm>
#include <limits>

namespace walkmate::clearance_detail {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

Vec2 clamp_to_box(const Box& b, Vec2 q) noexcept { return {std::clamp(q.x, b.x0, b.x1), std::clamp(q.y, b.y0, b.y1)}; }

// The box corner with the smallest projection on n (the one deepest toward -n).
Vec2 min_corner(const Box& b, Vec2 n) noexcept { return {n.x >= 0.0 ? b.x0 : b.x1, n.y >= 0.0 ? b.y0 : b.y1}; }

Vec2 nearest_on_segment(Vec2 a, Vec2 b, Vec2 q) noexcept {
  const Vec2 e = b - a;
  const double l2 = squared_norm(e);
  const double t = l2 > 0.0 ? std::clamp(dot(q - a, e) / l2, 0.0, 1.0) : 0.0;
  return a + e * t;
}
}  // namespace

void place(const Footprint& fp, const Pose2& grid_T_base, PlacedPolygon& out) noexcept {
  const auto& src = fp.vertices();
  const int n = std::min(static_cast<int>(src.size()), kMaxFootprintVertices);
  const double c = std::cos(grid_T_base.yaw), s = std::sin(grid_T_base.yaw);
  out.count = n;
  out.min_x = out.min_y = kInf;
  out.max_x = out.max_y = -kInf;
  for (int i = 0; i < n; ++i) {
    const Vec2 b = src[static_cast<std::size_t>(i)];
    const Vec2 v{c * b.x - s * b.y + grid_T_base.x, s * b.x + c * b.y + grid_T_base.y};
    out.v[static_cast<std::size_t>(i)] = v;
    out.min_x = std::min(out.min_x, v.x);
    out.max_x = std::max(out.max_x, v.x);
    out.min_y = std::min(out.min_y, v.y);
    out.max_y = std::max(out.max_y, v.y);
  }
  for (int i = 0; i < n; ++i) {
    const Vec2 a = out.v[static_cast<std::size_t>(i)], b = out.v[static_cast<std::size_t>((i + 1) % n)];
    const Vec2 e = b - a;
    const Vec2 nn = Vec2{e.y, -e.x} / std::sqrt(squared_norm(e));  // outward for counter-clockwise
    out.n[static_cast<std::size_t>(i)] = nn;
    out.h[static_cast<std::size_t>(i)] = dot(nn, a);
  }
  out.center = {grid_T_base.x, grid_T_base.y};
  out.radius = fp.circumscribed_radius();
}

double sat_separation(const PlacedPolygon& p, const Box& b, int& axis) noexcept {
  double best = -kInf;
  axis = -1;
  for (int i = 0; i < p.count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double sep = dot(p.n[k], min_corner(b, p.n[k])) - p.h[k];
    if (sep > best) {
      best = sep;
      axis = i;
    }
  }
  const double box_axes[4] = {b.x0 - p.max_x, p.min_x - b.x1, b.y0 - p.max_y, p.min_y - b.y1};
  for (int k = 0; k < 4; ++k) {
    if (box_axes[k] > best) {
      best = box_axes[k];
      axis = p.count + k;
    }
  }
  return best;
}

double point_distance(const PlacedPolygon& p, Vec2 q, Vec2& nearest) noexcept {
  double best = kInf;
  nearest = q;
  for (int i = 0; i < p.count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (dot(p.n[k], q) <= p.h[k]) continue;  // only edges that face q can be nearest
    const Vec2 s = nearest_on_segment(p.v[k], p.v[static_cast<std::size_t>((i + 1) % p.count)], q);
    const double d2 = squared_norm(q - s);
    if (d2 < best) {
      best = d2;
      nearest = s;
    }
  }
  return best == kInf ? 0.0 : std::sqrt(best);
}

void exact_pair(const PlacedPolygon& p, const Box& b, PairResult& out) noexcept {
  int axis = -1;
  const double s = sat_separation(p, b, axis);
  if (s <= 0.0) {
    // Contact: the separating-axis minimum is the exact penetration depth; the witnesses are
    // the deepest feature along that axis and its projection onto the other's face.
    const double depth = -s;
    out.signed_distance = s;
    if (axis < p.count) {
      const Vec2 n = p.n[static_cast<std::size_t>(axis)];
      out.on_box = min_corner(b, n);
      out.on_polygon = out.on_box + n * depth;
      out.direction = n;
      return;
    }
    const int k = axis - p.count;
    const Vec2 dirs[4] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    const Vec2 d = dirs[k];
    Vec2 deepest = p.v[0];
    for (int i = 1; i < p.count; ++i) {
      if (dot(p.v[static_cast<std::size_t>(i)], d) > dot(deepest, d)) deepest = p.v[static_cast<std::size_t>(i)];
    }
    out.on_polygon = deepest;
    const Vec2 c = clamp_to_box(b, deepest);
    out.on_box = k == 0 ? Vec2{b.x0, c.y} : k == 1 ? Vec2{b.x1, c.y} : k == 2 ? Vec2{c.x, b.y0} : Vec2{c.x, b.y1};
    out.direction = d;
    return;
  }
  // Separated convex polygons: the nearest pair is a vertex of one against an edge of the other.
  double best = kInf;
  for (int i = 0; i < p.count; ++i) {
    const Vec2 v = p.v[static_cast<std::size_t>(i)];
    const Vec2 q = clamp_to_box(b, v);
    const double d2 = squared_norm(v - q);
    if (d2 < best) {
      best = d2;
      out.on_polygon = v;
      out.on_box = q;
    }
  }
  const Vec2 corners[4] = {{b.x0, b.y0}, {b.x1, b.y0}, {b.x1, b.y1}, {b.x0, b.y1}};
  for (const Vec2 c : corners) {
    Vec2 s_near;
    const double d = point_distance(p, c, s_near);
    if (d * d < best) {
      best = d * d;
      out.on_polygon = s_near;
      out.on_box = c;
    }
  }
  out.signed_distance = std::sqrt(best);
  out.direction = normalized(out.on_box - out.on_polygon);
}

double sweep_pair(const PlacedPolygon& p, Vec2 u, const Box& b, double t_max, Vec2& on_polygon, Vec2& on_box,
                  Vec2& normal) noexcept {
  int axis = -1;
  if (sat_separation(p, b, axis) <= 0.0) {
    PairResult r;
    exact_pair(p, b, r);
    on_polygon = r.on_polygon;
    on_box = r.on_box;
    normal = -r.direction;
    return 0.0;
  }
  double best = kInf;
  // Polygon vertices moving along u, against the box (slab method).
  for (int i = 0; i < p.count; ++i) {
    const Vec2 v = p.v[static_cast<std::size_t>(i)];
    double enter = -kInf, exit = kInf;
    Vec2 enter_normal;
    bool miss = false;
    const double o[2] = {v.x, v.y}, d[2] = {u.x, u.y}, lo[2] = {b.x0, b.y0}, hi[2] = {b.x1, b.y1};
    for (int a = 0; a < 2 && !miss; ++a) {
      if (std::fabs(d[a]) < 1e-15) {
        miss = o[a] < lo[a] || o[a] > hi[a];
        continue;
      }
      double t1 = (lo[a] - o[a]) / d[a], t2 = (hi[a] - o[a]) / d[a];
      if (t1 > t2) std::swap(t1, t2);
      if (t1 > enter) {
        enter = t1;
        enter_normal = a == 0 ? Vec2{d[a] > 0 ? -1.0 : 1.0, 0.0} : Vec2{0.0, d[a] > 0 ? -1.0 : 1.0};
      }
      exit = std::min(exit, t2);
    }
    if (miss || enter > exit || enter < 0.0 || enter >= best) continue;
    best = enter;
    on_polygon = v;
    on_box = v + u * enter;
    normal = enter_normal;
  }
  // Box corners moving along -u (relative motion), against the polygon (Cyrus-Beck clipping).
  const Vec2 corners[4] = {{b.x0, b.y0}, {b.x1, b.y0}, {b.x1, b.y1}, {b.x0, b.y1}};
  const Vec2 du = -u;
  for (const Vec2 c : corners) {
    double enter = -kInf, exit = kInf;
    int edge = -1;
    bool miss = false;
    for (int i = 0; i < p.count && !miss; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const double nd = dot(p.n[k], du), num = p.h[k] - dot(p.n[k], c);
      if (std::fabs(nd) < 1e-15) {
        miss = num < 0.0;
        continue;
      }
      const double t = num / nd;
      if (nd < 0.0) {
        if (t > enter) {
          enter = t;
          edge = i;
        }
      } else {
        exit = std::min(exit, t);
      }
    }
    if (miss || edge < 0 || enter > exit || enter < 0.0 || enter >= best) continue;
    best = enter;
    on_box = c;
    on_polygon = c - u * enter;
    normal = -p.n[static_cast<std::size_t>(edge)];
  }
  return best <= t_max ? best : kInf;
}

}  // namespace walkmate::clearance_detail
