#pragma once
// Exact clearance of the footprint over a static occupancy grid (the prior map): signed distance
// with witness points, contact test, and the directional (swept) query. The distance field
// culls the cells; the exact part is an analytic convex-polygon-to-square computation, equal to
// FCL's distance between the extruded footprint and the grid's boxes (see the tests), at a
// fraction of its cost. All queries are noexcept and allocation-free.
#include <cstdint>
#include <string>
#include <vector>

#include "walkmate/clearance/clearance_types.hpp"
#include "walkmate/clearance/distance_field.hpp"
#include "walkmate/clearance/footprint.hpp"
#include "walkmate/map/occupancy_grid.hpp"

namespace walkmate {

struct ClearanceConfig {
  /// Unknown cells are obstacles (default true: unknown is not traversable).
  bool unknown_is_obstacle = true;
  /// Saturation of the culling distance field (m), default 3.0. Must exceed query_range_m.
  double field_max_distance_m = 3.0;
  /// clearance() is exact up to this distance (m), default 2.0; beyond it the result is flagged
  /// beyond_range and carries a lower bound. Bigger ranges examine more cells.
  double query_range_m = 2.0;
};

/// Empty when usable; else "clearance.<key> = value: rule".
std::string check(const ClearanceConfig& config);

class FootprintClearance {
 public:
  FootprintClearance() = default;
  /// Builds the obstacle mask and the distance field (allocates). Throws InputError.
  void configure(const OccupancyGrid& grid, const Footprint& footprint, const ClearanceConfig& config = {},
                 FieldReuse reuse = FieldReuse::shared);
  bool configured() const noexcept { return !mask_.empty(); }

  /// Exact signed clearance of the footprint at map_T_base. Unconfigured: in collision.
  ClearanceResult clearance(const Pose2& map_T_base) const noexcept;
  /// True when the footprint overlaps or touches an obstacle cell (or leaves the grid).
  bool in_collision(const Pose2& map_T_base) const noexcept;
  /// How far the base can translate along `direction` (given in `frame`) before contact, up to
  /// max_distance_m; the footprint keeps its heading.
  SweepResult sweep(const Pose2& map_T_base, Vec2 direction, DirectionFrame frame, double max_distance_m) const noexcept;

  const DistanceField& field() const noexcept { return field_; }
  const Footprint& footprint() const noexcept { return footprint_; }
  const ClearanceConfig& config() const noexcept { return config_; }
  /// The obstacle mask (row-major, row 0 = min y); outside the grid is an obstacle.
  bool is_obstacle(int col, int row) const noexcept;

 private:
  ClearanceConfig config_;
  Footprint footprint_;
  DistanceField field_;
  std::vector<std::uint8_t> mask_;
  int width_ = 0, height_ = 0;
  double resolution_ = 0.0;
  Pose2 map_T_grid_;
};

}  // namespace walkmate
