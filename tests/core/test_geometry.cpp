#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "walkmate/core/geometry.hpp"
#include "walkmate/core/limits.hpp"
#include "walkmate/core/stamped.hpp"

using namespace walkmate;

TEST(Geometry, WrapAngleStaysInHalfOpenInterval) {
  EXPECT_NEAR(wrap_angle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(0.5), 0.5, 1e-15);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-100, 100);
  for (int i = 0; i < 1000; ++i) {
    const double a = u(rng), w = wrap_angle(a);
    EXPECT_GT(w, -kPi);
    EXPECT_LE(w, kPi);
    EXPECT_NEAR(std::sin(w), std::sin(a), 1e-9);
    EXPECT_NEAR(std::cos(w), std::cos(a), 1e-9);
  }
}

TEST(Geometry, PoseComposeAndInverse) {
  const Pose2 map_T_base{2.0, -1.0, kPi / 2};
  // A point 1 m ahead of the base (x forward) is 1 m along +y in the map when yaw = 90 deg.
  const Vec2 p = map_T_base.transform({1.0, 0.0});
  EXPECT_NEAR(p.x, 2.0, 1e-12);
  EXPECT_NEAR(p.y, 0.0, 1e-12);
  const Vec2 back = map_T_base.inverse_transform(p);
  EXPECT_NEAR(back.x, 1.0, 1e-12);
  EXPECT_NEAR(back.y, 0.0, 1e-12);
  const Pose2 identity = map_T_base * map_T_base.inverse();
  EXPECT_NEAR(identity.x, 0.0, 1e-12);
  EXPECT_NEAR(identity.y, 0.0, 1e-12);
  EXPECT_NEAR(identity.yaw, 0.0, 1e-12);
}

TEST(Geometry, IntegrateConstantTwistIsExact) {
  // Driving forward at 0.3 m/s while turning at 0.3 rad/s traces a circle of radius 1 m.
  const Twist2 v{0.3, 0.0, 0.3};
  Pose2 q = integrate(Pose2{0, 0, 0}, v, kPi / 0.3);  // half a turn in one step
  EXPECT_NEAR(q.x, 0.0, 1e-9);
  EXPECT_NEAR(q.y, 2.0, 1e-9);
  EXPECT_NEAR(std::fabs(q.yaw), kPi, 1e-9);
  // Many small steps agree with one big step.
  Pose2 r{0, 0, 0};
  for (int i = 0; i < 1000; ++i) r = integrate(r, v, kPi / 0.3 / 1000);
  EXPECT_NEAR(r.x, q.x, 1e-9);
  EXPECT_NEAR(r.y, q.y, 1e-9);
  // Pure lateral motion moves along +y in the base frame.
  const Pose2 s = integrate(Pose2{0, 0, 0}, Twist2{0.0, 0.2, 0.0}, 1.0);
  EXPECT_NEAR(s.y, 0.2, 1e-12);
}

TEST(Geometry, VectorHelpers) {
  EXPECT_DOUBLE_EQ(norm(Vec2{3, 4}), 5.0);
  EXPECT_DOUBLE_EQ(dot(Vec2{1, 2}, Vec2{3, 4}), 11.0);
  EXPECT_DOUBLE_EQ(cross(Vec2{1, 0}, Vec2{0, 1}), 1.0);
  EXPECT_EQ(normalized(Vec2{0, 0}), Vec2{});
  EXPECT_NEAR(norm(normalized(Vec2{1e-3, 2e-3})), 1.0, 1e-12);
  EXPECT_FALSE(is_finite(Vec2{std::nan(""), 0}));
  EXPECT_FALSE(is_finite(Twist2{0, INFINITY, 0}));
}

TEST(Stamped, FreshnessRules) {
  Stamped<int> never;
  EXPECT_FALSE(never.received());
  EXPECT_FALSE(never.fresh(10.0, 1.0));
  const Stamped<int> s = stamped(9.5, 3);
  EXPECT_TRUE(s.fresh(10.0, 1.0));
  EXPECT_FALSE(s.fresh(10.6, 1.0));      // too old
  EXPECT_FALSE(s.fresh(9.0, 1.0));       // from the future
  EXPECT_NEAR(s.age(10.0), 0.5, 1e-12);
  const Stamped<int> inf = stamped(INFINITY, 1);
  EXPECT_FALSE(inf.fresh(10.0, 1.0));
}

TEST(Limits, DefaultsAreTheTrialsAndBadValuesAreNamed) {
  const MotionLimits l;
  EXPECT_DOUBLE_EQ(l.max_speed, 0.35);
  EXPECT_DOUBLE_EQ(l.max_accel, 0.3);
  EXPECT_TRUE(check(l).empty());
  MotionLimits bad = l;
  bad.max_speed = 0.9;  // over Pepper's marketing maximum
  EXPECT_NE(check(bad).find("limits.max_speed"), std::string::npos);
  bad = l;
  bad.max_accel = std::nan("");
  EXPECT_NE(check(bad).find("limits.max_accel"), std::string::npos);
}
