#include "walkmate/map/occupancy_grid.hpp"

#include <algorithm>
#include <cmath>

namespace walkmate {

OccupancyGrid::OccupancyGrid(int width, int height, double resolution, const Pose2& map_T_grid, Cell fill)
    : width_(width),
      height_(height),
      resolution_(resolution),
      map_T_grid_(map_T_grid),
      cos_yaw_(std::cos(map_T_grid.yaw)),
      sin_yaw_(std::sin(map_T_grid.yaw)),
      cells_(static_cast<std::size_t>(std::max(width, 0)) * static_cast<std::size_t>(std::max(height, 0)), fill) {}

bool OccupancyGrid::world_to_cell(Vec2 p, int& col, int& row) const noexcept {
  if (empty()) return false;
  // map_T_grid_.inverse_transform(p) with the cached rotation (same arithmetic, same result).
  const Vec2 d = p - map_T_grid_.position();
  const Vec2 g{cos_yaw_ * d.x + sin_yaw_ * d.y, -sin_yaw_ * d.x + cos_yaw_ * d.y};
  const double cx = std::floor(g.x / resolution_);
  const double cy = std::floor(g.y / resolution_);
  if (!(cx >= 0.0 && cy >= 0.0 && cx < width_ && cy < height_)) return false;  // also rejects NaN
  col = static_cast<int>(cx);
  row = static_cast<int>(cy);
  return true;
}

Vec2 OccupancyGrid::cell_center(int col, int row) const noexcept {
  const double u = (col + 0.5) * resolution_, v = (row + 0.5) * resolution_;
  return Vec2{cos_yaw_ * u - sin_yaw_ * v, sin_yaw_ * u + cos_yaw_ * v} + map_T_grid_.position();
}

Cell OccupancyGrid::at_world(Vec2 p) const noexcept {
  int c = 0, r = 0;
  return world_to_cell(p, c, r) ? at(c, r) : Cell::unknown;
}

std::size_t OccupancyGrid::count(Cell c) const noexcept {
  return static_cast<std::size_t>(std::count(cells_.begin(), cells_.end(), c));
}

}  // namespace walkmate
