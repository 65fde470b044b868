// The closed loop: contact episodes against the truth, the one-cycle latency and acceleration
// ceiling of the base, joint-signal faults, and determinism (same seed, same run).
#include <gtest/gtest.h>

#include <cmath>

#include "walkmate/scenario/scenario.hpp"
#include "walkmate/sim/simulation.hpp"

using namespace walkmate;
using namespace walkmate::sim;

namespace {
// Drives a fixed twist and records what it was given (a scripted test driver for the loop).
class ScriptedDriver : public Controller {
 public:
  explicit ScriptedDriver(Twist2 cmd) : cmd_(cmd) {}
  const char* name() const noexcept override { return "scripted"; }
  Status step(const StepInput& in, StepOutput& out) noexcept override {
    out.command = cmd_;
    out.status = Status::ok;
    joint_stamps.push_back(in.joints.stamp);
    knee_sensed.push_back(in.joints.value[JointId::knee_pitch].sensed);
    knee_current.push_back(in.joints.value[JointId::knee_pitch].current);
    poses.push_back(in.map_T_base.value);
    return out.status;
  }
  std::vector<double> joint_stamps, knee_sensed, knee_current;
  std::vector<Pose2> poses;

 private:
  Twist2 cmd_;
};

Scenario chair_scenario() {
  Scenario s = load_scenario(WALKMATE_MAPS_DIR "/scenarios/care_home_chair.yaml");
  s.duration = 30.0;
  return s;
}
}  // namespace

TEST(Simulation, DrivingIntoTheChairIsOneContactEpisode) {
  const Scenario s = chair_scenario();
  const Simulation sim(s);
  ScriptedDriver drive({0.3, 0.0, 0.0});
  const RunLog log = sim.run(drive);
  ASSERT_EQ(log.collisions, 1);
  ASSERT_EQ(log.collision_kinds.size(), 1u);
  EXPECT_EQ(log.collision_kinds[0], TruthKind::box);
  // The robot is held at the chair (a 0.45 m box turned 0.3 rad, corners from x = -23.28 to
  // -22.72): the shell's front (0.18 m ahead of the base) rests on its near side.
  const Pose2 last = log.steps.back().pose;
  EXPECT_GT(last.x + 0.18, -23.29);
  EXPECT_LT(last.x + 0.18, -23.0);
  EXPECT_NEAR(last.y, -70.2, 1e-6);
  EXPECT_DOUBLE_EQ(log.steps.back().clearance, 0.0);
  EXPECT_TRUE(log.steps.back().contact);
  EXPECT_FALSE(log.reached_goal);
}

TEST(Simulation, BaseObeysLatencyAndAccelerationCeiling) {
  Scenario s = chair_scenario();
  s.obstacles.clear();
  s.duration = 3.0;
  const Simulation sim(s);
  ScriptedDriver drive({0.5, 0.0, 0.0});
  const RunLog log = sim.run(drive);
  // Cycle 0's command takes effect at cycle 1.
  EXPECT_DOUBLE_EQ(log.steps[0].velocity.vx, 0.0);
  EXPECT_NEAR(log.steps[1].velocity.vx, 0.55 * 0.02, 1e-12);
  double max_a = 0.0;
  for (std::size_t i = 1; i < log.steps.size(); ++i) {
    max_a = std::max(max_a, (log.steps[i].velocity.vx - log.steps[i - 1].velocity.vx) / 0.02);
  }
  EXPECT_LE(max_a, 0.55 + 1e-9);
  EXPECT_NEAR(log.steps.back().velocity.vx, 0.5, 1e-9);
}

TEST(Simulation, LocalisationStaysNearTheTruth) {
  Scenario s = chair_scenario();
  s.obstacles.clear();
  s.duration = 20.0;
  const Simulation sim(s);
  ScriptedDriver drive({0.3, 0.0, 0.1});
  const RunLog log = sim.run(drive);
  double worst = 0.0;
  for (std::size_t i = 1; i < log.steps.size() && i < drive.poses.size(); ++i) {
    worst = std::max(worst, norm(drive.poses[i].position() - log.steps[i - 1].pose.position()));
  }
  EXPECT_GT(worst, 0.0);
  EXPECT_LT(worst, 0.15);
}

TEST(Simulation, JointFreezeAndDropoutFaults) {
  Scenario s = chair_scenario();
  s.obstacles.clear();
  s.duration = 10.0;
  FaultSpec freeze;
  freeze.sensor = "joints", freeze.from = 3.0, freeze.to = 5.0, freeze.kind = FaultSpec::Kind::freeze;
  FaultSpec drop;
  drop.sensor = "joints", drop.from = 6.0, drop.to = 8.0, drop.kind = FaultSpec::Kind::dropout;
  s.faults = {freeze, drop};
  const Simulation sim(s);
  ScriptedDriver drive({0.0, 0.0, 0.0});
  (void)sim.run(drive);
  // Frozen: the values repeat exactly while the stamps advance; the person pushes, so outside the
  // fault the current changes from cycle to cycle.
  const std::size_t f0 = 3 * 50 + 2, f1 = 5 * 50 - 2;
  for (std::size_t i = f0; i < f1; ++i) {
    EXPECT_EQ(drive.knee_current[i], drive.knee_current[f0]);
    EXPECT_GT(drive.joint_stamps[i], drive.joint_stamps[i - 1]);
  }
  int changes = 0;
  for (std::size_t i = 101; i < 140; ++i) changes += drive.knee_current[i] != drive.knee_current[i - 1];
  EXPECT_GT(changes, 30);
  // Dropout: the stamp stops at the fault's start.
  for (std::size_t i = 6 * 50 + 2; i < 8 * 50 - 2; ++i) EXPECT_LT(drive.joint_stamps[i], 6.0);
  EXPECT_GT(drive.joint_stamps.back(), 9.9);
}

TEST(Simulation, SameSeedSameRunOtherSeedOtherRun) {
  Scenario s = chair_scenario();
  s.duration = 8.0;
  const Simulation sim(s);
  ScriptedDriver a({0.2, 0.0, 0.05}), b({0.2, 0.0, 0.05});
  const RunLog la = sim.run(a), lb = sim.run(b);
  ASSERT_EQ(la.steps.size(), lb.steps.size());
  for (std::size_t i = 0; i < la.steps.size(); ++i) {
    ASSERT_EQ(la.steps[i].pose.x, lb.steps[i].pose.x);
    ASSERT_EQ(la.steps[i].push_force.x, lb.steps[i].push_force.x);
    ASSERT_EQ(a.knee_current[i], b.knee_current[i]);
    ASSERT_EQ(a.poses[i].x, b.poses[i].x);
  }
  s.seed = 4242;
  const Simulation other(s);
  ScriptedDriver c({0.2, 0.0, 0.05});
  (void)other.run(c);
  int differ = 0;
  for (std::size_t i = 0; i < c.knee_current.size() && i < a.knee_current.size(); ++i) differ += c.knee_current[i] != a.knee_current[i];
  EXPECT_GT(differ, 100);
}
