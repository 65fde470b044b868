#include "walkmate/planning/planning_config.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planning/planning_fields.hpp"

namespace walkmate {

double circumscribed_radius(const std::vector<Vec2>& footprint) {
  double r = 0.0;
  for (const Vec2& p : footprint) r = std::max(r, norm(p));
  return r;
}

double inscribed_radius(const std::vector<Vec2>& footprint) {
  if (footprint.size() < 3) return 0.0;
  double r = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < footprint.size(); ++i) {
    const Vec2 a = footprint[i], b = footprint[(i + 1) % footprint.size()];
    const double len = norm(b - a);
    if (len <= 0.0) continue;
    // Signed distance of the origin to the edge's line; positive inside a CCW polygon.
    const double d = cross(b - a, Vec2{} - a) / len;
    if (d <= 0.0) return 0.0;
    r = std::min(r, d);
  }
  return std::isfinite(r) ? r : 0.0;
}

std::string check(const PlanningConfig& c) { return schema::check_fields(c, "planning"); }

}  // namespace walkmate
