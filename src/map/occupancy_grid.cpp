#include "walkmate/map/occupancy_grid.hpp"

#include <algorithm>
#include <cmath>

namespace walkmate {

OccupancyGrid::OccupancyGrid(int width, int height, double resolution, const Pose2& map_T_grid, Cell fill)
    : width_(width),
      height_(height),
      resolution_(resolution),
      map_T_grid_(map_T_grid),
      cells_(static_cast<std::size_t>(std::max(width, 0)) * static_cast<std::size_t>(std::max(height, 0)), fill) {}

bool OccupancyGrid::world_to_cell(Vec2 p, int& col, int& row) const noexcept {
  if (empty()) return false;
  const Vec2 g = map_T_grid_.inverse_transform(p);
  const double cx = std::floor(g.x / resolution_);
  const double cy = std::floor(g.y / resolution_);
  if (!(cx >= 0.0 && cy >= 0.0 && cx < width_ && cy < height_)) return false;  // also rejects NaN
  col = static_cast<int>(cx);
  row = static_cast<int>(cy);
  return true;
}

Vec2 OccupancyGrid::cell_center(int col, int row) const noexcept {
  return map_T_grid_.transform({(col + 0.5) * resolution_, (row + 0.5) * resolution_});
}

Cell OccupancyGrid::at_world(Vec2 p) const noexcept {
  int c = 0, r = 0;
  return world_to_cell(p, c, r) ? at(c, r) : Cell::unknown;
}

std::size_t OccupancyGrid::count(Cell c) const noexcept {
  return static_cast<std::size_t>(std::count(cells_.begin(), cells_.end(), c));
}

}  // namespace walkmate
