// Each rule of the safety layer on its own, then the two-cycle stop and resumption.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "safety/safety_fixture.hpp"
#include "walkmate/safety/safety_monitor.hpp"
#include "walkmate/safety/stop_generator.hpp"

namespace walkmate {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

SafetyMonitor configured(SafetyConfig c = {}) {
  SafetyMonitor m;
  EXPECT_EQ(m.configure(c), "");
  return m;
}

Status assess(SafetyMonitor& m, const StepInput& in) {
  SafetyVerdict v;
  const Status s = m.assess(in, v);
  EXPECT_EQ(s, v.status);
  EXPECT_EQ(v.stop, !is_ok(s));
  return s;
}

TEST(SafetyMonitor, NominalInputIsOk) {
  auto m = configured();
  SafetyVerdict v;
  EXPECT_EQ(m.assess(test::valid_input(1.0), v), Status::ok);
  EXPECT_FALSE(v.stop);
  EXPECT_DOUBLE_EQ(v.speed_factor, 1.0);
  Twist2 cmd;
  EXPECT_EQ(m.apply(v, {0.005, 0.0, 0.01}, 2.0, {1.0, 0.0}, cmd), Status::ok);
  EXPECT_DOUBLE_EQ(cmd.vx, 0.005);
  EXPECT_DOUBLE_EQ(cmd.omega, 0.01);
}

TEST(SafetyMonitor, NotConfigured) {
  SafetyMonitor m;
  SafetyVerdict v;
  EXPECT_EQ(m.assess(test::valid_input(1.0), v), Status::not_configured);
  Twist2 cmd{1, 1, 1};
  EXPECT_EQ(m.apply(v, {0.1, 0, 0}, 1.0, {}, cmd), Status::not_configured);
  EXPECT_TRUE(cmd.is_zero());
}

struct SourceCase {
  const char* name;
  std::function<void(StepInput&, double stamp)> set_stamp;
  Status stale;
};

TEST(SafetyMonitor, EachStaleOrMissingSourceIsNamed) {
  SafetyConfig c;
  c.require_person = true;
  const SourceCase cases[] = {
      {"pose", [](StepInput& in, double t) { in.map_T_base.stamp = t; }, Status::input_stale_odometry},
      {"velocity", [](StepInput& in, double t) { in.base_velocity.stamp = t; }, Status::input_stale_odometry},
      {"laser 0", [](StepInput& in, double t) { in.sensors.lasers[0].stamp = t; }, Status::input_stale_laser},
      {"laser 2", [](StepInput& in, double t) { in.sensors.lasers[2].stamp = t; }, Status::input_stale_laser},
      {"sonar 1", [](StepInput& in, double t) { in.sensors.sonars[1].stamp = t; }, Status::input_stale_sonar},
      {"joints", [](StepInput& in, double t) { in.joints.stamp = t; }, Status::input_stale_joints},
      {"touch", [](StepInput& in, double t) { in.sensors.contacts.stamp = t; }, Status::input_stale_touch},
      {"person", [](StepInput& in, double t) { in.person.stamp = t; }, Status::input_stale_person},
  };
  const double now = 10.0;
  for (const auto& k : cases) {
    for (const double stamp : {now - 1.0, kNaN, now + 0.5}) {  // old, never received, future
      auto m = configured(c);
      StepInput in = test::valid_input(now);
      k.set_stamp(in, stamp);
      EXPECT_EQ(assess(m, in), k.stale) << k.name << " stamp " << stamp;
    }
  }
  // Unused slots are not checked: laser 3 and sonars 2, 3 were never received.
  auto m = configured(c);
  EXPECT_EQ(assess(m, test::valid_input(now)), Status::ok);
}

TEST(SafetyMonitor, InvalidValuesAreNamed) {
  const struct {
    const char* name;
    std::function<void(StepInput&)> corrupt;
    Status expected;
  } cases[] = {
      {"pose NaN", [](StepInput& in) { in.map_T_base.value.yaw = kNaN; }, Status::input_invalid_odometry},
      {"velocity implausible", [](StepInput& in) { in.base_velocity.value.vx = 3.0; }, Status::input_invalid_odometry},
      {"laser NaN", [](StepInput& in) { in.sensors.lasers[1].value.ranges[4] = std::nanf(""); }, Status::input_invalid_laser},
      {"laser negative", [](StepInput& in) { in.sensors.lasers[0].value.ranges[0] = -0.1F; }, Status::input_invalid_laser},
      {"laser beam count", [](StepInput& in) { in.sensors.lasers[2].value.beam_count = 14; }, Status::input_invalid_laser},
      {"sonar negative", [](StepInput& in) { in.sensors.sonars[0].value.range = -1.0F; }, Status::input_invalid_sonar},
      {"sonar NaN", [](StepInput& in) { in.sensors.sonars[1].value.range = std::nanf(""); }, Status::input_invalid_sonar},
      {"knee angle", [](StepInput& in) { in.joints.value[JointId::knee_pitch].sensed = 0.7; }, Status::input_invalid_joints},
      {"head pitch", [](StepInput& in) { in.joints.value[JointId::head_pitch].commanded = -0.8; }, Status::input_invalid_joints},
      {"current", [](StepInput& in) { in.joints.value[JointId::hip_roll].current = -0.1; }, Status::input_invalid_joints},
      {"temperature", [](StepInput& in) { in.joints.value[JointId::hip_pitch].temperature = kNaN; }, Status::input_invalid_joints},
      {"temp status", [](StepInput& in) { in.joints.value[JointId::knee_pitch].temperature_status = 4; }, Status::input_invalid_joints},
  };
  for (const auto& k : cases) {
    auto m = configured();
    StepInput in = test::valid_input(5.0);
    k.corrupt(in);
    EXPECT_EQ(assess(m, in), k.expected) << k.name;
  }
  // +inf is "no return", not invalid.
  auto m = configured();
  StepInput in = test::valid_input(5.0);
  in.sensors.lasers[0].value.ranges[3] = std::numeric_limits<float>::infinity();
  in.sensors.sonars[0].value.range = std::numeric_limits<float>::infinity();
  EXPECT_EQ(assess(m, in), Status::ok);
}

TEST(SafetyMonitor, TimeMustAdvance) {
  auto m = configured();
  EXPECT_EQ(assess(m, test::valid_input(1.0)), Status::ok);
  EXPECT_EQ(assess(m, test::valid_input(1.0)), Status::input_invalid_time);   // stalled
  EXPECT_EQ(assess(m, test::valid_input(0.98)), Status::input_invalid_time);  // backwards
  StepInput nan_time = test::valid_input(1.0);
  nan_time.now = kNaN;
  EXPECT_EQ(assess(m, nan_time), Status::input_invalid_time);
  EXPECT_EQ(assess(m, test::valid_input(1.02)), Status::ok);  // past the newest time seen
  m.reset();
  EXPECT_EQ(assess(m, test::valid_input(0.5)), Status::ok);  // after a deliberate clock reset
}

TEST(SafetyMonitor, FrozenJointSensor) {
  auto m = configured();
  // The knee repeats the exact same angle and current while the others stay noisy.
  double t = 0.0;
  Status last = Status::ok;
  int cycle = 0;
  for (; t < 3.0; t += 0.02, ++cycle) {
    StepInput in = test::valid_input(t, cycle);
    in.joints.value[JointId::knee_pitch].sensed = 0.01;
    in.joints.value[JointId::knee_pitch].current = 0.8;
    last = assess(m, in);
    if (last != Status::ok) break;
  }
  EXPECT_EQ(last, Status::input_frozen_joints);
  EXPECT_NEAR(t, 2.0, 0.021);
  // Live values again: resumes.
  t += 0.02;
  EXPECT_EQ(assess(m, test::valid_input(t, cycle + 1)), Status::ok);
}

TEST(SafetyMonitor, UnwatchedHeadMayRepeat) {
  auto m = configured();
  for (int k = 0; k < 200; ++k) {
    StepInput in = test::valid_input(0.02 * k, k);
    in.joints.value[JointId::head_yaw].sensed = 0.0;
    in.joints.value[JointId::head_yaw].current = 0.0;
    ASSERT_EQ(assess(m, in), Status::ok) << k;
  }
}

TEST(SafetyMonitor, BumperLatchHoldsUntilReset) {
  auto m = configured();
  EXPECT_EQ(assess(m, test::valid_input(0.0)), Status::ok);
  StepInput pressed = test::valid_input(0.02, 1);
  pressed.sensors.contacts.value.bumpers[2] = true;
  EXPECT_EQ(assess(m, pressed), Status::bumper_latched);
  EXPECT_FALSE(m.reset_bumper_latch());  // still pressed
  for (int k = 2; k < 50; ++k) EXPECT_EQ(assess(m, test::valid_input(0.02 * k, k)), Status::bumper_latched);
  EXPECT_TRUE(m.bumper_latched());
  EXPECT_TRUE(m.reset_bumper_latch());
  EXPECT_EQ(assess(m, test::valid_input(1.0, 50)), Status::ok);
}

TEST(SafetyMonitor, ThermalGuard) {
  // A guard configured to slow as well as stop (the defaults do not slow: see ThermalConfig).
  SafetyConfig c;
  c.thermal.min_factor = 0.3;
  c.thermal.status_factor = {1.0, 0.6, 0.0, 0.0};
  auto m = configured(c);
  auto at = [&](double t, double knee_c, int status = 0, double hip_roll_c = 40.0) {
    StepInput in = test::valid_input(t, static_cast<int>(t * 50));
    in.joints.value[JointId::knee_pitch].temperature = knee_c;
    in.joints.value[JointId::knee_pitch].temperature_status = status;
    in.joints.value[JointId::hip_roll].temperature = hip_roll_c;
    SafetyVerdict v;
    m.assess(in, v);
    return v;
  };
  auto v = at(0.02, 59.0);
  EXPECT_EQ(v.status, Status::ok);
  v = at(0.04, 65.0);  // halfway from 60 to 70: 1 - 0.7 * 0.5
  EXPECT_EQ(v.status, Status::limited);
  EXPECT_NEAR(v.speed_factor, 0.65, 1e-12);
  EXPECT_EQ(v.hottest, JointId::knee_pitch);
  v = at(0.06, 50.0, 1);  // the ALMemory status: hot
  EXPECT_NEAR(v.speed_factor, 0.6, 1e-12);
  v = at(0.08, 50.0, 2);  // very hot: stop before NAOqi's protection
  EXPECT_EQ(v.status, Status::thermal_stop);
  v = at(0.10, 50.0, 0);
  EXPECT_EQ(v.status, Status::ok);
  v = at(0.12, 70.0);
  EXPECT_EQ(v.status, Status::thermal_stop);
  EXPECT_TRUE(m.thermal_stopped());
  v = at(0.14, 68.0);  // hysteresis: below 70 but not below 67
  EXPECT_EQ(v.status, Status::thermal_stop);
  v = at(0.16, 66.9);
  EXPECT_EQ(v.status, Status::limited);
  EXPECT_NEAR(v.speed_factor, 1.0 - 0.7 * 0.69, 1e-9);
  v = at(0.18, 40.0, 0, 95.0);  // hip roll is not guarded by default
  EXPECT_EQ(v.status, Status::ok);
}

TEST(SafetyMonitor, DefaultThermalGuardStopsAtStatus2WithoutSlowingBefore) {
  auto m = configured();
  auto at = [&](double t, double knee_c, int status) {
    StepInput in = test::valid_input(t, static_cast<int>(t * 50));
    in.joints.value[JointId::knee_pitch].temperature = knee_c;
    in.joints.value[JointId::knee_pitch].temperature_status = status;
    SafetyVerdict v;
    m.assess(in, v);
    return v;
  };
  // Warm, Pepper's first stage (status 1): the walk goes on at full speed.
  SafetyVerdict v = at(0.02, 65.0, 1);
  EXPECT_EQ(v.status, Status::ok);
  EXPECT_DOUBLE_EQ(v.speed_factor, 1.0);
  // Status 2 (Pepper's body safe resting follows): the real limit, the guard stops first.
  v = at(0.04, 68.0, 2);
  EXPECT_EQ(v.status, Status::thermal_stop);
}

TEST(SafetyMonitor, StopDistanceRule) {
  auto m = configured();
  SafetyVerdict v;
  m.assess(test::valid_input(0.0), v);
  Twist2 cmd;
  EXPECT_EQ(m.apply(v, {0.005, 0.0, 0.0}, 0.5, {1.0, 0.0}, cmd), Status::ok);
  m.assess(test::valid_input(0.02, 1), v);
  EXPECT_EQ(m.apply(v, {0.01, 0.0, 0.0}, 0.05, {1.0, 0.0}, cmd), Status::obstacle_too_close);
  EXPECT_NEAR(cmd.vx, 0.0, 1e-12);  // decelerated from 0.005 by up to 0.006
  m.assess(test::valid_input(0.04, 2), v);
  EXPECT_EQ(m.apply(v, {-0.004, 0.002, 0.0}, 0.05, {1.0, 0.0}, cmd), Status::ok);  // away is fine
  EXPECT_DOUBLE_EQ(cmd.vx, -0.004);
  m.assess(test::valid_input(0.06, 3), v);
  EXPECT_EQ(m.apply(v, {0.0, 0.002, 0.0}, kNaN, {}, cmd), Status::obstacle_too_close);  // unknown clearance
}

TEST(SafetyMonitor, ApplyHoldsTheProposalToTheLimits) {
  auto m = configured();
  SafetyVerdict v;
  Twist2 cmd;
  double t = 0.0;
  for (int k = 0; k < 100; ++k, t += 0.02) {
    m.assess(test::valid_input(t, k), v);
    const Twist2 before = m.last_command();
    m.apply(v, {1.0, 1.0, 5.0}, 3.0, {}, cmd);
    EXPECT_LE(norm(cmd.linear() - before.linear()), 0.3 * 0.02 + 1e-12);
    EXPECT_LE(std::fabs(cmd.omega - before.omega), 0.75 * 0.02 + 1e-12);
    EXPECT_LE(cmd.speed(), 0.35 + 1e-12);
    EXPECT_LE(std::fabs(cmd.omega), 1.0 + 1e-12);
  }
  EXPECT_NEAR(cmd.speed(), 0.35, 1e-9);
  EXPECT_NEAR(cmd.omega, 1.0, 1e-9);
}

TEST(SafetyMonitor, StaleLaserStopsWithinTwoCyclesAndResumes) {
  // Walking at 0.3 m/s at 50 Hz; the lasers stop updating at t = 2.5 s.
  auto m = configured();
  SafetyVerdict v;
  Twist2 cmd;
  const double dt = 0.02, timeout = m.config().timeouts.laser_s, t_last = 2.5;
  int k = 0;
  for (; k < 100; ++k) {  // accelerate to 0.3 m/s
    m.assess(test::valid_input(k * dt, k), v);
    m.apply(v, {0.3, 0.0, 0.0}, 3.0, {}, cmd);
  }
  EXPECT_NEAR(cmd.vx, 0.3, 1e-9);
  int first_stop = -1;
  double speed_before = cmd.speed();
  for (; k < 250; ++k) {
    const double now = k * dt;
    StepInput in = test::valid_input(now, k);
    if (now > t_last) {
      for (auto& l : in.sensors.lasers) l.stamp = t_last;
    }
    const Status s = m.assess(in, v);
    const Status out = m.apply(v, {0.3, 0.0, 0.0}, 3.0, {}, cmd);
    EXPECT_EQ(s, out);
    if (s != Status::ok && first_stop < 0) first_stop = k;
    if (first_stop >= 0) {
      EXPECT_EQ(s, Status::input_stale_laser);
      EXPECT_NEAR(cmd.speed(), std::max(0.0, speed_before - 0.3 * dt), 1e-9) << k;  // at the limit
    }
    speed_before = cmd.speed();
  }
  ASSERT_GE(first_stop, 0);
  const double age_at_stop = first_stop * dt - t_last;
  EXPECT_GT(age_at_stop, timeout);
  EXPECT_LE(age_at_stop, timeout + 2 * dt);  // the stop starts within two cycles of the timeout
  EXPECT_DOUBLE_EQ(cmd.speed(), 0.0);        // and reaches standstill (0.3 / 0.006 = 50 cycles)
  // Fresh lasers again: the robot may move again at once.
  EXPECT_EQ(m.assess(test::valid_input(k * dt, k), v), Status::ok);
  EXPECT_EQ(m.apply(v, {0.3, 0.0, 0.0}, 3.0, {}, cmd), Status::ok);
  EXPECT_NEAR(cmd.vx, 0.006, 1e-12);
}

TEST(StopGenerator, DeceleratesAlongTheMotionAtTheLimit) {
  const MotionLimits l;
  const Twist2 s = decelerate({0.3, 0.4, 1.0}, l, 0.02);
  EXPECT_NEAR(s.speed(), 0.5 - 0.006, 1e-12);
  EXPECT_NEAR(s.vy / s.vx, 0.4 / 0.3, 1e-12);
  EXPECT_NEAR(s.omega, 1.0 - 0.015, 1e-12);
  const Twist2 z = decelerate({0.003, 0.0, -0.01}, l, 0.02);
  EXPECT_TRUE(z.is_zero());  // never past zero
  EXPECT_TRUE(decelerate({kNaN, 0.0, 0.0}, l, 0.02).is_zero());
  EXPECT_EQ(cycles_to_stop({0.3, 0.0, 0.0}, l, 0.02), 50);
  EXPECT_EQ(cycles_to_stop({0.0, 0.0, 0.75}, l, 0.02), 50);
  Twist2 u{0.35, 0.0, 1.0};
  const int n = cycles_to_stop(u, l, 0.02);
  EXPECT_EQ(n, 67);  // the yaw rate takes longest: 1.0 / 0.015 = 66.7 cycles
  for (int k = 0; k < n - 1; ++k) u = decelerate(u, l, 0.02);
  EXPECT_FALSE(u.is_zero());
  EXPECT_TRUE(decelerate(u, l, 0.02).is_zero());
}

TEST(SafetyConfigCheck, NamesTheParameter) {
  EXPECT_EQ(check(SafetyConfig{}), "");
  SafetyConfig c;
  c.timeouts.laser_s = 0.0;
  EXPECT_NE(check(c).find("safety.timeouts.laser_s = 0"), std::string::npos) << check(c);
  c = {};
  c.laser_beams[1] = 65;
  EXPECT_NE(check(c).find("safety.laser_beams[1] = 65"), std::string::npos) << check(c);
  c = {};
  c.thermal.stop_c = 55.0;
  EXPECT_NE(check(c).find("safety.thermal.stop_c = 55"), std::string::npos) << check(c);
  c = {};
  c.limits.max_accel = -1.0;
  EXPECT_NE(check(c).find("safety.limits.max_accel = -1"), std::string::npos) << check(c);
  SafetyMonitor m;
  EXPECT_NE(m.configure(c), "");
  EXPECT_FALSE(m.configured());
}

}  // namespace
}  // namespace walkmate
