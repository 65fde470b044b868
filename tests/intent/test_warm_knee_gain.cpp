// A warm knee outranks personalisation (docs/method.md findings 6 and 7): the gain a hard push
// took is given back while the knee is warm, so the same walk takes a lighter push instead of a
// harder one (issue 22, class 3).
#include <gtest/gtest.h>

#include "harness.hpp"

using namespace walkmate;
using namespace walkmate::intent;
using walkmate::intent::test::Harness;

namespace {

// Pushes `newtons` for `seconds`, the knee's reported temperature set to `knee_c` (< 0: the body
// model's own); returns the learned gain scale at the end.
double push_with_knee_at(Harness& h, double newtons, double seconds, double knee_c) {
  for (double s = 0.0; s < seconds - 1e-9; s += h.dt) {
    h.robot.step(h.dt, h.push({newtons, 0.0}));
    h.t += h.dt;
    JointSignals js = h.robot.signals();
    if (knee_c >= 0.0) js[JointId::knee_pitch].temperature = knee_c;
    h.last = h.est.update(h.t, js, h.touch);
    h.drain();
  }
  return h.est.personal_state().gain_scale;
}

}  // namespace

TEST(WarmKnee, GivesBackTheGainAHardPushTook) {
  Harness cool({}, {}, 3), warm({}, {}, 3);
  const double learned = push_with_knee_at(cool, 40.0, 60.0, -1.0);
  push_with_knee_at(warm, 40.0, 60.0, -1.0);
  ASSERT_LT(learned, 0.6) << "a hard pusher's gain is lowered (finding 7)";
  // The same push for another minute: with a cool knee the gain stays learned; with a warm one
  // (above the estimator's 58 C warning) it returns toward the profile's.
  const double still_cool = push_with_knee_at(cool, 40.0, 60.0, 40.0);
  const double when_warm = push_with_knee_at(warm, 40.0, 60.0, 62.0);
  EXPECT_EQ(warm.last.thermal, ThermalState::warning);
  EXPECT_LT(still_cool, 0.6);
  EXPECT_GT(when_warm, 0.9);
  EXPECT_GT(warm.last.u_h.vx, cool.last.u_h.vx) << "the same push moves the robot faster: a lighter push will do";
}
