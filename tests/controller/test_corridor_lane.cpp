// The corridor's lane: whether the footprint can go along the corridor's lead u_c for its
// stopping zone without meeting anything, at the mouth of a gap whose nearest points lie ahead.
#include <gtest/gtest.h>

#include <cmath>

#include "controller/corridor_lane.hpp"
#include "walkmate/clearance/local_clearance_map.hpp"
#include "walkmate/core/sensor_layout.hpp"
#include "walkmate/map/occupancy_grid.hpp"

namespace walkmate {
namespace {

constexpr double kStop = 0.10, kAccel = 0.3, kT = 1.2;

// A free 10 x 10 m floor (5 cm cells, origin (-5, -5)); two boxes x in [0.3, 0.8] at
// 0.55 <= |y| <= 1.05 leave a 1.1 m gap straight ahead of the robot at the origin facing +x.
struct GapAhead {
  OccupancyGrid grid{200, 200, 0.05, Pose2{-5.0, -5.0, 0.0}, Cell::free};
  Footprint footprint;
  LocalClearanceMap local;
  GapAhead() {
    for (int r = 0; r < grid.height(); ++r)
      for (int c = 0; c < grid.width(); ++c) {
        const Vec2 p = grid.cell_center(c, r);
        if (p.x >= 0.3 && p.x <= 0.8 && std::fabs(p.y) >= 0.55 && std::fabs(p.y) <= 1.05) grid.set(c, r, Cell::occupied);
      }
    LocalClearanceConfig cfg;
    cfg.use_sonars = false;
    local.configure(cfg, footprint, pepper_sensor_layout(), &grid);
    EXPECT_EQ(local.update(0.0, Pose2{}, SensorFrame{}), Status::ok);
  }
};

TEST(CorridorLane, ClearThroughTheGapBlockedIntoItsSide) {
  const GapAhead w;
  // The nearest obstacle lies ahead (its nearest point has x > 0): any forward motion points
  // partly at it, so this lane is what tells going through the gap from going into its side.
  const ClearanceResult near = w.local.clearance(Pose2{});
  ASSERT_FALSE(near.beyond_range);
  EXPECT_GT(near.direction.x, 0.0);
  EXPECT_TRUE(corridor_lane_clear(w.local, Pose2{}, Twist2{0.3, 0.0, 0.0}, 0.3, kT, kStop, kAccel));
  EXPECT_FALSE(corridor_lane_clear(w.local, Pose2{}, Twist2{0.18, -0.24, 0.0}, 0.3, kT, kStop, kAccel));
  EXPECT_FALSE(corridor_lane_clear(w.local, Pose2{}, Twist2{0.18, 0.24, 0.0}, 0.3, kT, kStop, kAccel));
}

TEST(CorridorLane, AStandingLeadOrNoHorizonIsNeverClear) {
  const GapAhead w;
  EXPECT_FALSE(corridor_lane_clear(w.local, Pose2{}, Twist2{0.0, 0.0, 0.5}, 0.3, kT, kStop, kAccel));
  EXPECT_FALSE(corridor_lane_clear(w.local, Pose2{}, Twist2{0.3, 0.0, 0.0}, 0.3, 0.0, kStop, kAccel));
  EXPECT_FALSE(corridor_lane_clear(w.local, Pose2{}, Twist2{0.3, 0.0, 0.0}, 0.3, kT, kStop, 0.0));
}

TEST(CorridorLane, TheLaneIsAsLongAsThePushAsksForNotAsTheLeadCreeps) {
  // A box x in [0.6, 1.1] straight ahead: a slow lead (0.02 m/s) would need only a short lane and
  // see it clear; the person pushing at 0.3 m/s needs the longer one, which meets the box.
  OccupancyGrid grid{200, 200, 0.05, Pose2{-5.0, -5.0, 0.0}, Cell::free};
  for (int r = 0; r < grid.height(); ++r)
    for (int c = 0; c < grid.width(); ++c) {
      const Vec2 p = grid.cell_center(c, r);
      if (p.x >= 0.6 && p.x <= 1.1 && std::fabs(p.y) <= 0.5) grid.set(c, r, Cell::occupied);
    }
  Footprint footprint;
  LocalClearanceMap local;
  LocalClearanceConfig cfg;
  cfg.use_sonars = false;
  local.configure(cfg, footprint, pepper_sensor_layout(), &grid);
  ASSERT_EQ(local.update(0.0, Pose2{}, SensorFrame{}), Status::ok);
  EXPECT_TRUE(corridor_lane_clear(local, Pose2{}, Twist2{0.02, 0.0, 0.0}, 0.02, kT, kStop, kAccel));
  EXPECT_FALSE(corridor_lane_clear(local, Pose2{}, Twist2{0.02, 0.0, 0.0}, 0.3, kT, kStop, kAccel));
}

}  // namespace
}  // namespace walkmate
