#pragma once
// A* over the occupancy grid's cells, 8-connected, on the same distance field and clearance
// rule as the corridor planner: a cell is traversable when the field distance at its centre is
// at least the required distance (footprint circumscribed radius + safety margin, so any yaw
// fits there). It is the reference for reachability and shortest-path length in the planning
// benchmark, and the planner's fallback when OMPL finds nothing within its budget.
#include <cstdint>
#include <vector>

#include "walkmate/clearance/distance_field.hpp"
#include "walkmate/core/geometry.hpp"
#include "walkmate/map/occupancy_grid.hpp"

namespace walkmate {

struct GridPath {
  bool found = false;
  std::vector<Vec2> points;     ///< cell centres from start to goal (map frame)
  double length = 0.0;          ///< length of the 8-connected cell path (m)
  std::vector<Vec2> smoothed;   ///< `points` shortened by line-of-sight over traversable cells
  double smoothed_length = 0.0; ///< length of `smoothed` (m): the any-angle reference length
  std::size_t expanded = 0;     ///< cells expanded by A*
};

/// The field distance a grid cell's centre needs so that every point of the cell, and every
/// straight step to a neighbour's centre, keeps the footprint's circumscribed disc clear of the
/// margin (field distance is 1-Lipschitz): circumscribed + margin + half the cell diagonal.
double grid_required_distance(double circumscribed, double margin, double cell_size) noexcept;

class GridSearch {
 public:
  GridSearch() = default;
  /// Classifies every cell of `grid` (the geometry the field was built from). Allocates. The
  /// same classification made before (same field content key, geometry and required distance;
  /// the last few, process-wide) is copied instead of recomputed.
  GridSearch(const OccupancyGrid& grid, const DistanceField& field, double required_distance);

  /// Live obstacles on top of the prior: first restores the cells the previous call changed,
  /// then gives every cell whose centre lies in the map-frame box [lo, hi] the distance
  /// min(prior, live.distance(centre)) and re-classifies it. The caller's box must hold every
  /// point closer than the required distance to a live obstacle, and `live` must be valid
  /// there. live == nullptr only restores. Connected components stay the prior's: live
  /// obstacles only remove cells, so different components still mean unreachable, and a
  /// search across a live blockage fails by exhausting the component. Allocates (worker side).
  void set_live(const DistanceField* live, Vec2 lo, Vec2 hi);
  double required_distance() const noexcept { return required_; }

  bool traversable(int col, int row) const noexcept {
    return col >= 0 && row >= 0 && col < width_ && row < height_ && mask_[index(col, row)] != 0;
  }
  bool traversable(Vec2 p) const noexcept;
  /// Connected component id of a traversable cell (8-connected), -1 elsewhere.
  int component(Vec2 p) const noexcept;
  /// Whether the straight segment a-b stays on traversable cells (sampled at a quarter cell).
  bool line_of_sight(Vec2 a, Vec2 b) const noexcept;
  /// Shortest 8-connected path between the cells containing start and goal. Reuses scratch
  /// buffers (stamped, so a query costs what it explores, not the map's size): one thread at a
  /// time per GridSearch.
  /// centre_weight > 0 adds centre_weight * (1 - d / centre_distance) per metre on cells whose
  /// field distance d is below centre_distance: routes keep to the middle of doorways (then the
  /// result is no longer the shortest path; 0 gives the reference length).
  GridPath search(Vec2 start, Vec2 goal, double centre_weight = 0.0, double centre_distance = 0.0) const;
  /// The same shortest path problem (no centre weight) by jump point search (Harabor & Grastien
  /// 2011, in the variant that never cuts a corner): on building maps it expands one to two
  /// orders of magnitude fewer cells than search(), which stays as the reference. The path has
  /// the optimal octile length; among equally short paths it may pick another one than search().
  GridPath jump_point_search(Vec2 start, Vec2 goal) const;

  const OccupancyGrid& grid() const noexcept { return grid_; }
  std::size_t traversable_count() const noexcept { return traversable_count_; }

 private:
  int col_of(std::size_t i) const noexcept { return static_cast<int>(i % static_cast<std::size_t>(width_)); }
  int row_of(std::size_t i) const noexcept { return static_cast<int>(i / static_cast<std::size_t>(width_)); }
  std::size_t index(int col, int row) const noexcept {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(col);
  }

  void classify(const DistanceField& field);  // mask_, distance_, components_ from the field
  void build_lines();                         // row_bits_, col_bits_ from mask_
  void set_mask(std::size_t i, std::uint8_t v) noexcept;  // mask_[i] and its two bits
  // The cells of start and goal, when both are traversable and in one component.
  bool connected_cells(Vec2 start, Vec2 goal, int& sc, int& sr, int& gc, int& gr) const noexcept;
  std::uint32_t begin_query() const;                        // the query's "reached" stamp
  void finish(std::size_t s, std::size_t t, GridPath& out) const;  // parents -> points, smoothed

  OccupancyGrid grid_;               // geometry only (cells kept for world_to_cell)
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> mask_;   // 1 = traversable
  // mask_ as lines of bits, for rows -1 .. height (row_bits_, row_words_ words each) and for
  // columns -1 .. width (col_bits_): the jump point search scans 64 cells of a row or column at
  // a time, and the border lines and each line's padding read untraversable, so its scans need
  // no bounds checks (see src/planning/bit_lines.hpp).
  std::vector<std::uint64_t> row_bits_, col_bits_;
  std::size_t row_words_ = 0, col_words_ = 0;
  std::vector<float> distance_;      // field distance at each cell centre (m)
  std::vector<int> components_;      // per cell, -1 = not traversable
  std::size_t traversable_count_ = 0;
  double required_ = 0.0;
  struct Patched {
    std::size_t index;
    std::uint8_t mask;
    float distance;
  };
  std::vector<Patched> patched_;     // prior values of the cells set_live() changed
  mutable std::vector<double> g_;             // scratch: cost-to-come, valid where stamp_ matches
  mutable std::vector<std::int32_t> parent_;  // scratch
  mutable std::vector<std::uint32_t> stamp_;  // scratch: query number that last touched a cell
  mutable std::uint32_t query_ = 0;
};

}  // namespace walkmate
