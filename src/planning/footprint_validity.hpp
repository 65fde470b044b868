#pragma once
// Whether the base's footprint at a pose keeps the safety margin to every obstacle, answered
// from the distance field in three bands:
//   field distance >= circumscribed radius + margin  -> clear (any yaw fits),
//   field distance <  inscribed radius + margin      -> in collision (no yaw fits),
//   otherwise                                        -> the footprint polygon is checked: exactly
//     by the clearance module's FootprintClearance when given, else by boundary samples.
// The field never over-estimates the distance, so "clear" is never wrong; it under-estimates by
// at most a cell, so near-band poses may be rejected conservatively.
// With a LiveOverlay set, "field distance" is min(prior field, live overlay) and the exact band
// check asks both the prior's FootprintClearance and the overlay's.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "walkmate/clearance/distance_field.hpp"
#include "walkmate/clearance/footprint_clearance.hpp"
#include "walkmate/core/geometry.hpp"
#include "planning/live_overlay.hpp"

namespace walkmate::planning_detail {

class FootprintValidity {
 public:
  FootprintValidity() = default;
  /// footprint: convex CCW polygon in the base frame; field must outlive this object.
  FootprintValidity(const DistanceField* field, const std::vector<Vec2>& footprint, double margin,
                    const FootprintClearance* exact = nullptr);

  /// The live obstacles on top of the field (nullptr: none); must outlive this object.
  void set_live(const LiveOverlay* live) noexcept { live_ = live != nullptr && !live->empty() ? live : nullptr; }
  /// Every valid() and slack() adds one to *counter (nullptr: not counted): the work a
  /// simulated run's planning budget is measured in (planning_clock.hpp).
  void count_checks_into(std::uint64_t* counter) noexcept { checks_ = counter; }
  /// Distance from p to the nearest obstacle, prior or live (a lower bound, m).
  double distance(Vec2 p) const noexcept {
    const double d = field_->distance(p);
    return live_ != nullptr ? std::min(d, live_->distance(p)) : d;
  }

  bool valid(const Pose2& map_T_base) const noexcept;
  /// Field distance at the base origin minus the circumscribed radius: a yaw-independent lower
  /// bound of the footprint's clearance (negative near obstacles).
  double clearance_lower_bound(Vec2 p) const noexcept;
  /// Footprint clearance at a pose: exact (FootprintClearance) when given, else the smallest
  /// field distance along the footprint boundary (a lower bound, exact up to the field's error).
  double footprint_clearance(const Pose2& map_T_base) const noexcept;
  /// Clearance beyond the margin at a pose (>= 0), or a negative value when the pose is not
  /// valid(): what the motion checks march by. One exact query where valid() then
  /// footprint_clearance() would make two.
  double slack(const Pose2& map_T_base) const noexcept;

  double circumscribed() const noexcept { return circumscribed_; }
  double inscribed() const noexcept { return inscribed_; }
  double margin() const noexcept { return margin_; }
  const DistanceField* field() const noexcept { return field_; }

 private:
  bool polygon_clear(const Pose2& map_T_base) const noexcept;

  const DistanceField* field_ = nullptr;
  const FootprintClearance* exact_ = nullptr;
  const LiveOverlay* live_ = nullptr;
  std::uint64_t* checks_ = nullptr;
  double margin_ = 0.0, circumscribed_ = 0.0, inscribed_ = 0.0;
  double sample_slack_ = 0.0;            // half the boundary sample spacing
  std::vector<Vec2> boundary_samples_;   // base frame, spacing <= half a field cell
  std::vector<Vec2> interior_samples_;   // base frame, lattice outside the inscribed disc
};

}  // namespace walkmate::planning_detail
