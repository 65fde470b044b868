#include <gtest/gtest.h>

#include "walkmate/planning/planning_config.hpp"

namespace walkmate {

TEST(PlanningConfig, DefaultsAreValidAndMatchPepper) {
  const PlanningConfig c;
  EXPECT_EQ(check(c), "");
  // Pepper's shell: corners at about 0.26 m, flat front at 0.18 m (docs/pepper-platform.md 1.2).
  EXPECT_NEAR(circumscribed_radius(c.footprint), 0.257, 0.01);
  EXPECT_GT(inscribed_radius(c.footprint), 0.15);
  EXPECT_LT(inscribed_radius(c.footprint), 0.19);
}

TEST(PlanningConfig, CheckNamesTheKeyAndValue) {
  PlanningConfig c;
  c.time_budget = -1.0;
  EXPECT_NE(check(c).find("planning.time_budget = -1"), std::string::npos) << check(c);
  c = PlanningConfig{};
  c.footprint = {{0.2, 0.0}, {0.0, 0.2}, {0.0, -0.2}};  // clockwise
  EXPECT_NE(check(c).find("planning.footprint"), std::string::npos);
  c = PlanningConfig{};
  c.footprint = {{1.0, 1.0}, {2.0, 1.0}, {2.0, 2.0}, {1.0, 2.0}};  // origin outside
  EXPECT_NE(check(c).find("must contain the base origin"), std::string::npos);
  c = PlanningConfig{};
  c.route_points_ahead = 0;
  EXPECT_NE(check(c).find("planning.route_points_ahead = 0"), std::string::npos);
  c = PlanningConfig{};
  c.travel_yaw_offset = 1.0;  // only forward (0) or reversed (pi) driving
  EXPECT_NE(check(c).find("planning.travel_yaw_offset = 1"), std::string::npos) << check(c);
  c.travel_yaw_offset = kPi;
  EXPECT_EQ(check(c), "");
}

}  // namespace walkmate
