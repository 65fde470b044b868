#pragma once
// A 2D Euclidean distance field over an occupancy grid (the base's height band projected to the
// floor): the fast clearance path for the planner's validity checks and the blender's
// constraint linearisation. Queries are noexcept and allocation-free.
//
// Contract (checked by randomized tests against brute force): distance() never over-estimates
// the true distance from the point to the nearest obstacle cell (the cell's square, not its
// centre), and under-estimates it by at most one cell.
//
// How the contract is met: the field samples the grid's vertices (cell corners), where the
// distance to the nearest obstacle square is exactly the distance to the nearest obstacle
// vertex, so an integer EDT over the (W+1) x (H+1) vertex lattice is exact there. Between
// samples the true distance is a minimum of convex functions; bilinear interpolation of a convex
// distance over one cell over-estimates by at most (2 - sqrt 2) / 4 cell (about 0.146, at the
// cell centre next to an obstacle corner), so queries subtract that margin. The interpolant of a
// 1-Lipschitz function under-estimates by at most sqrt(2) / 2 cell, so the total under-estimate
// is at most about 0.854 cell.
#include <cstdint>
#include <vector>

#include "walkmate/core/geometry.hpp"
#include "walkmate/map/occupancy_grid.hpp"

namespace walkmate {

/// Whether DistanceField::build() shares its work with other builds of the same grid.
enum class FieldReuse {
  shared,  ///< look the grid up among the last few built (process-wide), store the result there
  none,    ///< a one-off grid (a live overlay): build it, and keep it out of the shared store
};

class DistanceField {
 public:
  DistanceField() = default;

  /// Builds the field over the whole grid. Obstacles: occupied cells, and unknown cells when
  /// unknown_is_obstacle (the default: unknown is not traversable). Distances saturate at
  /// max_distance_m. Outside the grid everything is an obstacle (distance 0).
  /// Builds of a grid built before (the last few grids, process-wide, thread-safe) copy that
  /// result, so every controller of a benchmark run shares the work of the first (unless
  /// reuse is none: the distances are the same, only content_key() stays 0).
  void build(const OccupancyGrid& grid, bool unknown_is_obstacle = true, double max_distance_m = 5.0,
             FieldReuse reuse = FieldReuse::shared);

  /// Recomputes only the cells whose distance can change when the cells in the map-frame box
  /// [lo, hi] changed in `grid` (same geometry as the grid the field was built from).
  void update_region(const OccupancyGrid& grid, Vec2 lo, Vec2 hi);

  bool empty() const noexcept { return distances_.empty() && window_seed_.empty(); }
  int width() const noexcept { return width_; }    ///< cells of the grid (vertices: width + 1)
  int height() const noexcept { return height_; }
  const Pose2& map_T_grid() const noexcept { return map_T_grid_; }
  /// The margin (m) subtracted from the interpolated vertex distances (see the contract above).
  double interpolation_margin() const noexcept { return margin_m_; }
  /// Exact distance (m, saturated) at grid vertex (i, j), 0 <= i <= width, 0 <= j <= height.
  double vertex_distance(int i, int j) const noexcept { return vertex_value(i, j); }
  double resolution() const noexcept { return resolution_; }
  double max_distance() const noexcept { return max_distance_m_; }
  /// Names the field's content while it is as build() left it: fields with the same non-zero key
  /// hold the same distances (per-map results derived from a field can be shared by key). 0
  /// after update_region().
  std::uint64_t content_key() const noexcept { return content_key_; }

  /// Distance (m) from map point p to the nearest obstacle, bilinear between cell samples.
  double distance(Vec2 p) const noexcept;
  /// Same, and the gradient of the distance (map frame, points away from the obstacle).
  double distance_and_gradient(Vec2 p, Vec2& gradient) const noexcept;

 private:
  int width_ = 0, height_ = 0;
  double resolution_ = 0.0;
  double max_distance_m_ = 5.0;
  bool unknown_is_obstacle_ = true;
  Pose2 map_T_grid_{};
  double cos_yaw_ = 1.0, sin_yaw_ = 0.0;
  double inv_resolution_ = 0.0;
  double margin_m_ = 0.0;
  std::uint64_t content_key_ = 0;
  // Exact saturated distances per grid vertex (cell corner), (width+1) x (height+1), row-major,
  // row 0 = min y (the header first said "per cell centre"; vertices make the EDT exact).
  std::vector<float> distances_;

  // The real-time window (LocalClearanceMap) changes every cycle but is read at a few points
  // per cycle: it keeps only the vertex seeds (sized once, no allocation afterwards) and
  // computes a vertex's exact distance when a query reads it, the same value the EDT would give.
  friend class LocalClearanceMap;
  void configure_window(int width, int height, double resolution, double max_distance_m);
  /// cell_obstacle: width x height bytes (non-zero = obstacle). Outside is an obstacle.
  void set_window(const std::uint8_t* cell_obstacle, const Pose2& map_T_grid) noexcept;
  void set_geometry(int width, int height, double resolution, const Pose2& map_T_grid, double max_distance_m);
  /// The stored distance at vertex (i, j), or in window mode the exact one from the seeds.
  float vertex_value(int i, int j) const noexcept;
  float window_vertex(int i, int j) const noexcept;
  std::vector<std::uint8_t> window_seed_;  // window mode: (width+1) x (height+1) vertex seeds
};

}  // namespace walkmate
