#include "walkmate/sim/polygon.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "walkmate/clearance/footprint.hpp"

namespace walkmate::sim {

Polygon pepper_shell_footprint() {
  // One footprint for the whole project: the clearance module's shell polygon.
  return pepper_shell_polygon();
}

void transform_polygon(const Polygon& local, const Pose2& map_T_local, Polygon& out) {
  out.resize(local.size());
  const double c = std::cos(map_T_local.yaw), s = std::sin(map_T_local.yaw);
  for (std::size_t i = 0; i < local.size(); ++i) {
    const Vec2 v = local[i];
    out[i] = {map_T_local.x + c * v.x - s * v.y, map_T_local.y + s * v.x + c * v.y};
  }
}

double point_segment_distance(Vec2 p, Vec2 a, Vec2 b) noexcept {
  const Vec2 ab = b - a;
  const double l2 = squared_norm(ab);
  double t = l2 > 0.0 ? dot(p - a, ab) / l2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return norm(p - (a + ab * t));
}

namespace {
Vec2 closest_on_segment(Vec2 p, Vec2 a, Vec2 b) noexcept {
  const Vec2 ab = b - a;
  const double l2 = squared_norm(ab);
  const double t = l2 > 0.0 ? std::clamp(dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
  return a + ab * t;
}

// Whether a candidate vector may be shorter than `best` (a distance already found): its squared
// length, with a margin far above rounding, decides without the square root, so only vectors
// that could win pay for norm() (std::hypot). Skipping the others leaves every result unchanged.
bool may_beat(Vec2 v, double best) noexcept {
  return !(squared_norm(v) > best * best * (1.0 + 1e-9));
}

bool segments_intersect(Vec2 p1, Vec2 p2, Vec2 q1, Vec2 q2) noexcept {
  const double d1 = cross(q2 - q1, p1 - q1), d2 = cross(q2 - q1, p2 - q1);
  const double d3 = cross(p2 - p1, q1 - p1), d4 = cross(p2 - p1, q2 - p1);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}
}  // namespace

bool contains(const Polygon& poly, Vec2 p) noexcept {
  const std::size_t n = poly.size();
  if (n < 3) return false;
  for (std::size_t i = 0; i < n; ++i) {
    if (cross(poly[(i + 1) % n] - poly[i], p - poly[i]) < 0.0) return false;
  }
  return true;
}

double point_polygon_distance(const Polygon& poly, Vec2 p, Vec2* closest) noexcept {
  if (contains(poly, p)) {
    if (closest) *closest = p;
    return 0.0;
  }
  double best = std::numeric_limits<double>::infinity();
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 c = closest_on_segment(p, poly[i], poly[(i + 1) % n]);
    if (!may_beat(p - c, best)) continue;
    const double d = norm(p - c);
    if (d < best) {
      best = d;
      if (closest) *closest = c;
    }
  }
  return best;
}

double polygon_distance(const Polygon& a, const Polygon& b, Vec2* on_b) noexcept {
  const std::size_t na = a.size(), nb = b.size();
  // Overlap: an edge crossing, or one polygon holding a vertex of the other.
  for (std::size_t i = 0; i < na; ++i) {
    for (std::size_t j = 0; j < nb; ++j) {
      if (segments_intersect(a[i], a[(i + 1) % na], b[j], b[(j + 1) % nb])) {
        if (on_b) *on_b = b[j];
        return 0.0;
      }
    }
  }
  if (nb > 0 && contains(a, b[0])) {
    if (on_b) *on_b = b[0];
    return 0.0;
  }
  if (na > 0 && contains(b, a[0])) {
    if (on_b) *on_b = a[0];
    return 0.0;
  }
  return disjoint_polygon_distance(a, b, std::numeric_limits<double>::infinity(), on_b);
}

double disjoint_polygon_distance(const Polygon& a, const Polygon& b, double bound, Vec2* on_b) noexcept {
  // Disjoint convex polygons: the nearest pair involves a vertex of one and an edge of the other.
  const std::size_t na = a.size(), nb = b.size();
  double best = bound;
  for (std::size_t i = 0; i < na; ++i) {
    for (std::size_t j = 0; j < nb; ++j) {
      const Vec2 c = closest_on_segment(a[i], b[j], b[(j + 1) % nb]);
      if (!may_beat(a[i] - c, best)) continue;
      const double d = norm(a[i] - c);
      if (d < best) {
        best = d;
        if (on_b) *on_b = c;
      }
    }
  }
  for (std::size_t j = 0; j < nb; ++j) {
    for (std::size_t i = 0; i < na; ++i) {
      // point_segment_distance(b[j], a[i], a[i + 1]), the same arithmetic.
      const Vec2 c = closest_on_segment(b[j], a[i], a[(i + 1) % na]);
      if (!may_beat(b[j] - c, best)) continue;
      const double d = norm(b[j] - c);
      if (d < best) {
        best = d;
        if (on_b) *on_b = b[j];
      }
    }
  }
  return best;
}

double ray_polygon(Vec2 origin, Vec2 dir, const Polygon& poly, double max_s) noexcept {
  if (contains(poly, origin)) return 0.0;
  // Cyrus-Beck clipping of the ray against the convex polygon's half-planes.
  double t_in = 0.0, t_out = max_s;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e = poly[(i + 1) % n] - poly[i];
    const Vec2 outward{e.y, -e.x};  // counter-clockwise polygon: right of an edge is outside
    const double num = dot(poly[i] - origin, outward);
    const double den = dot(dir, outward);
    if (std::fabs(den) < 1e-15) {
      if (num < 0.0) return -1.0;  // parallel and outside this edge
      continue;
    }
    const double t = num / den;
    if (den < 0.0) {
      t_in = std::max(t_in, t);
    } else {
      t_out = std::min(t_out, t);
    }
    if (t_in > t_out) return -1.0;
  }
  return t_in;
}

double ray_circle(Vec2 origin, Vec2 dir, Vec2 centre, double radius, double max_s) noexcept {
  const Vec2 oc = origin - centre;
  const double c = squared_norm(oc) - radius * radius;
  if (c <= 0.0) return 0.0;
  const double b = dot(oc, dir);
  const double disc = b * b - c;
  if (b > 0.0 || disc < 0.0) return -1.0;
  const double s = -b - std::sqrt(disc);
  return s <= max_s ? s : -1.0;
}

double bounding_radius(const Polygon& local) noexcept {
  double r = 0.0;
  for (const Vec2& v : local) r = std::max(r, norm(v));
  return r;
}

}  // namespace walkmate::sim
