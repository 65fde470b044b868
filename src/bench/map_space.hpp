#pragma once
// The free space of one building map as the scenario generator samples it: the map_server grid,
// its distance field, and the planner's own grid search over cells where Pepper's shell (its
// circumscribed disc plus the planner's safety margin) fits in any yaw.
#include <cstdint>
#include <string>
#include <vector>

#include "walkmate/clearance/distance_field.hpp"
#include "walkmate/core/geometry.hpp"
#include "walkmate/map/occupancy_grid.hpp"
#include "walkmate/planning/grid_search.hpp"

namespace walkmate::bench {

/// Clearance (m, field distance) a route's turning points and a walk's start keep: room for the
/// shell and for the person walking behind or beside it.
inline constexpr double kRoomyClearance = 0.6;

class MapSpace {
 public:
  /// Loads the map and builds the field and the search. Throws InputError for a bad map, and
  /// when no cell of the map has kRoomyClearance.
  explicit MapSpace(const std::string& map_yaml);

  const std::string& stem() const noexcept { return stem_; }
  const OccupancyGrid& grid() const noexcept { return grid_; }
  const DistanceField& field() const noexcept { return field_; }
  GridSearch& search() noexcept { return search_; }
  const GridSearch& search() const noexcept { return search_; }
  double clearance(Vec2 p) const noexcept { return field_.distance(p); }

  /// Cell centres with at least kRoomyClearance, all in the largest connected component.
  std::size_t roomy_count() const noexcept { return roomy_.size(); }
  Vec2 roomy_point(std::size_t i) const noexcept;
  /// Whether p is traversable for the shell and in the largest component.
  bool in_main_space(Vec2 p) const noexcept;

  /// Whether every point of segment a-b (sampled at half a cell) has at least min_clearance.
  bool segment_clear(Vec2 a, Vec2 b, double min_clearance) const noexcept;
  /// How far from p along the unit direction dir the clearance stays >= min_clearance (at most
  /// max_length).
  double free_run(Vec2 p, Vec2 dir, double min_clearance, double max_length) const noexcept;

 private:
  std::string stem_;
  OccupancyGrid grid_;
  DistanceField field_;
  GridSearch search_;
  int main_component_ = -1;
  std::vector<std::uint32_t> roomy_;  // cell indices
};

}  // namespace walkmate::bench
