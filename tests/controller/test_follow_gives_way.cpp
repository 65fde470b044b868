// Follow mode gets out of people's way (issue 22, class 4): people do not give way to the robot.
// The followed person turns back and walks at the robot, or a passer-by walks straight at it;
// the base follows the controller's command exactly, the lasers see the people's legs, and the
// footprint must never come closer than the proxemic minimum (0.5 m, footprint to the centre)
// to either, with the status saying that the robot gives way. Without the proxemic guard the
// robot stands (the follow law only stops moving toward the followed person) and is walked into.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <memory>
#include <random>

#include "follow/scan_sim.hpp"
#include "walkmate/body/body_model.hpp"
#include "walkmate/clearance/footprint.hpp"
#include "walkmate/controller/shared_controller.hpp"

namespace walkmate {
namespace {

struct Walker {
  std::function<Vec2(double)> at;  // position (map) at time t
  Vec2 velocity_at(double t) const { return (at(t + 0.05) - at(t - 0.05)) / 0.1; }
};

struct Outcome {
  double min_followed_m = 1e9;
  double min_passer_by_m = 1e9;
  int giving_way_cycles = 0;
};

// Runs follow mode for `seconds` in an open room. The therapist's external tracker reports the
// followed person (their true position) every cycle; the passer-by is seen by the lasers only.
Outcome run(const Walker& followed, const Walker* passer_by, double seconds) {
  auto grid = std::make_shared<OccupancyGrid>(300, 300, 0.05, Pose2{-7.5, -7.5, 0.0}, Cell::free);
  SharedControllerConfig config;
  config.mode = ControlMode::follow;
  config.use_planner = false;
  SharedController controller;
  controller.configure(config, grid);
  const Footprint footprint(config.footprint);
  const SensorLayout layout = pepper_sensor_layout();
  body::BodyModel body;  // Pepper's joints, standing untouched (the safety layer watches them)
  body.reset(1);
  body.settle(2.0);
  std::mt19937 rng(7);
  Pose2 pose{0.0, 0.0, 0.0};
  StepInput in;
  StepOutput out;
  Outcome o;
  double next_scan = 0.0;
  for (int k = 0; k <= static_cast<int>(seconds * 50.0); ++k) {
    const double t = 0.02 * k;
    in.now = t;
    in.map_T_base = stamped(t, pose);
    in.base_velocity = stamped(t, out.command);
    body.step(0.02, body::Push{});
    in.joints = stamped(t, body.signals());
    in.sensors.contacts = stamped(t, ContactSensors{});
    for (int s = 0; s < 2; ++s) in.sensors.sonars[static_cast<std::size_t>(s)] = stamped(t, SonarReading{});
    in.person = stamped(t, PersonObservation{followed.at(t), followed.velocity_at(t), 1.0});
    if (t >= next_scan) {
      test::Scene scene;
      test::add_legs(scene, followed.at(t), followed.velocity_at(t), t);
      if (passer_by) test::add_legs(scene, passer_by->at(t), passer_by->velocity_at(t), t);
      test::fill_frame(in.sensors, layout, pose, scene, t, &rng, 0.01);
      next_scan += 0.15;
    }
    (void)controller.step(in, out);
    if (out.status == Status::giving_way) ++o.giving_way_cycles;
    pose = integrate(pose, out.command, 0.02);
    auto distance = [&](Vec2 p) { return footprint.distance(rotate(p - pose.position(), -pose.yaw)); };
    if (t > 1.0) {  // the first second: the start pose is the scenario's, not the robot's choice
      o.min_followed_m = std::min(o.min_followed_m, distance(followed.at(t)));
      if (passer_by) o.min_passer_by_m = std::min(o.min_passer_by_m, distance(passer_by->at(t)));
    }
  }
  return o;
}

TEST(FollowGivesWay, TheFollowedPersonTurningBackIsKeptAtTheProxemicMinimum) {
  // Beside the robot, to its right and a little behind, the person stands for 3 s, then turns
  // and walks at a crutch user's pace straight through where the robot stands.
  const Vec2 start{-0.7, -1.0};
  const Vec2 heading = normalized(Vec2{0.0, 0.0} - start);
  const Walker followed{[=](double t) { return start + heading * (0.3 * std::max(0.0, t - 3.0)); }};
  const Outcome o = run(followed, nullptr, 12.0);
  EXPECT_GE(o.min_followed_m, 0.5);
  EXPECT_GT(o.giving_way_cycles, 0);
}

TEST(FollowGivesWay, APasserByWalkingStraightAtTheRobotIsAvoided) {
  // The followed person stands on the robot's right; a passer-by comes from 3.5 m ahead at
  // 0.6 m/s along the robot's line, in its front laser, and walks on through.
  const Walker followed{[](double) { return Vec2{-0.2, -1.2}; }};
  const Walker passer{[](double t) { return Vec2{3.5 - 0.6 * std::max(0.0, t - 2.0), 0.05}; }};
  const Outcome o = run(followed, &passer, 14.0);
  EXPECT_GE(o.min_passer_by_m, 0.5);
  EXPECT_GE(o.min_followed_m, 0.5);
  EXPECT_GT(o.giving_way_cycles, 0);
}

}  // namespace
}  // namespace walkmate
