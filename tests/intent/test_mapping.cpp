// Each profile option end to end: body model -> joint signals -> intent twist.
#include <gtest/gtest.h>

#include <cmath>

#include "harness.hpp"
#include "walkmate/intent/patient_profile.hpp"

using namespace walkmate;
using namespace walkmate::intent;
using walkmate::intent::test::Harness;

namespace {
// The last output of holding a push for `seconds`.
IntentOutput settle(Harness& h, Vec2 f, double seconds = 1.5) { return h.hold(f, seconds).back(); }
}  // namespace

TEST(IntentMapping, CalibratesTheNoTouchHoldingTorque) {
  Harness h;
  EXPECT_TRUE(h.est.calibrated());
  EXPECT_TRUE(h.saw(IntentEventType::calibration_done));
  // The knee holds the upper body's weight moment (body model ground truth, URDF sign).
  EXPECT_NEAR(h.est.holding_torque(JointId::knee_pitch), h.robot.motor_torque(JointId::knee_pitch) * -1.0, 0.1);
  const IntentOutput o = settle(h, {0.0, 0.0}, 2.0);
  EXPECT_FALSE(o.pushing);
  EXPECT_TRUE(o.u_h.is_zero());
  EXPECT_LT(o.push_magnitude, 1.0);
  EXPECT_EQ(o.status, Status::idle);
}

TEST(IntentMapping, CalibrationFailsWhenSomeoneTouches) {
  Harness h;
  h.events.clear();
  h.est.start_calibration(1.0);
  double tau_before = h.est.holding_torque(JointId::knee_pitch);
  // A wobbling touch during calibration: the knee load varies by several N m.
  for (int k = 0; k < 60; ++k) h.step(h.push({12.0 * std::sin(k * 0.3), 0.0}));
  EXPECT_TRUE(h.saw(IntentEventType::calibration_failed));
  EXPECT_DOUBLE_EQ(h.est.holding_torque(JointId::knee_pitch), tau_before);
}

TEST(IntentMapping, ForwardPushDrivesForwardAndPullIsOffByDefault) {
  Harness h;
  IntentOutput o = settle(h, {15.0, 0.0});
  EXPECT_TRUE(o.pushing);
  EXPECT_EQ(o.status, Status::ok);
  EXPECT_NEAR(o.push_force.x, 15.0, 1.5);
  EXPECT_NEAR(o.u_h.vx, 0.0175 * 14.0, 0.03);
  EXPECT_NEAR(o.u_h.omega, 0.0, 0.05);
  EXPECT_GT(o.confidence, 0.5);
  h.idle(1.0);
  o = settle(h, {-15.0, 0.0});
  EXPECT_TRUE(o.pushing);  // the pull is sensed ...
  EXPECT_LT(o.push_force.x, -12.0);
  EXPECT_TRUE(o.u_h.is_zero());  // ... but backward motion is off
}

TEST(IntentMapping, BackwardWhenEnabled) {
  PatientProfile p;
  p.backward = true;
  Harness h(p);
  const IntentOutput o = settle(h, {-15.0, 0.0});
  EXPECT_LT(o.u_h.vx, -0.15);
}

TEST(IntentMapping, SidewaysPushTurnsByDefaultOrTranslatesWhenLateral) {
  Harness rot;
  IntentOutput o = settle(rot, {12.0, 10.0});  // forward and to the left (west)
  EXPECT_GT(o.u_h.vx, 0.1);
  EXPECT_GT(o.u_h.omega, 0.3);  // counter-clockwise
  EXPECT_NEAR(o.u_h.vy, 0.0, 1e-12);
  rot.idle(1.0);
  o = settle(rot, {12.0, -10.0});  // east: clockwise
  EXPECT_LT(o.u_h.omega, -0.3);

  PatientProfile p;
  p.east_west = EastWest::lateral;
  Harness lat(p);
  o = settle(lat, {12.0, 10.0});
  EXPECT_GT(o.u_h.vy, 0.1);
  EXPECT_NEAR(o.u_h.omega, 0.0, 1e-12);
}

