// The body model's physics: levers, servo deflection, current, heat, determinism.
#include <gtest/gtest.h>

#include <cmath>

#include "walkmate/body/body_model.hpp"
#include "walkmate/core/error.hpp"

using namespace walkmate;
using namespace walkmate::body;

namespace {
const JointState& joint(const BodyModel& m, JointId j) { return m.signals()[j]; }
}  // namespace

TEST(BodyModel, ContactNamesRoundTrip) {
  for (int i = 0; i < kContactPointCount; ++i) {
    const auto c = static_cast<ContactPoint>(i);
    EXPECT_EQ(contact_from_string(to_string(c)), c);
  }
  EXPECT_FALSE(contact_from_string("elbow").has_value());
}

TEST(BodyModel, PushTorquesFollowTheLeverArms) {
  const BodyModelConfig c;
  Push p;
  p.force = {10.0, 0.0};
  auto t = push_torques(c, p);
  // Back contact 0.86 m high: knee lever 0.526 m, hip pitch 0.258 m; URDF sign is negative
  // for a forward push on the leg joints (their child link is below the axis).
  EXPECT_NEAR(t[0], -10.0 * (0.86 - 0.334), 1e-9);
  EXPECT_NEAR(t[1], -10.0 * (0.86 - 0.602), 1e-9);
  EXPECT_NEAR(t[2], 0.0, 1e-12);
  EXPECT_EQ(t[3], 0.0);
  EXPECT_EQ(t[4], 0.0);
  p.force = {0.0, 10.0};  // to the left: the upper body rolls left = positive HipRoll
  t = push_torques(c, p);
  EXPECT_NEAR(t[2], 10.0 * (0.86 - 0.681), 1e-9);
  // A lean load behind the pitch axes tips the robot backwards (positive URDF pitch).
  p = Push{};
  p.lean_load = 100.0;
  t = push_torques(c, p);
  EXPECT_NEAR(t[0], 0.10 * 100.0, 1e-9);  // world -r_x F_z = -10 N m, URDF sign flips it
  // Neck contact loads the head joints too.
  p = Push{ContactPoint::neck, {10.0, 5.0}, 0.0, 0.0};
  t = push_torques(c, p);
  EXPECT_GT(t[4], 0.0);  // forward push on the back of the head: looks down (positive pitch)
  EXPECT_NE(t[3], 0.0);
  EXPECT_LT(t[0], 0.0);
}

TEST(BodyModel, GravityAtZeroPoseMatchesTheUrdfMasses) {
  // A very stiff servo keeps the pose at zero: the holding torque is the URDF's weight moment.
  BodyModelConfig c;
  for (auto& j : c.joints) {
    j.stiffness *= 200.0;
    j.damping *= std::sqrt(200.0);
  }
  BodyModel m(c);
  m.settle(1.0);
  // World torque -2.16 N m (tips backwards); in URDF coordinates +2.16 for the knee.
  EXPECT_NEAR(m.gravity_torque(JointId::knee_pitch), 2.16, 0.02);
  EXPECT_NEAR(m.gravity_torque(JointId::hip_pitch), 2.21, 0.02);
  EXPECT_NEAR(m.gravity_torque(JointId::hip_roll), 0.0, 1e-3);
}

TEST(BodyModel, RestsInStaticBalanceAndCurrentIsTheMotorTorque) {
  BodyModel m;
  m.settle(2.0);
  for (int j = 0; j < kJointCount; ++j) {
    const auto id = static_cast<JointId>(j);
    // Friction can hold a little (Coulomb); otherwise the motor balances gravity exactly.
    EXPECT_NEAR(m.motor_torque(id) + m.gravity_torque(id), 0.0, m.config().joints[j].coulomb + 1e-6) << to_string(id);
    const double i = std::fabs(m.motor_torque(id)) / (0.02 * m.config().joints[j].gear_ratio);
    EXPECT_NEAR(joint(m, id).current, i, 0.1) << to_string(id);
  }
  // Gravity grows with the backward tilt (a negative stiffness), so the knee rests deflected
  // backwards by more than the zero-pose moment over k.
  EXPECT_GT(m.angle(JointId::knee_pitch), 2.16 / 500.0);
}

