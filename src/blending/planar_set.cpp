#include "blending/planar_set.hpp"

#include <cmath>
#include <limits>

namespace walkmate::blending {

namespace {
constexpr double kParallel = 1e-12;

Vec2 perp(Vec2 v) { return {-v.y, v.x}; }

struct Best {
  Vec2 target;
  double tol;
  const PlanarSet* set;
  Projection* out;
  double best = std::numeric_limits<double>::infinity();

  void offer(Vec2 p, int i, int j) {
    ++out->candidates;
    if (!is_finite(p)) return;
    const double dist = squared_norm(p - target);
    if (dist >= best) return;  // cheap reject before the feasibility test
    if (set->max_violation(p) > tol) return;
    best = dist;
    out->point = p;
    out->first = i;
    out->second = j;
  }
};

// Line a . v = b (a unit) meets circle |v - c| = r in up to two points.
int line_circle(const HalfPlane& l, const Disc& d, double tol, Vec2 pts[2]) {
  const double s = dot(l.a, d.centre) - l.b;  // signed distance of the centre
  const Vec2 foot = d.centre - l.a * s;
  const double h2 = d.radius * d.radius - s * s;
  if (h2 < -tol * tol) return 0;
  if (h2 <= 0.0) {
    pts[0] = foot;
    return 1;
  }
  const double h = std::sqrt(h2);
  pts[0] = foot + perp(l.a) * h;
  pts[1] = foot - perp(l.a) * h;
  return 2;
}

int circle_circle(const Disc& p, const Disc& q, double tol, Vec2 pts[2]) {
  const Vec2 dc = q.centre - p.centre;
  const double dd = norm(dc);
  if (dd < kParallel) return 0;  // concentric: no isolated intersection points
  const double x = (dd * dd + p.radius * p.radius - q.radius * q.radius) / (2.0 * dd);
  const double h2 = p.radius * p.radius - x * x;
  if (h2 < -tol * tol) return 0;
  const Vec2 e = dc / dd;
  const Vec2 base = p.centre + e * x;
  if (h2 <= 0.0) {
    pts[0] = base;
    return 1;
  }
  const double h = std::sqrt(h2);
  pts[0] = base + perp(e) * h;
  pts[1] = base - perp(e) * h;
  return 2;
}
}  // namespace

void PlanarSet::add_plane(Vec2 a, double b, ActiveConstraint k) noexcept {
  const double n = norm(a);
  if (!(n > kParallel)) return;
  if (plane_count >= kMaxPlanes) {
    overflow = true;
    return;
  }
  planes[static_cast<std::size_t>(plane_count++)] = HalfPlane{a / n, b / n, k};
}

void PlanarSet::add_disc(Vec2 centre, double radius, ActiveConstraint k) noexcept {
  if (disc_count >= kMaxDiscs) {
    overflow = true;
    return;
  }
  discs[static_cast<std::size_t>(disc_count++)] = Disc{centre, radius > 0.0 ? radius : 0.0, k};
}

double PlanarSet::violation(int i, Vec2 v) const noexcept {
  if (i < plane_count) {
    const HalfPlane& p = planes[static_cast<std::size_t>(i)];
    return dot(p.a, v) - p.b;
  }
  const Disc& d = discs[static_cast<std::size_t>(i - plane_count)];
  return norm(v - d.centre) - d.radius;
}

double PlanarSet::max_violation(Vec2 v) const noexcept {
  double worst = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < size(); ++i) {
    const double g = violation(i, v);
    if (!(g <= worst)) worst = g;  // also propagates NaN as a violation
  }
  return worst;
}

ActiveConstraint PlanarSet::kind(int i) const noexcept {
  if (i < 0) return ActiveConstraint::none;
  return i < plane_count ? planes[static_cast<std::size_t>(i)].kind
                         : discs[static_cast<std::size_t>(i - plane_count)].kind;
}

Vec2 PlanarSet::normal(int i, Vec2 v) const noexcept {
  if (i < plane_count) return planes[static_cast<std::size_t>(i)].a;
  return normalized(v - discs[static_cast<std::size_t>(i - plane_count)].centre);
}

bool project(const PlanarSet& set, Vec2 target, double tol, Projection& out) noexcept {
  out = Projection{};
  if (set.overflow) return false;
  Best best{target, tol, &set, &out};
  // The optimum is the target itself, the projection onto one constraint's set, or a point
  // where two boundaries meet (in the plane at most two constraints are needed to pin it).
  best.offer(target, -1, -1);
  if (best.best == 0.0) return true;
  const int np = set.plane_count, nd = set.disc_count;
  for (int i = 0; i < np; ++i) {
    const HalfPlane& p = set.planes[static_cast<std::size_t>(i)];
    const double s = dot(p.a, target) - p.b;
    if (s > 0.0) best.offer(target - p.a * s, i, -1);
  }
  for (int k = 0; k < nd; ++k) {
    const Disc& d = set.discs[static_cast<std::size_t>(k)];
    const Vec2 r = target - d.centre;
    const double n = norm(r);
    if (n > d.radius) best.offer(n > 0.0 ? d.centre + r * (d.radius / n) : d.centre, np + k, -1);
  }
  for (int i = 0; i < np; ++i) {
    const HalfPlane& p = set.planes[static_cast<std::size_t>(i)];
    for (int j = i + 1; j < np; ++j) {
      const HalfPlane& q = set.planes[static_cast<std::size_t>(j)];
      const double det = cross(p.a, q.a);
      if (std::fabs(det) < kParallel) continue;
      best.offer({(p.b * q.a.y - q.b * p.a.y) / det, (p.a.x * q.b - q.a.x * p.b) / det}, i, j);
    }
    for (int k = 0; k < nd; ++k) {
      Vec2 pts[2];
      const int n = line_circle(p, set.discs[static_cast<std::size_t>(k)], tol, pts);
      for (int m = 0; m < n; ++m) best.offer(pts[m], i, np + k);
    }
  }
  for (int k = 0; k < nd; ++k) {
    for (int l = k + 1; l < nd; ++l) {
      Vec2 pts[2];
      const int n = circle_circle(set.discs[static_cast<std::size_t>(k)],
                                  set.discs[static_cast<std::size_t>(l)], tol, pts);
      for (int m = 0; m < n; ++m) best.offer(pts[m], np + k, np + l);
    }
  }
  return std::isfinite(best.best);
}

ActiveConstraint dominant_constraint(const PlanarSet& set, Vec2 target, const Projection& p,
                                     double& lambda) noexcept {
  lambda = 0.0;
  const Vec2 g = target - p.point;  // = sum of lambda_i * n_i at the optimum (KKT)
  if (p.first < 0 || squared_norm(g) == 0.0) return ActiveConstraint::none;
  const Vec2 n1 = set.normal(p.first, p.point);
  if (p.second < 0) {
    lambda = dot(g, n1);
    return set.kind(p.first);
  }
  const Vec2 n2 = set.normal(p.second, p.point);
  const double det = cross(n1, n2);
  if (std::fabs(det) < 1e-9) {
    lambda = norm(g);
    return set.kind(p.first);
  }
  const double l1 = cross(g, n2) / det, l2 = cross(n1, g) / det;
  lambda = l1 >= l2 ? l1 : l2;
  return l1 >= l2 ? set.kind(p.first) : set.kind(p.second);
}

}  // namespace walkmate::blending
