#include "walkmate/clearance/footprint.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "clearance/clearance_fields.hpp"
#include "walkmate/core/error.hpp"

namespace walkmate {

std::vector<Vec2> pepper_shell_polygon() {
  // Mirror-symmetric about x; see the header for how each vertex matches the documented hull.
  return {{0.180, -0.090}, {0.180, 0.090},  {0.150, 0.190},   {0.100, 0.237},  {0.000, 0.237},  {-0.230, 0.075},
          {-0.250, 0.000}, {-0.230, -0.075}, {0.000, -0.237}, {0.100, -0.237}, {0.150, -0.190}};
}

namespace {

// Mitred outward offset of a convex counter-clockwise polygon.
std::vector<Vec2> inflate(const std::vector<Vec2>& v, double r) {
  if (r <= 0.0) return v;
  const std::size_t n = v.size();
  std::vector<Vec2> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = v[(i + n - 1) % n], b = v[i], c = v[(i + 1) % n];
    const Vec2 e0 = normalized(b - a), e1 = normalized(c - b);
    const Vec2 n0{e0.y, -e0.x}, n1{e1.y, -e1.x};  // outward normals (counter-clockwise polygon)
    // The vertex moves along the bisector so both adjacent edges move out by exactly r.
    const Vec2 m = normalized(n0 + n1);
    out[i] = b + m * (r / dot(m, n0));
  }
  return out;
}

}  // namespace

std::string check(const FootprintConfig& c) { return schema::check_fields(c, "footprint"); }

Footprint::Footprint() : Footprint(FootprintConfig{}) {}

Footprint::Footprint(const FootprintConfig& config) : config_(config) {
  const std::string problem = check(config);
  if (!problem.empty()) throw InputError("", "footprint", "", problem);
  vertices_ = inflate(config.vertices, config.inflation_m);
  for (const Vec2 v : vertices_) radius_ = std::max(radius_, norm(v));
}

double Footprint::area() const noexcept {
  double a = 0.0;
  for (std::size_t i = 0, n = vertices_.size(); i < n; ++i) a += cross(vertices_[i], vertices_[(i + 1) % n]);
  return 0.5 * a;
}

bool Footprint::contains(Vec2 p) const noexcept {
  for (std::size_t i = 0, n = vertices_.size(); i < n; ++i) {
    if (cross(vertices_[(i + 1) % n] - vertices_[i], p - vertices_[i]) < 0.0) return false;
  }
  return true;
}

double Footprint::distance(Vec2 p) const noexcept {
  if (contains(p)) return 0.0;
  double best = 1e300;
  for (std::size_t i = 0, n = vertices_.size(); i < n; ++i) {
    const Vec2 a = vertices_[i], e = vertices_[(i + 1) % n] - a;
    const double t = std::clamp(dot(p - a, e) / std::max(squared_norm(e), 1e-18), 0.0, 1.0);
    best = std::min(best, norm(p - (a + e * t)));
  }
  return best;
}

double Footprint::support(Vec2 d) const noexcept {
  double best = -1e300;
  for (const Vec2 v : vertices_) best = std::max(best, dot(v, d));
  return best;
}

}  // namespace walkmate
