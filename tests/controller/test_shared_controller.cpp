// The shared-control step end to end: push -> joint signals -> intent -> clearance -> blend ->
// safety -> command, on a corridor with walls.
#include <gtest/gtest.h>

#include <cmath>

#include "loop_harness.hpp"

using namespace walkmate;
using walkmate::testing::forward_push;
using walkmate::testing::Loop;

TEST(SharedController, NotConfiguredStepStops) {
  SharedController c;
  StepInput in;
  StepOutput out;
  EXPECT_EQ(c.step(in, out), Status::not_configured);
  EXPECT_TRUE(out.command.is_zero());
}

TEST(SharedController, InvalidConfigurationNamesTheParameter) {
  SharedControllerConfig cfg;
  cfg.planner.limits.max_speed = -1.0;
  SharedController c;
  try {
    c.configure(cfg, walkmate::testing::corridor_grid());
    FAIL() << "accepted a negative max_speed";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("max_speed"), std::string::npos) << e.what();
  }
}

TEST(SharedController, AForwardPushWalksTheCorridorWithinTheLimits) {
  Loop loop;
  double max_speed = 0.0;
  for (int i = 0; i < 500; ++i) {  // 10 s of a steady 15 N push
    loop.step(forward_push(15.0));
    max_speed = std::max(max_speed, loop.out.command.speed());
    EXPECT_LE(loop.out.command.speed(), 0.35 + 1e-9);
  }
  EXPECT_GT(loop.pose.x, 1.0) << "the robot should go along with the push";
  EXPECT_LT(std::fabs(loop.pose.y), 0.3);
  EXPECT_GT(max_speed, 0.15);
  EXPECT_TRUE(is_ok(loop.out.status)) << to_string(loop.out.status);
}

TEST(SharedController, NoPushNoMotionInTheAssistedLoop) {
  Loop loop;
  for (int i = 0; i < 200; ++i) loop.step(body::Push{});
  EXPECT_EQ(loop.out.status, Status::idle);
  EXPECT_TRUE(loop.out.command.is_zero());
  EXPECT_NEAR(loop.pose.x, 0.0, 1e-9);
}

TEST(SharedController, LockedMeansStill) {
  Loop loop;
  loop.controller.set_locked(true);
  for (int i = 0; i < 200; ++i) loop.step(forward_push(20.0));
  EXPECT_EQ(loop.out.status, Status::locked);
  EXPECT_NEAR(loop.pose.x, 0.0, 1e-9);
}

TEST(SharedController, PushingIntoAWallStopsBeforeContact) {
  Loop loop(Loop::defaults(), walkmate::testing::corridor_grid(2.0));  // a wall across the corridor at x = 2 m
  double min_clearance = 1e9, min_rc = 1.0;
  for (int i = 0; i < 1500; ++i) {  // 30 s of pushing straight at it
    loop.step(forward_push(20.0));
    min_clearance = std::min(min_clearance, loop.out.clearance_m);
    min_rc = std::min(min_rc, loop.out.compliance);
  }
  // The shell's front is at x = +0.18 m: contact would be at pose.x = 1.82.
  EXPECT_LT(loop.pose.x, 1.82 - 0.05);
  EXPECT_GT(loop.pose.x, 0.8) << "it should still approach the wall";
  EXPECT_GT(min_clearance, 0.05);
  EXPECT_LT(min_rc, 0.3) << "compliance must fall near the wall";
  EXPECT_LT(loop.out.command.speed(), 0.02);
}

TEST(SharedController, StaleLaserStopsWithinTwoCyclesAndSaysWhich) {
  Loop loop;
  for (int i = 0; i < 300; ++i) loop.step(forward_push(15.0));
  ASSERT_GT(loop.out.command.speed(), 0.1);
  loop.lasers_fresh = false;  // the lasers stop reporting; their last frames age
  const double timeout = SafetyConfig{}.timeouts.laser_s;
  int cycles_after_timeout = -1;
  for (int i = 0; i < 200; ++i) {
    const double age = loop.now - (loop.in.sensors.lasers[0].stamp);
    loop.step(forward_push(15.0));
    if (loop.out.status == Status::input_stale_laser) {
      cycles_after_timeout = static_cast<int>(std::ceil((age - timeout) / 0.02 - 1e-9));
      break;
    }
  }
  ASSERT_GE(cycles_after_timeout, 0) << "never reported input_stale_laser";
  EXPECT_LE(cycles_after_timeout, 2);
  // The stop decelerates within the acceleration limit and holds.
  double previous = loop.out.command.speed();
  for (int i = 0; i < 100; ++i) {
    loop.step(forward_push(15.0));
    EXPECT_LE(loop.out.command.speed(), previous + 1e-9);
    EXPECT_LE(previous - loop.out.command.speed(), 0.3 * 0.02 + 1e-9);
    previous = loop.out.command.speed();
  }
  EXPECT_EQ(loop.out.command.speed(), 0.0);
  // Back on: the robot resumes.
  loop.lasers_fresh = true;
  for (int i = 0; i < 100; ++i) loop.step(forward_push(15.0));
  EXPECT_GT(loop.out.command.speed(), 0.05);
}

TEST(SharedController, BackwardMotionIsOffByDefault) {
  Loop loop;
  for (int i = 0; i < 300; ++i) loop.step(forward_push(-20.0));  // a pull
  EXPECT_GE(loop.pose.x, -1e-9);
}

TEST(SharedController, NonAssistedLoopFollowsThePushIntoTheWall) {
  SharedControllerConfig cfg;
  cfg.mode = ControlMode::non_assisted;
  Loop loop(cfg, walkmate::testing::corridor_grid(2.0));
  for (int i = 0; i < 1500; ++i) loop.step(forward_push(20.0));
  EXPECT_GT(loop.pose.x, 1.82) << "the non-assisted loop ignores obstacles (the benchmark's baseline)";
}

