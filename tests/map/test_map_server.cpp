// ROS map_server import/export over the six real maps of maps/ (figures in maps/SOURCES.md).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "walkmate/core/error.hpp"
#include "walkmate/map/occupancy_grid.hpp"

using namespace walkmate;
namespace fs = std::filesystem;

namespace {
const std::string kMaps = WALKMATE_MAPS_DIR;

struct Expected {
  const char* name;
  int width, height;
  double resolution, free, occupied;
};

// Cell counts of the trinary classification, as independently measured in SOURCES.md.
constexpr Expected kExpected[] = {
    {"willow_garage", 566, 608, 0.10, 0.317, 0.002}, {"intel_lab", 579, 581, 0.05, 0.574, 0.089},
    {"ut_gdc_3ne", 1857, 573, 0.05, 0.429, 0.032},   {"mit_stata_basement", 1730, 1300, 0.0504, 0.138, 0.008},
    {"aaf_care_home", 1101, 2853, 0.05, 0.208, 0.015}, {"g4s_office", 657, 731, 0.05, 0.319, 0.031},
};

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("walkmate_map_test_" + std::to_string(::getpid())) / name;
  fs::create_directories(d.parent_path());
  return d;
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}
}  // namespace

class RealMap : public ::testing::TestWithParam<Expected> {};

TEST_P(RealMap, LoadsWithTheDocumentedSizeAndCellClasses) {
  const Expected& e = GetParam();
  MapServerMetadata meta;
  const OccupancyGrid g = load_map_server(kMaps + "/" + e.name + ".yaml", &meta);
  EXPECT_EQ(g.width(), e.width);
  EXPECT_EQ(g.height(), e.height);
  EXPECT_DOUBLE_EQ(g.resolution(), e.resolution);
  const double n = static_cast<double>(g.cells().size());
  EXPECT_NEAR(static_cast<double>(g.count(Cell::free)) / n, e.free, 0.0015) << e.name;
  EXPECT_NEAR(static_cast<double>(g.count(Cell::occupied)) / n, e.occupied, 0.0015) << e.name;
}

