// Follow mode keeps a tracked passer-by as an obstacle where Pepper's lasers cannot see them:
// a person seen by the right laser walks round behind the robot into its blind rear wedge
// (131-229 deg). The lasers then report nothing there, but the step's clearance still is the
// distance to that person's predicted body, for as long as the track is fresh.
#include <gtest/gtest.h>

#include <limits>
#include <memory>
#include <random>

#include "follow/scan_sim.hpp"
#include "walkmate/controller/shared_controller.hpp"
#include "walkmate/core/compliance.hpp"

namespace walkmate {
namespace {

TEST(FollowPassersBy, ATrackedPasserByInTheBlindRearWedgeStillCounts) {
  auto grid = std::make_shared<OccupancyGrid>(200, 200, 0.05, Pose2{-5.0, -5.0, 0.0}, Cell::free);
  SharedControllerConfig config;
  config.mode = ControlMode::follow;
  config.use_planner = false;
  SharedController controller;
  controller.configure(config, grid);
  const SensorLayout layout = pepper_sensor_layout();
  const Pose2 robot{0.0, 0.0, 0.0};
  // From the right side (seen at about -75 deg) round behind the robot (-153 deg), 4 s.
  const Vec2 from{0.3, -1.1}, to{-0.7, -0.35};
  auto at = [&](double t) { return from + (to - from) * std::min(1.0, t / 4.0); };
  const Vec2 v = (to - from) / 4.0;
  std::mt19937 rng(3);
  StepInput in;
  StepOutput out;
  ContactSensors contacts;
  double next_scan = 0.0;
  double d_hidden = std::numeric_limits<double>::infinity(), d_stale = 0.0;
  Vec2 n_hidden;
  int hidden_cycles = 0;
  for (int k = 0; k <= 8 * 50; ++k) {
    const double t = 0.02 * k;
    in.now = t;
    in.map_T_base = stamped(t, robot);
    in.base_velocity = stamped(t, Twist2{});
    in.sensors.contacts = stamped(t, contacts);
    for (int s = 0; s < 2; ++s) in.sensors.sonars[static_cast<std::size_t>(s)] = stamped(t, SonarReading{});
    if (t >= next_scan) {
      test::Scene scene;
      test::add_legs(scene, at(t), t < 4.0 ? v : Vec2{}, t);
      test::fill_frame(in.sensors, layout, robot, scene, t, &rng, 0.01);
      next_scan += 0.15;
    }
    (void)controller.step(in, out);
    const Vec2 p = at(t);
    const double bearing = std::atan2(p.y, p.x);
    const bool in_rear_wedge = std::fabs(bearing) > 131.0 * kPi / 180.0;
    if (in_rear_wedge && t > 3.9 && t < 4.6) {
      // Unseen for a moment: the tracker's prediction holds the body where it is.
      ++hidden_cycles;
      if (out.clearance_m < d_hidden) {
        d_hidden = out.clearance_m;
        n_hidden = out.obstacle_direction;
      }
    }
    if (k == 8 * 50) d_stale = out.clearance_m;
  }
  ASSERT_GT(hidden_cycles, 10);
  // The footprint (0.25 m behind the origin) is about 0.53 m from the person's centre there,
  // 0.28 m from their 0.25 m body.
  EXPECT_LT(d_hidden, 0.45);
  EXPECT_GT(d_hidden, 0.1);
  EXPECT_GT(dot(normalized(n_hidden), normalized(to)), 0.8) << "toward the person";
  // Four seconds later the track is stale (passer_by_coast_s): nothing is assumed there.
  EXPECT_GT(d_stale, 1.0);
}

TEST(FollowCompliance, FollowModeTakesRcAtItsOwnMidpoint) {
  // A wall 0.7 m ahead of the base origin (the footprint about 0.45 m from it), nobody around:
  // follow mode's R_c is the planner's law with FollowerConfig::compliance_midpoint_m, the
  // pushed modes keep the planner's (the study's M = 1 m).
  auto grid = std::make_shared<OccupancyGrid>(200, 200, 0.05, Pose2{-5.0, -5.0, 0.0}, Cell::free);
  for (int row = 0; row < 200; ++row) grid->set(114, row, Cell::occupied);  // x = 0.7 .. 0.75
  for (ControlMode mode : {ControlMode::follow, ControlMode::assisted}) {
    SharedControllerConfig config;
    config.mode = mode;
    config.use_planner = false;
    SharedController controller;
    controller.configure(config, grid);
    const SensorLayout layout = pepper_sensor_layout();
    const Pose2 robot{0.0, 0.0, 0.0};
    std::mt19937 rng(5);
    StepInput in;
    StepOutput out;
    for (int k = 0; k <= 10; ++k) {
      const double t = 0.02 * k;
      in.now = t;
      in.map_T_base = stamped(t, robot);
      in.base_velocity = stamped(t, Twist2{});
      in.sensors.contacts = stamped(t, ContactSensors{});
      for (int s = 0; s < 2; ++s) in.sensors.sonars[static_cast<std::size_t>(s)] = stamped(t, SonarReading{});
      if (k == 0) test::fill_frame(in.sensors, layout, robot, test::Scene{}, t, &rng, 0.0);
      (void)controller.step(in, out);
    }
    ASSERT_GT(out.clearance_m, 0.3);
    ASSERT_LT(out.clearance_m, 0.6);
    ComplianceParams params = config.planner.compliance;
    if (mode == ControlMode::follow) params.midpoint_m = config.follower.compliance_midpoint_m;
    EXPECT_NEAR(out.compliance, ComplianceLaw(params).value(out.clearance_m), 1e-12);
    if (mode == ControlMode::follow) {
      EXPECT_GT(out.compliance, 3.0 * ComplianceLaw(config.planner.compliance).value(out.clearance_m));
    }
  }
}

}  // namespace
}  // namespace walkmate
