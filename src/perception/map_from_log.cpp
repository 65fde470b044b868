#include "walkmate/perception/map_from_log.hpp"

#include <filesystem>
#include <sstream>
#include <system_error>

#include "walkmate/core/error.hpp"
#include "walkmate/perception/carmen_log.hpp"

namespace walkmate {

MapFromLogResult build_map_from_log(const std::string& log_path, const MapFromLogOptions& options, LiveMap* map_out) {
  if (!(options.laser_height_m > 0.0 && options.laser_height_m < 1.5)) {
    std::ostringstream v;
    v << options.laser_height_m;
    throw InputError(log_path, "laser_height", v.str(), "must be in (0, 1.5) m");
  }
  PerceptionConfig cfg;
  cfg.resolution_m = options.resolution_m;
  cfg.decay_time_s = 0.0;             // a map of the building: nothing decays
  cfg.rolling_half_extent_m = 0.0;    // and nothing is forgotten
  cfg.max_scan_range_m = options.max_range_m;
  const std::string problem = check(cfg);
  if (!problem.empty()) throw InputError(log_path, "", "", problem);
  SensorLayout layout;  // no robot sensors; only the band matters
  layout.band_min_z_m = 0.0;
  layout.band_max_z_m = 2.0 * options.laser_height_m;

  const CarmenLog log = read_carmen_log(log_path);
  LiveMap local;
  LiveMap& map = map_out ? *map_out : local;
  map.configure(cfg, layout);
  MapFromLogResult r;
  r.scans_read = log.scans.size();
  for (const CarmenScan& s : log.scans) {
    if (map.insert_scan(carmen_scan_view(s, options.laser_height_m), s.stamp) == Status::ok) ++r.scans_inserted;
  }
  map.maintain(log.scans.back().stamp, log.scans.back().pose.position());
  map.project(r.grid);
  r.rejected = map.rejected_counts();
  r.occupied_cells = r.grid.count(Cell::occupied);
  r.free_cells = r.grid.count(Cell::free);
  return r;
}

MapFromLogResult map_from_log(const std::string& log_path, const std::string& out_dir, const MapFromLogOptions& options) {
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw InputError(out_dir, "--out", out_dir, "cannot create the folder: " + ec.message());
  LiveMap map;
  MapFromLogResult r = build_map_from_log(log_path, options, &map);
  const std::filesystem::path dir(out_dir);
  map.write_bt((dir / "map.bt").string());
  save_map_server(r.grid, (dir / "map.yaml").string());
  return r;
}

}  // namespace walkmate