INSTANTIATE_TEST_SUITE_P(SixBuildings, RealMap, ::testing::ValuesIn(kExpected),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(MapServer, ImageRowZeroIsTheTopEdge) {
  // A 3 x 2 image: top row black (occupied), bottom row white (free).
  const fs::path dir = scratch("rows");
  fs::create_directories(dir);
  write(dir / "m.pgm", std::string("P5\n3 2\n255\n") + std::string(3, '\0') + std::string(3, '\xff'));
  write(dir / "m.yaml", "image: m.pgm\nresolution: 0.5\norigin: [1.0, 2.0, 0.0]\nnegate: 0\n"
                        "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const OccupancyGrid g = load_map_server((dir / "m.yaml").string());
  EXPECT_EQ(g.at(0, 0), Cell::free);      // row 0 = min y = bottom of the image
  EXPECT_EQ(g.at(0, 1), Cell::occupied);
  // Cell centres: x = ox + (col + 0.5) res, y = oy + (row + 0.5) res.
  EXPECT_NEAR(g.cell_center(2, 1).x, 2.25, 1e-12);
  EXPECT_NEAR(g.cell_center(2, 1).y, 2.75, 1e-12);
  EXPECT_EQ(g.at_world({1.1, 2.9}), Cell::occupied);
  EXPECT_EQ(g.at_world({1.1, 2.1}), Cell::free);
  EXPECT_EQ(g.at_world({0.0, 0.0}), Cell::unknown);  // outside: not traversable
}

TEST(MapServer, NegateInvertsTheClassification) {
  const fs::path dir = scratch("negate");
  fs::create_directories(dir);
  write(dir / "m.pgm", std::string("P5\n2 1\n255\n") + std::string(1, '\0') + std::string(1, '\xff'));
  write(dir / "m.yaml", "image: m.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 1\n");
  const OccupancyGrid g = load_map_server((dir / "m.yaml").string());
  EXPECT_EQ(g.at(0, 0), Cell::free);      // black with negate: p = 0
  EXPECT_EQ(g.at(1, 0), Cell::occupied);  // white with negate: p = 1
}

TEST(MapServer, OriginYawRotatesTheGrid) {
  // mit_stata_basement has origin yaw 3.14: the grid extends toward -x and -y from the origin.
  const OccupancyGrid g = load_map_server(kMaps + "/mit_stata_basement.yaml");
  const Vec2 c = g.cell_center(0, 0);
  EXPECT_NEAR(g.map_T_grid().yaw, 3.14, 1e-12);
  EXPECT_LT(c.x, 25.9);
  EXPECT_LT(c.y, 48.5);
  int col = -1, row = -1;
  ASSERT_TRUE(g.world_to_cell(g.cell_center(100, 200), col, row));
  EXPECT_EQ(col, 100);
  EXPECT_EQ(row, 200);
}

TEST(MapServer, IntelLabUsesItsOwnThresholds) {
  // 230 is the unknown fill: with intel's 0.2 / 0.05 thresholds it is unknown, not free.
  MapServerMetadata meta;
  const OccupancyGrid g = load_map_server(kMaps + "/intel_lab.yaml", &meta);
  EXPECT_DOUBLE_EQ(meta.occupied_thresh, 0.2);
  EXPECT_DOUBLE_EQ(meta.free_thresh, 0.05);
  EXPECT_GT(g.count(Cell::unknown), g.cells().size() / 4);
}

TEST(MapServer, SaveThenLoadGivesTheSameGrid) {
  const OccupancyGrid g = load_map_server(kMaps + "/g4s_office.yaml");
  const fs::path dir = scratch("roundtrip");
  fs::create_directories(dir);
  save_map_server(g, (dir / "copy.yaml").string());
  const OccupancyGrid h = load_map_server((dir / "copy.yaml").string());
  EXPECT_EQ(h.width(), g.width());
  EXPECT_EQ(h.height(), g.height());
  EXPECT_NEAR(h.map_T_grid().x, g.map_T_grid().x, 1e-9);
  EXPECT_TRUE(h.cells() == g.cells());
}

TEST(MapServer, BrokenFilesNameTheFileAndField) {
  const fs::path dir = scratch("broken");
  fs::create_directories(dir);
  const auto error_of = [&](const std::string& yaml, const std::string& pgm) {
    write(dir / "b.yaml", yaml);
    if (!pgm.empty()) write(dir / "b.pgm", pgm);
    try {
      load_map_server((dir / "b.yaml").string());
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string ok_pgm = "P5\n2 2\n255\n" + std::string(4, '\xff');
  EXPECT_NE(error_of("image: b.pgm\norigin: [0,0,0]\n", ok_pgm).find("resolution: is required"), std::string::npos);
  EXPECT_NE(error_of("image: b.pgm\nresolution: -1\norigin: [0,0,0]\n", ok_pgm).find("resolution = '-1'"),
            std::string::npos);
  EXPECT_NE(error_of("image: b.pgm\nresolution: 0.05\norigin: [0,0]\n", ok_pgm).find("list of 3 numbers"),
            std::string::npos);
  EXPECT_NE(error_of("image: none.pgm\nresolution: 0.05\norigin: [0,0,0]\n", "").find("does not exist"),
            std::string::npos);
  EXPECT_NE(error_of("image: b.pgm\nresolution: 0.05\norigin: [0,0,0]\n", "P5\n4 4\n255\n" + std::string(3, 'a'))
                .find("truncated"),
            std::string::npos);
  EXPECT_NE(error_of("image: b.pgm\nresolution: 0.05\norigin: [0,0,0]\n", "P6\n1 1\n255\nabc").find("not a PGM"),
            std::string::npos);
  EXPECT_NE(error_of("image: b.pgm\nresolution: 0.05\norigin: [0,0,.nan]\n", ok_pgm).find("origin[2]"),
            std::string::npos);
  EXPECT_NE(error_of("image: b.pgm\nresolution: 0.05\norigin: [0,0,0]\nfree_thresh: 0.9\n", ok_pgm)
                .find("must not exceed occupied_thresh"),
            std::string::npos);
  EXPECT_NE(error_of("image: b.pgm\nresolution: 0.05\norigin: [0,0,0]\ncolour: red\n", ok_pgm).find("unknown key"),
            std::string::npos);
}
