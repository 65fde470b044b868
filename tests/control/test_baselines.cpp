// The baseline controllers' shared pieces: the limits, and the robot's own clearance estimate
// over the real care-home map and its sensors.
#include <gtest/gtest.h>

#include <cmath>

#include "walkmate/control/baseline_controllers.hpp"
#include "walkmate/map/occupancy_grid.hpp"

using namespace walkmate;

TEST(Baselines, LimitCommandRespectsSpeedAndAcceleration) {
  MotionLimits l;  // 0.35 m/s, 0.3 m/s^2, 1 rad/s, 0.75 rad/s^2
  Twist2 prev{};
  double max_dv = 0.0;
  for (int k = 0; k < 200; ++k) {
    const Twist2 c = limit_command({1.0, 0.5, 3.0}, prev, l, 0.02);
    max_dv = std::max(max_dv, norm(c.linear() - prev.linear()) / 0.02);
    EXPECT_LE(c.speed(), l.max_speed + 1e-12);
    EXPECT_LE(std::fabs(c.omega - prev.omega), l.max_alpha * 0.02 + 1e-12);
    prev = c;
  }
  EXPECT_NEAR(max_dv, l.max_accel, 1e-9);
  EXPECT_NEAR(prev.speed(), l.max_speed, 1e-9);
  EXPECT_NEAR(prev.omega, l.max_omega, 1e-9);
  // Non-finite wishes decelerate.
  const Twist2 c = limit_command({NAN, 0.0, 0.0}, prev, l, 0.02);
  EXPECT_LT(c.speed(), prev.speed());
}

TEST(Baselines, ClearanceEstimateFromMapSensorsAndBumpers) {
  const OccupancyGrid map = load_map_server(WALKMATE_MAPS_DIR "/aaf_care_home.yaml");
  BaselineConfig cfg;
  ClearanceEstimate est;
  est.configure(map, cfg);
  const Pose2 pose{-25.0, -70.2, 0.0};  // 1.85 m corridor: walls about 0.8 and 1.05 m from the centre line
  SensorFrame s;
  Vec2 dir;
  const double d_map = est.estimate(0.0, pose, s, dir);
  EXPECT_NEAR(d_map, 0.8 - 0.237, 0.1);
  EXPECT_LT(dir.y, -0.5);  // the nearer wall is on the right (south)
  // A fresh front-laser return 0.3 m ahead of the shell's front face.
  LaserFrame f;
  f.beam_count = 15;
  f.ranges.fill(std::numeric_limits<float>::infinity());
  f.ranges[7] = static_cast<float>(0.18 + 0.3 - 0.0562);
  s.lasers[0] = {0.0, f};
  EXPECT_NEAR(est.estimate(0.1, pose, s, dir), 0.3, 0.02);
  EXPECT_GT(dir.x, 0.9);
  // Too old: ignored again.
  EXPECT_NEAR(est.estimate(5.0, pose, s, dir), d_map, 1e-9);
  // A pressed bumper is contact.
  s.contacts = {5.0, {}};
  s.contacts.value.bumpers[2] = true;
  EXPECT_DOUBLE_EQ(est.estimate(5.0, pose, s, dir), 0.0);
  EXPECT_LT(dir.x, -0.9);
}
