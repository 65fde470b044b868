// LocalClearanceMap::live_obstacles(): the laser hits the prior lacks, as map-frame cell centres
// for the planner; the prior's own walls (within the gap), sonar arcs and decayed hits stay out.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "walkmate/clearance/local_clearance_map.hpp"

namespace walkmate {
namespace {

// Front laser frame of `layout` with every beam ending at x = wall_x (a wall across the view).
SensorFrame wall_ahead(const SensorLayout& layout, double wall_x, double stamp) {
  SensorFrame f;
  for (std::size_t i = 0; i < layout.lasers.size(); ++i) {
    const LaserSpec& s = layout.lasers[i];
    f.lasers[i].stamp = stamp;
    f.lasers[i].value.beam_count = s.beam_count;
    for (int b = 0; b < s.beam_count; ++b) {
      const double a = s.base_T_sensor.yaw + s.beam_angle(b);
      const double cx = std::cos(a);
      // Only beams looking forward reach the wall; the others see nothing (max range).
      double r = cx > 0.2 ? (wall_x - s.base_T_sensor.x) / cx : s.range_max_m;
      if (r >= s.range_max_m) r = s.range_max_m;
      f.lasers[i].value.ranges[static_cast<std::size_t>(b)] = static_cast<float>(r);
    }
  }
  return f;
}

TEST(LiveObstacles, LaserHitsOffThePriorAreReportedPriorWallsSonarsAndOldHitsAreNot) {
  OccupancyGrid prior(200, 200, 0.05, Pose2{-5.0, -5.0, 0.0}, Cell::free);
  for (int r = 0; r < 200; ++r) prior.set(140, r, Cell::occupied);  // a mapped wall at x in [2.0, 2.05]
  const SensorLayout layout = pepper_sensor_layout();
  LocalClearanceConfig cfg;
  cfg.use_sonars = false;
  LocalClearanceMap local;
  local.configure(cfg, Footprint{}, layout, &prior);
  LiveObstacles out;

  // Hits on the mapped wall (the beam ends a hair inside its first cell): none reported.
  ASSERT_EQ(local.update(0.0, {0, 0, 0}, wall_ahead(layout, 2.001, 0.0)), Status::ok);
  EXPECT_GT(local.live_cells(), 5);
  local.live_obstacles(out, 0.15);
  EXPECT_EQ(out.count, 0);
  EXPECT_DOUBLE_EQ(out.cell_size, 0.05);
  EXPECT_DOUBLE_EQ(out.stamp, 0.0);
  // ... nor when they land a cell in front of it (the wall drawn a cell thin): within the gap.
  ASSERT_EQ(local.update(0.1, {0, 0, 0}, wall_ahead(layout, 1.99, 0.1)), Status::ok);
  local.live_obstacles(out, 0.15);
  EXPECT_EQ(out.count, 0);
  local.live_obstacles(out, 0.0);  // without a gap they count
  EXPECT_GT(out.count, 5);

  // An unmapped obstacle 1 m ahead: its cells, at their centres, in the map frame.
  LocalClearanceMap fresh;
  fresh.configure(cfg, Footprint{}, layout, &prior);
  ASSERT_EQ(fresh.update(0.2, {0, 0, 0}, wall_ahead(layout, 1.01, 0.2)), Status::ok);
  fresh.live_obstacles(out, 0.15);
  ASSERT_GT(out.count, 5);
  EXPECT_FALSE(out.truncated);
  for (int i = 0; i < out.count; ++i) {
    const Vec2 p = out.points[static_cast<std::size_t>(i)];
    EXPECT_NEAR(p.x, 1.025, 1e-9);
    EXPECT_NEAR(std::fmod(p.y + 100.0, 0.05), 0.025, 1e-9);  // a cell centre
  }
  // Decayed after the hit lifetime.
  ASSERT_EQ(fresh.update(0.2 + cfg.hit_lifetime_s + 0.1, {0, 0, 0}, SensorFrame{}), Status::ok);
  fresh.live_obstacles(out, 0.15);
  EXPECT_EQ(out.count, 0);

  // A sonar echo marks its arc for the real-time clearance, but is not a planner obstacle.
  LocalClearanceConfig with_sonar;
  LocalClearanceMap sonar;
  sonar.configure(with_sonar, Footprint{}, layout, &prior);
  SensorFrame f;
  f.sonars[0].stamp = 0.0;
  f.sonars[0].value.range = 0.8f;
  ASSERT_EQ(sonar.update(0.0, {0, 0, 0}, f), Status::ok);
  EXPECT_GT(sonar.live_cells(), 10);
  sonar.live_obstacles(out, 0.15);
  EXPECT_EQ(out.count, 0);
}

}  // namespace
}  // namespace walkmate
