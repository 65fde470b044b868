#include "planning/footprint_validity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "walkmate/planning/planning_config.hpp"

namespace walkmate::planning_detail {

FootprintValidity::FootprintValidity(const DistanceField* field, const std::vector<Vec2>& footprint, double margin,
                                     const FootprintClearance* exact)
    : field_(field), exact_(exact), margin_(margin) {
  circumscribed_ = circumscribed_radius(footprint);
  inscribed_ = inscribed_radius(footprint);
  const double res = field != nullptr && field->resolution() > 0.0 ? field->resolution() : 0.05;
  const double spacing = 0.5 * res;
  sample_slack_ = 0.5 * spacing;
  for (std::size_t i = 0; i < footprint.size(); ++i) {
    const Vec2 a = footprint[i], b = footprint[(i + 1) % footprint.size()];
    const int n = std::max(1, static_cast<int>(std::ceil(norm(b - a) / spacing)));
    for (int k = 0; k < n; ++k) boundary_samples_.push_back(a + (b - a) * (static_cast<double>(k) / n));
  }
  // An obstacle strictly inside the polygon further than the margin from its boundary would be
  // missed by boundary samples alone. Inside the inscribed disc the centre test excludes it;
  // between disc and boundary a lattice of half-cell spacing catches any obstacle cell (its
  // covering radius res/(2 sqrt 2) is below half a cell, whatever the yaw).
  if (margin_ + sample_slack_ < circumscribed_ - inscribed_) {
    for (double x = -circumscribed_; x <= circumscribed_; x += spacing)
      for (double y = -circumscribed_; y <= circumscribed_; y += spacing) {
        const Vec2 p{x, y};
        if (norm(p) <= inscribed_) continue;
        bool inside = true;
        for (std::size_t i = 0; i < footprint.size() && inside; ++i) {
          const Vec2 a = footprint[i], b = footprint[(i + 1) % footprint.size()];
          inside = cross(b - a, p - a) >= 0.0;
        }
        if (inside) interior_samples_.push_back(p);
      }
  }
}

double FootprintValidity::clearance_lower_bound(Vec2 p) const noexcept {
  return distance(p) - circumscribed_;
}

bool FootprintValidity::valid(const Pose2& map_T_base) const noexcept {
  if (checks_ != nullptr) ++*checks_;
  const double d = distance(map_T_base.position());
  if (d >= circumscribed_ + margin_) return true;
  if (d < inscribed_ + margin_) return false;
  return polygon_clear(map_T_base);
}

bool FootprintValidity::polygon_clear(const Pose2& map_T_base) const noexcept {
  if (exact_ != nullptr) {
    if (exact_->clearance(map_T_base).distance < margin_) return false;
    return live_ == nullptr || live_->footprint_clearance(map_T_base) >= margin_;
  }
  const double need = margin_ + sample_slack_;
  for (const Vec2& s : boundary_samples_)
    if (distance(map_T_base.transform(s)) < need) return false;
  // Interior lattice points must not be inside an obstacle cell: the field is 0 there.
  for (const Vec2& s : interior_samples_)
    if (distance(map_T_base.transform(s)) <= 0.0) return false;
  return true;
}

double FootprintValidity::slack(const Pose2& map_T_base) const noexcept {
  if (checks_ != nullptr) ++*checks_;
  const double d = distance(map_T_base.position());
  if (d >= circumscribed_ + margin_) return d - circumscribed_ - margin_;
  if (d < inscribed_ + margin_) return -1.0;
  if (exact_ == nullptr) return polygon_clear(map_T_base) ? std::max(0.0, footprint_clearance(map_T_base) - margin_) : -1.0;
  // valid() in the band is exactly "prior and live footprint clearance >= margin".
  const double c = footprint_clearance(map_T_base) - margin_;
  return c >= 0.0 ? c : -1.0;
}

double FootprintValidity::footprint_clearance(const Pose2& map_T_base) const noexcept {
  if (exact_ != nullptr) {
    const double prior = exact_->clearance(map_T_base).distance;
    return live_ != nullptr ? std::min(prior, live_->footprint_clearance(map_T_base)) : prior;
  }
  double d = std::numeric_limits<double>::infinity();
  for (const Vec2& s : boundary_samples_) d = std::min(d, distance(map_T_base.transform(s)));
  return d - sample_slack_;
}

}  // namespace walkmate::planning_detail
