// Pepper's footprint polygon against docs/pepper-platform.md 1.2, and the configuration checks.
#include <gtest/gtest.h>

#include <algorithm>

#include "walkmate/clearance/footprint.hpp"
#include "walkmate/clearance/footprint_clearance.hpp"
#include "walkmate/clearance/local_clearance_map.hpp"
#include "walkmate/core/error.hpp"

namespace walkmate {
namespace {

Vec2 dir(double deg) { return {std::cos(deg * kPi / 180.0), std::sin(deg * kPi / 180.0)}; }

TEST(Footprint, DefaultMatchesThePepperShell) {
  const Footprint fp;
  ASSERT_TRUE(check(fp.config()).empty());
  double x0 = 1, x1 = -1, y0 = 1, y1 = -1;
  for (const Vec2 v : fp.vertices()) {
    x0 = std::min(x0, v.x);
    x1 = std::max(x1, v.x);
    y0 = std::min(y0, v.y);
    y1 = std::max(y1, v.y);
  }
  EXPECT_DOUBLE_EQ(x0, -0.250);
  EXPECT_DOUBLE_EQ(x1, 0.180);
  EXPECT_DOUBLE_EQ(y0, -0.237);
  EXPECT_DOUBLE_EQ(y1, 0.237);
  // Support distances of the rounded triangle: corners at +-60 deg (~0.26) and 180 deg (0.25),
  // flatter faces at 0 deg (0.18) and +-120..135 deg (~0.20).
  EXPECT_NEAR(fp.support(dir(60)), 0.26, 0.01);
  EXPECT_NEAR(fp.support(dir(-60)), 0.26, 0.01);
  EXPECT_NEAR(fp.support(dir(180)), 0.25, 1e-12);
  EXPECT_NEAR(fp.support(dir(0)), 0.18, 1e-12);
  EXPECT_NEAR(fp.support(dir(120)), 0.20, 0.01);
  EXPECT_NEAR(fp.support(dir(-135)), 0.20, 0.02);
  EXPECT_NEAR(fp.area(), 0.153, 0.005);
  EXPECT_DOUBLE_EQ(fp.z_min(), 0.027);
  EXPECT_DOUBLE_EQ(fp.z_max(), 0.385);
  EXPECT_GE(fp.size(), 8);
  EXPECT_LE(fp.size(), 12);
  EXPECT_NEAR(fp.circumscribed_radius(), 0.2572, 1e-3);
  // The wheels (docs/pepper-platform.md 1.2) are inside the shell.
  EXPECT_TRUE(fp.contains({0.09, 0.155}));
  EXPECT_TRUE(fp.contains({0.09, -0.155}));
  EXPECT_TRUE(fp.contains({-0.17, 0.0}));
  EXPECT_FALSE(fp.contains({0.19, 0.0}));
}

TEST(Footprint, InflationMovesEveryEdgeOutByTheMargin) {
  FootprintConfig c;
  c.inflation_m = 0.05;
  const Footprint plain, inflated(c);
  for (int deg = 0; deg < 360; deg += 3) {
    // Mitred offset: at least the margin in every direction, a little more at the vertices.
    EXPECT_GE(inflated.support(dir(deg)), plain.support(dir(deg)) + 0.05 - 1e-12) << deg;
    EXPECT_LE(inflated.support(dir(deg)), plain.support(dir(deg)) + 0.05 * 1.1) << deg;
  }
}

TEST(Footprint, CheckRejectsUnusablePolygons) {
  FootprintConfig c;
  c.vertices = {{0.1, 0.0}, {0.0, 0.1}};
  EXPECT_NE(check(c).find("footprint.vertices.size"), std::string::npos);
  c.vertices = {{0.2, -0.2}, {0.2, 0.2}, {0.0, 0.0}, {-0.2, 0.2}, {-0.2, -0.2}};  // not convex
  EXPECT_NE(check(c).find("convex"), std::string::npos);
  c.vertices = {{0.2, -0.2}, {-0.2, -0.2}, {-0.2, 0.2}, {0.2, 0.2}};  // clockwise
  EXPECT_FALSE(check(c).empty());
  c.vertices = {{0.3, 0.1}, {0.5, 0.1}, {0.5, 0.3}, {0.3, 0.3}};  // origin outside
  EXPECT_NE(check(c).find("origin"), std::string::npos);
  c = FootprintConfig{};
  c.z_max_m = 0.01;
  EXPECT_NE(check(c).find("footprint.z_max"), std::string::npos);
  c = FootprintConfig{};
  c.inflation_m = -0.1;
  EXPECT_NE(check(c).find("footprint.inflation"), std::string::npos);
  EXPECT_THROW(Footprint{c}, InputError);
}

TEST(ClearanceConfigs, DefaultsAreValidAndBadValuesNamed) {
  EXPECT_TRUE(check(ClearanceConfig{}).empty());
  ClearanceConfig c;
  c.field_max_distance_m = 1.0;  // below the query range
  EXPECT_NE(check(c).find("clearance.field_max_distance"), std::string::npos);
  EXPECT_TRUE(check(LocalClearanceConfig{}).empty());
  LocalClearanceConfig l;
  l.hit_lifetime_s = 0.0;
  EXPECT_NE(check(l).find("local_clearance.hit_lifetime"), std::string::npos);
  l = LocalClearanceConfig{};
  l.resolution_m = 0.001;
  EXPECT_NE(check(l).find("local_clearance.resolution"), std::string::npos);
}

}  // namespace
}  // namespace walkmate
