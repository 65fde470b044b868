#pragma once
// A 2D occupancy grid in the map frame: the static prior map of a building (ROS map_server
// PGM + YAML) and the 2D projection of the live OctoMap. Row 0 is the min-y edge (as in ROS
// nav_msgs/OccupancyGrid), unlike the PGM image whose row 0 is the top.
#include <cstdint>
#include <string>
#include <vector>

#include "walkmate/core/geometry.hpp"

namespace walkmate {

enum class Cell : std::uint8_t { free = 0, occupied = 1, unknown = 2 };

class OccupancyGrid {
 public:
  OccupancyGrid() = default;
  /// map_T_grid places the grid's lower-left corner (cell (0,0)'s outer corner) in the map frame;
  /// its yaw rotates the whole grid (the map_server origin yaw).
  OccupancyGrid(int width, int height, double resolution, const Pose2& map_T_grid, Cell fill = Cell::unknown);

  int width() const noexcept { return width_; }
  int height() const noexcept { return height_; }
  double resolution() const noexcept { return resolution_; }
  const Pose2& map_T_grid() const noexcept { return map_T_grid_; }
  bool empty() const noexcept { return cells_.empty(); }

  bool contains(int col, int row) const noexcept { return col >= 0 && row >= 0 && col < width_ && row < height_; }
  Cell at(int col, int row) const noexcept { return cells_[index(col, row)]; }
  void set(int col, int row, Cell c) noexcept { cells_[index(col, row)] = c; }
  std::size_t index(int col, int row) const noexcept {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(col);
  }

  /// Cell containing map point p; false (and indices untouched) when p is outside the grid.
  bool world_to_cell(Vec2 p, int& col, int& row) const noexcept;
  /// Centre of a cell in the map frame.
  Vec2 cell_center(int col, int row) const noexcept;
  /// The cell at a map point; unknown outside the grid (unknown is not traversable).
  Cell at_world(Vec2 p) const noexcept;

  const std::vector<Cell>& cells() const noexcept { return cells_; }
  std::size_t count(Cell c) const noexcept;

 private:
  int width_ = 0;
  int height_ = 0;
  double resolution_ = 0.0;
  Pose2 map_T_grid_{};
  // cos/sin of map_T_grid_.yaw, once: world_to_cell() and cell_center() sit in the planner's
  // inner loops (line-of-sight sampling, A*), where a sin/cos per call was a third of the time.
  double cos_yaw_ = 1.0;
  double sin_yaw_ = 0.0;
  std::vector<Cell> cells_;
};

/// What the map_server YAML said, besides the grid itself.
struct MapServerMetadata {
  std::string yaml_path;
  std::string image_path;       ///< resolved against the YAML's folder
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  bool negate = false;
  std::string mode = "trinary"; ///< trinary | scale | raw, as map_server reads them (docs/scenarios.md)
};

/// Loads a ROS map_server map: the YAML and its image, an 8/16-bit binary or ASCII PGM or a PNG
/// (grey, grey + alpha, RGB, RGBA, palette). Pixels are read in the YAML's `mode` as
/// map_server reads them: in trinary, occ = 1 - the pixel's mean shade (the shade with negate),
/// occupied if occ > occupied_thresh, free if occ < free_thresh, else unknown; scale and raw as
/// docs/scenarios.md ("Map images") gives them, a probability between free and occupied being
/// an unknown cell. Throws InputError naming the file, key and value.
OccupancyGrid load_map_server(const std::string& yaml_path, MapServerMetadata* metadata = nullptr);

/// Writes yaml_path and a PGM next to it (same stem): 254 free, 0 occupied, 205 unknown,
/// thresholds 0.65 / 0.196, so load_map_server() reads back the same grid.
void save_map_server(const OccupancyGrid& grid, const std::string& yaml_path);

}  // namespace walkmate
