// One guard per hazard: the bumper latch and the thermal guard are the safety layer's; the
// intent estimator reports what it sees (the press, the reset gesture, the legs' heat).
#include <gtest/gtest.h>

#include "loop_harness.hpp"

using namespace walkmate;
using walkmate::testing::forward_push;
using walkmate::testing::Loop;

namespace {

// One cycle of the loop with the touch sensors and a knee temperature set by the test.
struct Touch {
  bool bumper = false;
  bool head_middle = false;
  double knee_c = -1.0;  // < 0: the body model's own
};

Status step(Loop& loop, const body::Push& push, const Touch& t) {
  loop.body.step(0.02, push);
  loop.fill_inputs();
  loop.in.sensors.contacts.value.bumpers[1] = t.bumper;
  loop.in.sensors.contacts.value.head_middle = t.head_middle;
  if (t.knee_c >= 0.0) loop.in.joints.value.joints[static_cast<std::size_t>(JointId::knee_pitch)].temperature = t.knee_c;
  const Status s = loop.controller.step(loop.in, loop.out);
  loop.velocity = loop.out.command;
  loop.pose = integrate(loop.pose, loop.velocity, 0.02);
  loop.now += 0.02;
  return s;
}

void run(Loop& loop, double seconds, const body::Push& push, const Touch& t = {}) {
  for (int i = 0; i < static_cast<int>(seconds / 0.02 + 0.5); ++i) step(loop, push, t);
}

void triple_tap(Loop& loop) {
  for (int k = 0; k < 3; ++k) {
    run(loop, 0.1, body::Push{}, Touch{false, true});
    run(loop, 0.1, body::Push{});
  }
}

}  // namespace

TEST(OneGuardPerHazard, TheBumperLatchIsTheSafetyLayersAndTheGestureReleasesIt) {
  Loop loop;
  run(loop, 1.0, forward_push(15.0));
  ASSERT_GT(loop.out.command.speed(), 0.05);
  run(loop, 0.1, forward_push(15.0), Touch{true});
  EXPECT_EQ(loop.out.status, Status::bumper_latched);
  // The estimator reports the press; it holds no latch of its own.
  EXPECT_TRUE(loop.controller.details().intent.bumper_pressed);
  EXPECT_NE(loop.controller.details().intent.status, Status::bumper_latched);
  // The latch outlives the press: the base stops and stays.
  run(loop, 2.0, forward_push(15.0));
  EXPECT_EQ(loop.out.status, Status::bumper_latched);
  EXPECT_TRUE(loop.out.command.is_zero());
  // The therapist's triple tap on the head asks the estimator, which tells the one latch.
  triple_tap(loop);
  run(loop, 1.0, forward_push(15.0));
  EXPECT_NE(loop.out.status, Status::bumper_latched) << to_string(loop.out.status);
  EXPECT_GT(loop.out.command.speed(), 0.05);
  // The console's reset is the same latch.
  run(loop, 0.1, forward_push(15.0), Touch{true});
  EXPECT_FALSE(loop.controller.reset_bumper_latch()) << "refused while pressed";
  run(loop, 0.1, forward_push(15.0));
  EXPECT_EQ(loop.out.status, Status::bumper_latched);
  EXPECT_TRUE(loop.controller.reset_bumper_latch());
  run(loop, 2.5, forward_push(15.0));  // (the press left a live hit for hit_lifetime_s)
  EXPECT_GT(loop.out.command.speed(), 0.05);
}

TEST(OneGuardPerHazard, TheThermalGuardIsTheSafetyLayers) {
  const SafetySettings safety;  // warn 60, stop 70, min factor 0.3
  Loop loop;
  run(loop, 1.0, forward_push(15.0));
  // 64 deg C: the estimator reports "warm" (its warning is at 58) but does not slow the push; the
  // speed factor is the safety layer's alone.
  run(loop, 0.5, forward_push(15.0), Touch{false, false, 64.0});
  const StepDetails& d = loop.controller.details();
  EXPECT_EQ(d.intent.thermal, intent::ThermalState::warning);
  EXPECT_TRUE(is_ok(d.intent.status));
  const double expected = 1.0 - (1.0 - safety.thermal.min_factor) * (64.0 - safety.thermal.warn_c) /
                                    (safety.thermal.stop_c - safety.thermal.warn_c);
  EXPECT_DOUBLE_EQ(d.speed_factor, expected);
  EXPECT_LE(loop.out.command.speed(), 0.35 * expected + 1e-9);
  // 59 deg C: warm for the estimator's report, below the guard's warning: full speed allowed.
  run(loop, 0.5, forward_push(15.0), Touch{false, false, 59.0});
  EXPECT_DOUBLE_EQ(loop.controller.details().speed_factor, 1.0);
  // At the guard's stop temperature the safety layer stops; the estimator only reports.
  run(loop, 0.5, forward_push(15.0), Touch{false, false, 71.0});
  EXPECT_EQ(loop.out.status, Status::thermal_stop);
  EXPECT_NE(loop.controller.details().intent.status, Status::thermal_stop);
}
