// The static prior: a map_server map (origin yaw, negate) or an OctoMap file, combined with
// live evidence in project().
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "perception/live_map_fixture.hpp"
#include "walkmate/core/error.hpp"

namespace walkmate {
namespace {

std::string temp(const std::string& name) { return ::testing::TempDir() + "/walkmate_perception_" + name; }

// A 40 x 20 map_server map with negate: 1 (so 255 = occupied, 0 = free) and a rotated origin:
// everything free except one occupied pixel at column 30, image row 5.
std::string write_negated_map() {
  const std::string pgm = temp("negated.pgm"), yaml = temp("negated.yaml");
  std::ofstream img(pgm, std::ios::binary);
  img << "P5\n40 20\n255\n";
  for (int row = 0; row < 20; ++row)
    for (int col = 0; col < 40; ++col) img.put(static_cast<char>(row == 5 && col == 30 ? 255 : 0));
  img.close();
  std::ofstream(yaml) << "image: walkmate_perception_negated.pgm\nresolution: 0.1\norigin: [1.0, 2.0, 0.5]\n"
                         "negate: 1\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  return yaml;
}

TEST(LiveMapPrior, MapServerWithOriginYawAndNegate) {
  const OccupancyGrid prior = load_map_server(write_negated_map());
  LiveMap m = test::pepper_map();
  m.set_prior(prior);
  ASSERT_TRUE(m.has_prior());
  OccupancyGrid g;
  m.project(g);
  // Image row 5 of 20 is grid row 14 (row 0 of the grid is the bottom); the pixel's centre in
  // the grid frame is ((30.5) * 0.1, (14.5) * 0.1), rotated by 0.5 rad about the origin.
  const Vec2 wall = Pose2{1.0, 2.0, 0.5}.transform(Vec2{3.05, 1.45});
  EXPECT_EQ(g.at_world(wall), Cell::occupied);
  EXPECT_EQ(g.at_world(Pose2{1.0, 2.0, 0.5}.transform(Vec2{1.05, 1.05})), Cell::free);
  // The unrotated position (yaw ignored) is not the wall.
  EXPECT_NE(g.at_world(Vec2{1.0 + 3.05, 2.0 + 1.45}), Cell::occupied);
  // The projected grid covers the whole rotated map.
  EXPECT_GT(g.count(Cell::free), 4u * 40 * 20 * 80 / 100);
}

TEST(LiveMapPrior, LiveObstacleOnPriorFreeAndPriorWallNeverErased) {
  OccupancyGrid prior(100, 100, 0.05, Pose2{-2.5, -2.5, 0.0}, Cell::free);
  for (int r = 0; r < 100; ++r) prior.set(80, r, Cell::occupied);  // wall at x in [1.5, 1.55)
  LiveMap m = test::pepper_map();
  m.set_prior(prior);
  // A person at 1.0 m, and the laser "sees through" the wall position on other beams (glass).
  const std::vector<test::Circle> person{{{1.0, 0.0}, 0.2}};
  for (int k = 0; k < 4; ++k) {
    ASSERT_EQ(m.insert_laser(0, stamped(0.15 * k, test::laser_frame(pepper_sensor_layout(), 0, Pose2{}, person, {})),
                             Pose2{}),
              Status::ok);
  }
  OccupancyGrid g(100, 100, 0.05, Pose2{-2.5, -2.5, 0.0});
  m.project(g);
  EXPECT_EQ(g.at_world(Vec2{0.81, 0.0}), Cell::occupied);  // live obstacle on prior free space
  EXPECT_EQ(g.at_world(Vec2{1.52, 0.53}), Cell::occupied);  // prior wall, carved by live rays
  EXPECT_EQ(m.live_cell(Vec2{1.52, 0.53}, test::kLaserZ), Cell::free);  // the 20 deg beam
}

TEST(LiveMapPrior, OctomapFileRoundTrip) {
  LiveMap a = test::pepper_map();
  const SensorLayout layout = pepper_sensor_layout();
  const std::vector<test::Wall> walls{{true, 1.0}, {true, -1.0}, {false, 2.0}};
  const Pose2 base{0.3, 0.1, 0.2};
  for (int k = 0; k < 3; ++k) {
    for (int l = 0; l < 3; ++l) {
      ASSERT_EQ(a.insert_laser(l, stamped(0.15 * k, test::laser_frame(layout, l, base, {}, walls)), base), Status::ok);
    }
    ASSERT_EQ(a.insert_sonar(0, stamped(0.15 * k, SonarReading{1.6f}), base), Status::ok);
  }
  const std::string bt = temp("roundtrip.bt");
  a.write_bt(bt);
  LiveMap b = test::pepper_map();
  b.load_octomap_file(bt);
  ASSERT_TRUE(b.has_prior());
  OccupancyGrid ga;
  a.project(ga);
  OccupancyGrid gb(ga.width(), ga.height(), ga.resolution(), ga.map_T_grid());
  b.project(gb);
  EXPECT_GT(ga.count(Cell::occupied), 30u);
  EXPECT_GT(ga.count(Cell::free), 500u);
  EXPECT_EQ(ga.cells(), gb.cells());
  // A fresh map sized from the prior alone covers the same cells.
  OccupancyGrid gc;
  b.project(gc);
  EXPECT_EQ(gc.count(Cell::occupied), ga.count(Cell::occupied));
}

TEST(LiveMapPrior, OctomapFileErrorsNameTheFile) {
  LiveMap m = test::pepper_map();
  const std::string missing = temp("missing.bt");
  try {
    m.load_octomap_file(missing);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), missing);
  }
  const std::string garbage = temp("garbage.bt");
  std::ofstream(garbage) << "not an octree\n";
  try {
    m.load_octomap_file(garbage);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), garbage);
  }
  const std::string wrong = temp("prior.png");
  std::ofstream(wrong) << "x";
  try {
    m.load_octomap_file(wrong);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), wrong);
    EXPECT_EQ(e.value(), ".png");
  }
  EXPECT_FALSE(m.has_prior());
}

}  // namespace
}  // namespace walkmate