// The walk a push asks for keeps its sideways part whichever way east/west maps: the corridor
// leads at that pace (a push on the robot's side near a wall reads as a turn the compliance
// gives little weight, and the base stood under it). Lateral mapping: it is u_h's own motion.
TEST(IntentMapping, PushedVelocityKeepsTheSidewaysPartOfARotationPush) {
  Harness rot;
  IntentOutput o = settle(rot, {2.0, -14.0});  // nearly all to the robot's right
  ASSERT_EQ(o.status, Status::ok);
  EXPECT_LT(o.u_h.omega, -0.3);              // read as a clockwise turn
  EXPECT_LT(std::fabs(o.u_h.vx), 0.05);      // with almost no walk in u_h
  EXPECT_LT(o.pushed_velocity.y, -0.15);     // the walk it asks for: to the right
  EXPECT_NEAR(std::atan2(o.pushed_velocity.y, o.pushed_velocity.x), std::atan2(o.push_force.y, o.push_force.x), 0.15);
  rot.idle(1.0);
  EXPECT_EQ(settle(rot, {0.0, 0.0}).pushed_velocity.x, 0.0);  // not pushing: no walk

  PatientProfile p;
  p.east_west = EastWest::lateral;
  Harness lat(p);
  o = settle(lat, {12.0, 10.0});
  EXPECT_NEAR(o.pushed_velocity.x, o.u_h.vx, 1e-12);
  EXPECT_NEAR(o.pushed_velocity.y, o.u_h.vy, 1e-12);
}

TEST(IntentMapping, ReversedForFrontShoulderPushing) {
  PatientProfile p;
  p.contact = ContactPoint::front_shoulders;
  p.reversed = true;
  Harness h(p);
  // The person stands in front and walks forward: pushes the front shoulders towards base -x.
  IntentOutput o = settle(h, {-15.0, 0.0});
  EXPECT_TRUE(o.pushing);
  EXPECT_LT(o.u_h.vx, -0.15);  // the base drives reversed
  h.idle(1.0);
  // A pull towards the person (base +x) is the person's backward: off by default.
  o = settle(h, {15.0, 0.0});
  EXPECT_TRUE(o.u_h.is_zero());
  h.idle(1.0);
  // Pushing towards the person's left (base -y) turns counter-clockwise, as for the back.
  o = settle(h, {-12.0, -10.0});
  EXPECT_GT(o.u_h.omega, 0.3);
  // Lateral mapping: the base moves along the push.
  p.east_west = EastWest::lateral;
  Harness l(p);
  o = settle(l, {-12.0, -10.0});
  EXPECT_LT(o.u_h.vy, -0.1);
}

TEST(IntentMapping, NeckInputForAHemiplegicPatient) {
  PatientProfile p;
  p.contact = ContactPoint::neck;
  p.inputs = {{{false, 1.0}, {false, 1.0}, {false, 1.0}, {true, 1.0}, {true, 1.0}}};
  p.push_threshold = 3.0;
  Harness h(p);
  IntentOutput o = settle(h, {10.0, 0.0});
  EXPECT_TRUE(o.pushing);
  EXPECT_NEAR(o.push_force.x, 10.0, 1.5);
  EXPECT_GT(o.u_h.vx, 0.1);
  h.idle(1.0);
  o = settle(h, {8.0, 6.0});
  EXPECT_GT(o.u_h.omega, 0.15);
  // The head joints carry the estimate: their motion vectors are non-zero.
  EXPECT_GT(std::fabs(o.motion[static_cast<int>(JointId::head_pitch)].tau_ext), 0.2);
}