TEST(BodyModel, PushDeflectsTheKneeAndRaisesTheCurrent) {
  BodyModel m;
  m.settle(1.0);
  const double i0 = joint(m, JointId::knee_pitch).current;
  const double q0 = m.angle(JointId::knee_pitch);
  Push p;
  p.force = {15.0, 0.0};
  for (int k = 0; k < 100; ++k) m.step(0.02, p);
  const double tau = 15.0 * (0.86 - 0.334);
  EXPECT_NEAR(m.push_torque(JointId::knee_pitch), -tau, 1e-9);
  // Forward deflection about tau / k (gravity's negative stiffness adds ~15 %).
  const double dq = m.angle(JointId::knee_pitch) - q0;
  EXPECT_LT(dq, -tau / 500.0);
  EXPECT_GT(dq, -1.3 * tau / 500.0);
  // Static balance with the push: motor + gravity + push = 0 up to friction.
  const double coulomb = m.config().joints[0].coulomb;
  EXPECT_NEAR(m.motor_torque(JointId::knee_pitch) + m.gravity_torque(JointId::knee_pitch) - tau, 0.0, coulomb + 1e-3);
  EXPECT_NEAR(joint(m, JointId::knee_pitch).current, std::fabs(m.motor_torque(JointId::knee_pitch)) / (0.02 * 108.33), 0.1);
  EXPECT_GT(joint(m, JointId::knee_pitch).current, i0 + 1.0);
  // The sensed angle is quantised to the 12-bit encoder.
  const double res = 2.0 * kPi / 4096.0;
  const double counts = joint(m, JointId::knee_pitch).sensed / res;
  EXPECT_NEAR(counts, std::round(counts), 1e-9);
}

TEST(BodyModel, DeterministicForASeedAndDifferentAcrossSeeds) {
  BodyModelConfig c;
  c.seed = 42;
  BodyModel a(c), b(c);
  c.seed = 43;
  BodyModel d(c);
  Push p;
  p.force = {12.0, 3.0};
  bool differs = false;
  for (int k = 0; k < 50; ++k) {
    a.step(0.02, p);
    b.step(0.02, p);
    d.step(0.02, p);
    EXPECT_EQ(a.signals()[JointId::knee_pitch].current, b.signals()[JointId::knee_pitch].current);
    differs |= a.signals()[JointId::knee_pitch].current != d.signals()[JointId::knee_pitch].current;
  }
  EXPECT_TRUE(differs);
}

TEST(BodyModel, HeavyLoadHeatsTheKneeThroughTheStatusLevels) {
  BodyModel m;
  Push p;
  p.force = {35.0, 0.0};  // ~18 N m at the knee: a heavy leaner
  double t2 = -1.0;
  for (int k = 0; k < 50 * 1200 && t2 < 0.0; ++k) {
    m.step(0.02, p);
    if (m.temperature_status(JointId::knee_pitch) >= 2) t2 = m.time();
  }
  ASSERT_GT(t2, 0.0) << "the knee never reached status 2";
  EXPECT_GT(t2, 60.0);  // first order with a 300 s time constant: minutes, not seconds
  EXPECT_GE(m.temperature(JointId::knee_pitch), 67.9);
  for (int k = 0; k < 50; ++k) m.step(0.02, p);  // let the softer servo settle
  // Status 2 cuts stiffness by 40 %: the same push deflects the knee further.
  const double q_hot = m.angle(JointId::knee_pitch);
  BodyModel cold;
  for (int k = 0; k < 100; ++k) cold.step(0.02, p);
  EXPECT_LT(q_hot, cold.angle(JointId::knee_pitch) * 1.3);
  // With 40 % less stiffness and torque the heavy push folds the knee onto its end stop, as on
  // Pepper (body safe resting at status 2).
  EXPECT_LT(q_hot, -0.3);
  // Cooling: released at status 1, the knee cools and the status drops back to 0.
  BodyModel c1;
  while (c1.temperature_status(JointId::knee_pitch) < 1 && c1.time() < 1200.0) c1.step(0.02, p);
  ASSERT_EQ(c1.temperature_status(JointId::knee_pitch), 1);
  for (int k = 0; k < 50 * 900; ++k) c1.step(0.02);
  EXPECT_EQ(c1.temperature_status(JointId::knee_pitch), 0);
  EXPECT_LT(c1.temperature(JointId::knee_pitch), 40.0);
  // A walking load (15 N) stays below status 1.
  BodyModel w;
  p.force = {15.0, 0.0};
  for (int k = 0; k < 50 * 1800; ++k) w.step(0.02, p);
  EXPECT_EQ(w.temperature_status(JointId::knee_pitch), 0);
  EXPECT_LT(w.temperature(JointId::knee_pitch), 55.0);
}

TEST(BodyModel, InvalidConfigThrowsNamingTheKey) {
  BodyModelConfig c;
  c.joints[0].stiffness = -1.0;
  try {
    BodyModel m(c);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("body.joints.KneePitch.stiffness"), std::string::npos) << e.what();
  }
  c = BodyModelConfig{};
  c.thermal.status_thresholds = {70.0, 65.0, 80.0};
  EXPECT_FALSE(check(c).empty());
}
