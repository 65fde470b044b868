#pragma once
// Building a map from a recorded laser log (walkmate-bench map-from-log): every FLASER scan of
// a CARMEN log into one OctoMap, written as DIR/map.bt and projected to DIR/map.yaml + map.pgm.
#include <cstddef>
#include <string>

#include "walkmate/map/occupancy_grid.hpp"
#include "walkmate/perception/live_map.hpp"

namespace walkmate {

struct MapFromLogOptions {
  double resolution_m = 0.05;
  /// Readings beyond this carve free space up to it and mark nothing (CARMEN's 80+ m "no
  /// return" always counts as no return).
  double max_range_m = 20.0;
  /// The laser plane's height above the floor; the projected band is [0, 2 * height_m].
  double laser_height_m = 0.3;
};

struct MapFromLogResult {
  std::size_t scans_read = 0;
  std::size_t scans_inserted = 0;
  RejectCounts rejected;  ///< scans the map refused (e.g. time stamps going backwards)
  std::size_t occupied_cells = 0, free_cells = 0;
  OccupancyGrid grid;     ///< the projection, in the log's frame
};

/// Builds the map of a CARMEN log in memory (no decay, no rolling bounds). Throws InputError for
/// an unreadable or malformed log.
MapFromLogResult build_map_from_log(const std::string& log_path, const MapFromLogOptions& options,
                                    LiveMap* map_out = nullptr);

/// build_map_from_log() and writes out_dir/map.bt, out_dir/map.yaml and out_dir/map.pgm
/// (out_dir is created). Throws InputError naming the file on any failure.
MapFromLogResult map_from_log(const std::string& log_path, const std::string& out_dir, const MapFromLogOptions& options);

}  // namespace walkmate
