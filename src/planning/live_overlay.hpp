#pragma once
// The live obstacles (LiveObstacles: laser hits the prior map does not hold) as the planner's
// second obstacle layer, built on the worker when a new snapshot arrives: a small grid over a
// box around the points with its own distance field and exact footprint clearance. The planner
// takes min(prior, live) for distances and both exact checks inside the ambiguous band, so the
// whole-map masks never need rebuilding (a 6 x 6 m window costs about a millisecond here).
//
// distance() never over-estimates the distance to the nearest live cell: inside the box grown by
// `reach` it is the overlay's field (exact up to the field's cell error, saturated beyond reach),
// outside it is the distance to the points' bounding box (every live cell lies inside it). The
// overlay grid is padded so that its border, which the field and the exact query treat as an
// obstacle, lies farther than reach + circumscribed radius from every pose it is asked about.
#include "walkmate/clearance/footprint.hpp"
#include "walkmate/clearance/footprint_clearance.hpp"
#include "walkmate/clearance/live_obstacles.hpp"
#include "walkmate/core/geometry.hpp"
#include "walkmate/map/occupancy_grid.hpp"

namespace walkmate::planning_detail {

class LiveOverlay {
 public:
  /// Rebuilds from a snapshot (allocates). reach: the distance (m) up to which the overlay's
  /// field must be exact, at least what validity and the clearance cost look at. An empty
  /// snapshot (or one without a usable cell size) gives an empty overlay.
  void build(const LiveObstacles& obstacles, double reach, const Footprint& footprint);
  void clear() noexcept { empty_ = true; }
  bool empty() const noexcept { return empty_; }

  /// Lower bound of the distance from p to the nearest live cell (m); +inf when empty.
  double distance(Vec2 p) const noexcept;
  /// Exact signed clearance of the footprint to the live cells at a pose when they are within
  /// reach of it; beyond that a lower bound (the disc bound). +inf when empty.
  double footprint_clearance(const Pose2& map_T_base) const noexcept;

  /// Bounding box of the live cells' squares (map frame); lo > hi when empty.
  Vec2 lo() const noexcept { return lo_; }
  Vec2 hi() const noexcept { return hi_; }
  double reach() const noexcept { return reach_; }
  /// The overlay's field: valid (a lower bound, exact below reach) inside [lo - reach, hi + reach].
  const DistanceField& field() const noexcept { return exact_.field(); }

 private:
  double box_distance(Vec2 p) const noexcept;

  bool empty_ = true;
  Vec2 lo_{1.0, 1.0}, hi_{0.0, 0.0};
  double reach_ = 0.0, circumscribed_ = 0.0;
  FootprintClearance exact_;
};

}  // namespace walkmate::planning_detail
