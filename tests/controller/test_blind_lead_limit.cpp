// The blind-lead limit (reversed driving, issue 22 class 1): toward a direction no laser sees
// (Pepper's rear wedge, only the back sonar), the command's component along the sonar's axis is
// held to the speed whose stopping zone stop_distance + v T + v^2 / (2 a) fits the free range
// the echo reports beyond the shell.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "controller/blind_lead_limit.hpp"
#include "walkmate/core/sensor_layout.hpp"

namespace walkmate {
namespace {

constexpr double kStop = 0.10, kAccel = 0.3, kT = 0.5;
constexpr std::size_t kFront = 0, kBack = 1;  // Pepper's sonars, in layout order

double zone(double v) { return kStop + v * kT + v * v / (2.0 * kAccel); }

// Both sonars heard from at time 0: the back one at `back_m` (inf: no echo), the front one free.
SensorFrame echoes(double back_m) {
  SensorFrame f;
  f.sonars[kFront].stamp = 0.0;
  f.sonars[kBack].stamp = 0.0;
  f.sonars[kBack].value.range = static_cast<float>(back_m);
  return f;
}

// How far beyond the shell's back the back sonar's echo lies.
double beyond_shell(const SensorLayout& layout, const Footprint& fp, double range) {
  const SonarSpec& s = layout.sonars[kBack];
  const Vec2 axis{std::cos(s.base_T_sensor.yaw), std::sin(s.base_T_sensor.yaw)};
  return range - (fp.support(axis) - dot(s.base_T_sensor.position(), axis));
}

TEST(BlindLeadLimit, PeppersRearWedgeIsWhereNoLaserSees) {
  const SensorLayout layout = pepper_sensor_layout();
  EXPECT_TRUE(unseen_by_lasers(layout, kPi));
  EXPECT_TRUE(unseen_by_lasers(layout, 135.0 * kPi / 180.0));
  EXPECT_TRUE(unseen_by_lasers(layout, -135.0 * kPi / 180.0));
  EXPECT_FALSE(unseen_by_lasers(layout, 0.0));                   // the front laser
  EXPECT_FALSE(unseen_by_lasers(layout, 100.0 * kPi / 180.0));   // a side laser
  EXPECT_FALSE(unseen_by_lasers(layout, layout.sonars[kFront].base_T_sensor.yaw));
  EXPECT_TRUE(unseen_by_lasers(layout, layout.sonars[kBack].base_T_sensor.yaw));
}

TEST(BlindLeadLimit, HoldsTheBackLeadingMotionToWhatTheBackSonarCanStopFor) {
  const SensorLayout layout = pepper_sensor_layout();
  const Footprint fp;
  const double range = 0.45;
  const double room = beyond_shell(layout, fp, range) - kStop;
  ASSERT_GT(room, 0.05);
  ASSERT_LT(room + kStop, zone(0.3));  // 0.3 m/s backward needs more than the echo leaves
  Twist2 u{-0.3, 0.04, 0.2};
  const BlindLeadResult r = blind_lead_limited(u, layout, echoes(range), fp, kT, kStop, kAccel);
  EXPECT_TRUE(r.limited);
  EXPECT_FALSE(r.blocked);
  EXPECT_LT(u.vx, -0.02);
  EXPECT_NEAR(zone(-u.vx), room + kStop, 1e-6);  // the speed whose zone fits (a float echo)
  EXPECT_NEAR(u.vy, 0.04, 1e-12);  // across the sonar's axis: the blend's
  EXPECT_EQ(u.omega, 0.2);  // and the turn
}

TEST(BlindLeadLimit, StopsTheBackLeadingMotionWhenTheEchoIsWithinTheStopDistance) {
  const SensorLayout layout = pepper_sensor_layout();
  const Footprint fp;
  const double range = layout.sonars[kBack].range_min_m;  // too close reads as the minimum
  ASSERT_LT(beyond_shell(layout, fp, range), kStop);
  Twist2 u{-0.05, -0.03, 0.0};
  const BlindLeadResult r = blind_lead_limited(u, layout, echoes(range), fp, kT, kStop, kAccel);
  EXPECT_TRUE(r.limited);
  EXPECT_TRUE(r.blocked);
  EXPECT_NEAR(u.vx, 0.0, 1e-12);
  EXPECT_NEAR(u.vy, -0.03, 1e-12);
}

TEST(BlindLeadLimit, LeavesFreeWaysAndOtherDirectionsAlone) {
  const SensorLayout layout = pepper_sensor_layout();
  const Footprint fp;
  const double inf = std::numeric_limits<double>::infinity();
  Twist2 back_free{-0.35, 0.0, 0.0};  // no echo: free to the sonar's range (2.5 m)
  EXPECT_FALSE(blind_lead_limited(back_free, layout, echoes(inf), fp, kT, kStop, kAccel).limited);
  EXPECT_EQ(back_free.vx, -0.35);
  Twist2 forward{0.35, 0.0, 0.0};  // the front laser sees that way
  EXPECT_FALSE(blind_lead_limited(forward, layout, echoes(0.15), fp, kT, kStop, kAccel).limited);
  EXPECT_EQ(forward.vx, 0.35);
  Twist2 off{-0.3, 0.0, 0.0};  // T = 0 switches it off
  EXPECT_FALSE(blind_lead_limited(off, layout, echoes(0.15), fp, 0.0, kStop, kAccel).limited);
  EXPECT_EQ(off.vx, -0.3);
}

TEST(BlindLeadLimit, ASonarNeverHeardFromLeavesNoRoom) {
  const SensorLayout layout = pepper_sensor_layout();
  const Footprint fp;
  Twist2 u{-0.2, 0.0, 0.0};
  const BlindLeadResult r = blind_lead_limited(u, layout, SensorFrame{}, fp, kT, kStop, kAccel);
  EXPECT_TRUE(r.blocked);
  EXPECT_NEAR(u.vx, 0.0, 1e-12);
}

}  // namespace
}  // namespace walkmate
