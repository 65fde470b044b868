// Follow mode's approach limit: along the command's direction the footprint needs free travel
// for stop_distance + v T + v^2 / (2 a) in the local clearance map; a shorter lane scales the
// command down to the speed whose zone it is, keeping the direction and the turn.
#include <gtest/gtest.h>

#include <cmath>

#include "controller/approach_limit.hpp"
#include "walkmate/clearance/local_clearance_map.hpp"
#include "walkmate/core/sensor_layout.hpp"
#include "walkmate/follow/follower.hpp"
#include "walkmate/map/occupancy_grid.hpp"

namespace walkmate {
namespace {

constexpr double kStop = 0.10, kAccel = 0.3, kT = 1.0;

double zone(double v) { return kStop + v * kT + v * v / (2.0 * kAccel); }

// A free 10 x 10 m floor (5 cm cells, origin (-5, -5)) with a box x in [x0, x0 + 0.5], |y| <= 0.5
// ahead of the robot at the origin facing +x.
struct BoxAhead {
  OccupancyGrid grid{200, 200, 0.05, Pose2{-5.0, -5.0, 0.0}, Cell::free};
  Footprint footprint;
  LocalClearanceMap local;
  explicit BoxAhead(double x0) {
    for (int r = 0; r < grid.height(); ++r)
      for (int c = 0; c < grid.width(); ++c) {
        const Vec2 p = grid.cell_center(c, r);
        if (p.x >= x0 && p.x <= x0 + 0.5 && std::fabs(p.y) <= 0.5) grid.set(c, r, Cell::occupied);
      }
    LocalClearanceConfig cfg;
    cfg.use_sonars = false;
    local.configure(cfg, footprint, pepper_sensor_layout(), &grid);
    EXPECT_EQ(local.update(0.0, Pose2{}, SensorFrame{}), Status::ok);
  }
  double lane(Vec2 direction) const {
    return local.sweep(Pose2{}, direction, DirectionFrame::base, 5.0).distance;
  }
};

TEST(ApproachLimit, ScalesACommandDownToTheSpeedItsLaneAllows) {
  const BoxAhead w(0.6);
  const double lane = w.lane({1.0, 0.0});
  ASSERT_GT(lane, kStop + 0.1);
  ASSERT_LT(lane, zone(0.3));  // 0.3 m/s needs more room than there is
  Twist2 u{0.3, 0.0, 0.2};
  ASSERT_TRUE(approach_limited(u, kT, w.local, kStop, kAccel, Pose2{}));
  EXPECT_GT(u.vx, 0.02);
  EXPECT_LT(u.vx, 0.3);
  EXPECT_NEAR(zone(u.vx), lane, 1e-6);  // exactly the speed whose zone is the lane
  EXPECT_EQ(u.vy, 0.0);                 // the direction is kept ...
  EXPECT_EQ(u.omega, 0.2);              // ... and the turn
}

TEST(ApproachLimit, LeavesCommandsAlongAFreeLaneAlone) {
  const BoxAhead w(0.6);
  Twist2 sideways{0.0, 0.3, 0.0};  // along the box, not into it
  EXPECT_FALSE(approach_limited(sideways, kT, w.local, kStop, kAccel, Pose2{}));
  EXPECT_EQ(sideways.vy, 0.3);
  Twist2 slow{0.02, 0.0, 0.0};  // its zone (0.12 m) fits
  ASSERT_GT(w.lane({1.0, 0.0}), zone(0.02));
  EXPECT_FALSE(approach_limited(slow, kT, w.local, kStop, kAccel, Pose2{}));
  EXPECT_EQ(slow.vx, 0.02);
  Twist2 off{0.3, 0.0, 0.0};  // T = 0 switches it off
  EXPECT_FALSE(approach_limited(off, 0.0, w.local, kStop, kAccel, Pose2{}));
  EXPECT_EQ(off.vx, 0.3);
}

TEST(ApproachLimit, StopsWhereTheLaneIsShorterThanTheStopDistance) {
  const BoxAhead w(0.25);
  ASSERT_LT(w.lane({1.0, 0.0}), kStop);
  Twist2 u{0.2, 0.05, 0.0};
  ASSERT_TRUE(approach_limited(u, kT, w.local, kStop, kAccel, Pose2{}));
  EXPECT_EQ(u.vx, 0.0);
  EXPECT_EQ(u.vy, 0.0);
}

TEST(ApproachLimit, ItsTimeIsChecked) {
  FollowerConfig c;
  EXPECT_EQ(c.approach_time_s, 1.0);
  EXPECT_EQ(check(c), "");
  c.approach_time_s = 0.0;  // off
  EXPECT_EQ(check(c), "");
  c.approach_time_s = -0.5;
  EXPECT_NE(check(c).find("follow.approach_time_s = -0.5"), std::string::npos);
  c = FollowerConfig{};
  c.stop_leave_angle_rad = -0.1;  // the blend's leave cone inside the stop distance
  EXPECT_NE(check(c).find("follow.stop_leave_angle_rad = -0.1"), std::string::npos) << check(c);
}

}  // namespace
}  // namespace walkmate
