// walkmate-bench map-from-log's library side: the files it writes read back as the same map.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "walkmate/core/error.hpp"
#include "walkmate/perception/map_from_log.hpp"

namespace walkmate {
namespace {

TEST(MapFromLog, WritesBtAndMapServerFilesThatReadBack) {
  const std::string dir = ::testing::TempDir() + "/walkmate_map_from_log_intel";
  std::filesystem::remove_all(dir);
  const MapFromLogResult r = map_from_log(WALKMATE_MAPS_DIR "/laser/intel_lab_corrected.log", dir, MapFromLogOptions{});
  ASSERT_TRUE(std::filesystem::exists(dir + "/map.bt"));
  ASSERT_TRUE(std::filesystem::exists(dir + "/map.pgm"));
  // The map_server pair holds exactly the projected grid.
  const OccupancyGrid grid = load_map_server(dir + "/map.yaml");
  EXPECT_EQ(grid.width(), r.grid.width());
  EXPECT_EQ(grid.height(), r.grid.height());
  EXPECT_NEAR(grid.map_T_grid().x, r.grid.map_T_grid().x, 1e-6);
  EXPECT_NEAR(grid.map_T_grid().y, r.grid.map_T_grid().y, 1e-6);
  EXPECT_EQ(grid.cells(), r.grid.cells());
  // The Intel lab spans about 29 m (SOURCES.md); the grid covers what the laser saw.
  EXPECT_GT(r.grid.width() * r.grid.resolution(), 25.0);
  EXPECT_LT(r.grid.width() * r.grid.resolution(), 60.0);
  // The OctoMap, read back as a prior and projected on the same grid, gives the same cells.
  PerceptionConfig cfg;
  SensorLayout layout;
  layout.band_max_z_m = 0.6;
  LiveMap m;
  m.configure(cfg, layout);
  m.load_octomap_file(dir + "/map.bt");
  OccupancyGrid again(r.grid.width(), r.grid.height(), r.grid.resolution(), r.grid.map_T_grid());
  m.project(again);
  EXPECT_EQ(again.cells(), r.grid.cells());
}

TEST(MapFromLog, BadOptionsAndBadLogNameTheProblem) {
  const std::string dir = ::testing::TempDir() + "/walkmate_map_from_log_bad";
  MapFromLogOptions o;
  o.resolution_m = 0.0;
  try {
    map_from_log(WALKMATE_MAPS_DIR "/laser/intel_lab_corrected.log", dir, o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("perception.resolution"), std::string::npos) << e.what();
  }
  const std::string bad = ::testing::TempDir() + "/walkmate_bad.log";
  std::ofstream(bad) << "FLASER 2 1.0 1.0 0 0 0 0 0 0 1.0 host\n";
  try {
    map_from_log(bad, dir, MapFromLogOptions{});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), bad);
    EXPECT_EQ(e.line(), 1);
  }
}

}  // namespace
}  // namespace walkmate
