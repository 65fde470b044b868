#include "walkmate/clearance/footprint_clearance.hpp"

#include <cmath>
#include <sstream>

#include "clearance/cell_queries.hpp"
#include "walkmate/core/error.hpp"

namespace walkmate {

using clearance_detail::CellMask;

std::string check(const ClearanceConfig& c) {
  std::ostringstream s;
  if (!(c.query_range_m > 0.0 && c.query_range_m <= 20.0)) {
    s << "clearance.query_range = " << c.query_range_m << ": must be in (0, 20] m";
  } else if (!(c.field_max_distance_m > c.query_range_m && c.field_max_distance_m <= 50.0)) {
    s << "clearance.field_max_distance = " << c.field_max_distance_m << ": must be > query_range and <= 50 m";
  }
  return s.str();
}

void FootprintClearance::configure(const OccupancyGrid& grid, const Footprint& footprint,
                                   const ClearanceConfig& config, FieldReuse reuse) {
  const std::string problem = check(config);
  if (!problem.empty()) throw InputError("", "clearance", "", problem);
  if (grid.empty()) throw InputError("", "clearance.grid", "", "the occupancy grid is empty");
  field_.build(grid, config.unknown_is_obstacle, config.field_max_distance_m, reuse);
  config_ = config;
  footprint_ = footprint;
  width_ = grid.width();
  height_ = grid.height();
  resolution_ = grid.resolution();
  map_T_grid_ = grid.map_T_grid();
  mask_.assign(grid.cells().size(), 0);
  for (std::size_t i = 0; i < mask_.size(); ++i) {
    const Cell v = grid.cells()[i];
    mask_[i] = (v == Cell::occupied || (v == Cell::unknown && config.unknown_is_obstacle)) ? 1 : 0;
  }
}

bool FootprintClearance::is_obstacle(int col, int row) const noexcept {
  return CellMask{mask_.data(), width_, height_, resolution_, map_T_grid_}.obstacle(col, row);
}

ClearanceResult FootprintClearance::clearance(const Pose2& map_T_base) const noexcept {
  if (!configured() || !is_finite(map_T_base)) {
    ClearanceResult r;
    r.in_collision = true;
    return r;
  }
  const CellMask m{mask_.data(), width_, height_, resolution_, map_T_grid_};
  return clearance_detail::query_clearance(m, field_, footprint_, map_T_base, config_.query_range_m);
}

bool FootprintClearance::in_collision(const Pose2& map_T_base) const noexcept {
  if (!configured() || !is_finite(map_T_base)) return true;
  const CellMask m{mask_.data(), width_, height_, resolution_, map_T_grid_};
  return clearance_detail::query_collision(m, field_, footprint_, map_T_base);
}

SweepResult FootprintClearance::sweep(const Pose2& map_T_base, Vec2 direction, DirectionFrame frame,
                                      double max_distance_m) const noexcept {
  if (!configured() || !is_finite(map_T_base) || !is_finite(direction)) return SweepResult{};
  const CellMask m{mask_.data(), width_, height_, resolution_, map_T_grid_};
  return clearance_detail::query_sweep(m, footprint_, map_T_base, direction, frame, max_distance_m);
}

}  // namespace walkmate