// A hemiplegic patient's hand lands off the head's middle (issue 22, class 7: 60 degrees of
// direction error on the neck walks). A forward push there twists the head yaw as a sideways
// push would; the shipped neck profile reads sideways from the hip roll, which it does not twist.
TEST(IntentMapping, AnOffCentreForwardPushOnTheNeckIsNotReadAsSideways) {
  const PatientProfile p =
      load_patient_profile(std::string(WALKMATE_SOURCE_DIR) + "/config/patients/neck_hemiplegic.yaml");
  ASSERT_EQ(p.contact, ContactPoint::neck);
  Harness h(p);
  const auto off_centre = [&](Vec2 f, double seconds) {
    IntentOutput o;
    for (double s = 0.0; s < seconds - 1e-9; s += h.dt) o = h.step(body::Push{ContactPoint::neck, f, 0.0, 0.12});
    return o;
  };
  IntentOutput o = off_centre({9.0, 0.0}, 2.0);
  EXPECT_TRUE(o.pushing);
  EXPECT_NEAR(o.push_force.x, 9.0, 1.5);
  EXPECT_LT(std::fabs(o.push_force.y), 1.5) << "an off-centre forward push read as sideways";
  EXPECT_LT(std::fabs(o.u_h.omega), 0.1);
  // A real sideways push, off centre too, still turns the robot.
  h.idle(1.0);
  o = off_centre({8.0, 6.0}, 2.0);
  EXPECT_NEAR(o.push_force.y, 6.0, 1.5);
  EXPECT_GT(o.u_h.omega, 0.15);
}

TEST(IntentMapping, JointGainsScaleTheirContribution) {
  PatientProfile p;
  p.inputs[0].gain = 2.0;
  p.inputs[1].gain = 2.0;
  p.adapt = false;
  Harness h(p);
  const IntentOutput o = settle(h, {8.0, 0.0});
  EXPECT_NEAR(o.push_force.x, 16.0, 2.0);
}

TEST(IntentMapping, InvalidInputStops) {
  Harness h;
  h.hold({15.0, 0.0}, 1.0);
  JointSignals js = h.robot.signals();
  js[JointId::knee_pitch].current = std::nan("");
  IntentOutput o = h.est.update(h.t + 0.02, js, h.touch);
  EXPECT_EQ(o.status, Status::input_invalid_joints);
  EXPECT_TRUE(o.u_h.is_zero());
  o = h.est.update(h.t - 1.0, h.robot.signals(), h.touch);
  EXPECT_EQ(o.status, Status::input_invalid_time);
  h.drain();
  EXPECT_TRUE(h.saw(IntentEventType::invalid_input));
}

TEST(IntentMapping, NotConfiguredGivesAStop) {
  IntentEstimator e;
  const IntentOutput o = e.update(0.0, JointSignals{}, ContactSensors{});
  EXPECT_EQ(o.status, Status::not_configured);
  EXPECT_TRUE(o.u_h.is_zero());
}

TEST(IntentMapping, SpeedIsScaledToTheLimits) {
  PatientProfile p;
  p.adapt = false;
  Harness h(p);
  const IntentOutput o = settle(h, {40.0, 15.0});  // within the knee's 27.7 N m
  EXPECT_LE(o.u_h.speed(), h.config.limits.max_speed + 1e-9);
  EXPECT_LE(std::fabs(o.u_h.omega), h.config.limits.max_omega + 1e-9);
  EXPECT_GT(o.u_h.speed(), 0.2);
}

// A heavy leaner puts part of their weight on the contact as well as pushing it (issue 22,
// class 3: the lean read as a backward push, 25-33 deg of direction error on back walks and the
// neck walks standing still). Both pitch joints feel the lean with the same lever, so the push
// is read from their difference.
namespace {
Vec2 leaning_push_estimate(const PatientProfile& p, bool separate_lean) {
  IntentConfig c;
  c.detection.separate_lean = separate_lean;
  Harness h(p, c);
  return h.hold({15.0, 0.0}, 2.0, 100.0).back().push_force;
}
}  // namespace

TEST(IntentMapping, ALeanOnTheBackIsNotReadAsABackwardPush) {
  const Vec2 separated = leaning_push_estimate(PatientProfile{}, true);
  EXPECT_NEAR(separated.x, 15.0, 2.0);
  // Averaging each joint's force reads the 100 N lean as a pull that cancels the push.
  EXPECT_LT(leaning_push_estimate(PatientProfile{}, false).x, 5.0);
}

TEST(IntentMapping, ALeanOnTheNeckIsNotReadAsABackwardPush) {
  const PatientProfile neck =
      load_patient_profile(std::string(WALKMATE_SOURCE_DIR) + "/config/patients/neck_hemiplegic.yaml");
  EXPECT_NEAR(leaning_push_estimate(neck, true).x, 15.0, 2.0);
}
