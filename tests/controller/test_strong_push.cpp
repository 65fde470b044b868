// A strong push that drives the knee to its torque limit is a reading, not a fault: the joint
// signals stay valid and the saturated joint reads as a strong push, so the walk goes on (issue
// 22, class 3).
#include <gtest/gtest.h>

#include "loop_harness.hpp"

using namespace walkmate;
using walkmate::testing::forward_push;
using walkmate::testing::Loop;

namespace {

constexpr std::size_t kKnee = static_cast<std::size_t>(JointId::knee_pitch);

struct StrongPush {
  int invalid_cycles = 0;
  double peak_knee_current = 0.0;
  double mean_speed = 0.0;  // over the last second
};

// The person pushes `newtons` at the back for `seconds`; the robot's base follows its command.
StrongPush push_hard(Loop& loop, double newtons, double seconds) {
  StrongPush r;
  const int n = static_cast<int>(seconds / 0.02 + 0.5);
  for (int i = 0; i < n; ++i) {
    const Status s = loop.step(forward_push(newtons));
    if (s == Status::input_invalid_joints) ++r.invalid_cycles;
    r.peak_knee_current = std::max(r.peak_knee_current, loop.in.joints.value.joints[kKnee].current);
    if (i >= n - 50) r.mean_speed += loop.out.command.speed() / 50.0;
  }
  return r;
}

}  // namespace

TEST(StrongPush, EveryLegMotorAtItsTorqueLimitReadsAsAValidCurrent) {
  const body::BodyModelConfig b;
  const SafetySettings safety;
  for (std::size_t j = 0; j < 3; ++j) {  // knee pitch, hip pitch, hip roll
    const double saturated = b.joints[j].max_torque / (b.motor_torque_constant * b.joints[j].gear_ratio);
    EXPECT_LT(saturated + 5.0 * b.current_noise, safety.max_current_a) << to_string(static_cast<JointId>(j));
  }
}

TEST(StrongPush, AKneeAtItsTorqueLimitIsAStrongPushNotABrokenSensor) {
  Loop loop;
  push_hard(loop, 15.0, 1.0);
  // 70 N on the back is more than the knee's motor holds (27.7 N m at 0.53 m: 53 N).
  const StrongPush r = push_hard(loop, 70.0, 3.0);
  EXPECT_GT(r.peak_knee_current, 12.0) << "the push saturates the knee";
  EXPECT_EQ(r.invalid_cycles, 0);
  EXPECT_GT(loop.controller.details().intent.push_force.x, 40.0) << "a saturated joint reads as a strong push";
  EXPECT_GT(r.mean_speed, 0.3) << "the base goes where it is pushed";
}
