#include <gtest/gtest.h>

#include <cmath>

#include "planning/corridor_builder.hpp"
#include "planning_fixtures.hpp"
#include "walkmate/planning/corridor.hpp"

namespace walkmate {

namespace {

// A straight corridor along +x from (0, 0) to (length, 0) on an open grid.
Corridor straight_corridor(double length, const DistanceField& field) {
  PlanningConfig cfg;
  Corridor c;
  planning_detail::build_corridor({{0.0, 0.0, 0.0}, {length, 0.0, 0.0}}, field, circumscribed_radius(cfg.footprint), cfg, c);
  return c;
}

}  // namespace

class CorridorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    OccupancyGrid grid(400, 200, 0.05, {-5.0, -5.0, 0.0}, Cell::free);  // 20 x 10 m, all free
    field.build(grid);
  }
  DistanceField field;
};

TEST_F(CorridorTest, BuildsResampledTubeWithTolerance) {
  const Corridor c = straight_corridor(8.0, field);
  ASSERT_GT(c.size, 10u);
  EXPECT_NEAR(c.length, 8.0, 1e-9);
  for (std::size_t i = 1; i < c.size; ++i) EXPECT_LE(c.points[i].s - c.points[i - 1].s, PlanningConfig{}.corridor_spacing + 1e-9);
  // The corridor runs at y = 0, 5 m from the grid's edge (outside is an obstacle).
  EXPECT_NEAR(c.points[0].free_radius, 5.0, 0.06);
  EXPECT_NEAR(c.points[0].lateral_tolerance, c.points[0].free_radius - 0.257 - 0.10, 0.01);
}

TEST_F(CorridorTest, SuggestFollowsThePathAtThePersonsPace) {
  const Corridor c = straight_corridor(8.0, field);
  // On the path, facing along it: straight ahead at the pace.
  Twist2 u = suggest(c, {1.0, 0.0, 0.0}, 0.3);
  EXPECT_NEAR(u.vx, 0.3, 1e-6);
  EXPECT_NEAR(u.vy, 0.0, 1e-6);
  EXPECT_NEAR(u.omega, 0.0, 1e-6);
  // Drifted 0.4 m to the left: the suggestion pulls back to the right (base frame -y).
  u = suggest(c, {2.0, 0.4, 0.0}, 0.3);
  EXPECT_GT(u.vx, 0.0);
  EXPECT_LT(u.vy, 0.0);
  EXPECT_NEAR(u.speed(), 0.3, 1e-6);
  // Turned 90 degrees left: the motion is expressed in the base frame (path is to the base's
  // right) and the yaw rate turns back, limited.
  u = suggest(c, {2.0, 0.0, kPi / 2}, 0.3);
  EXPECT_NEAR(u.vx, 0.0, 1e-6);
  EXPECT_NEAR(u.vy, -0.3, 1e-6);
  EXPECT_NEAR(u.omega, -PlanningConfig{}.max_yaw_rate, 1e-9);
  // Slows down over the last metre and stops at the end.
  EXPECT_LT(suggest(c, {7.5, 0.0, 0.0}, 0.3).vx, 0.3 * 0.6);
  EXPECT_NEAR(suggest(c, {8.0, 0.0, 0.0}, 0.3).speed(), 0.0, 1e-9);
  // No pace, empty corridor, non-finite input: no motion.
  EXPECT_TRUE(suggest(c, {1.0, 0.0, 0.0}, 0.0).is_zero());
  EXPECT_TRUE(suggest(Corridor{}, {1.0, 0.0, 0.0}, 0.3).is_zero());
  EXPECT_TRUE(suggest(c, {std::nan(""), 0.0, 0.0}, 0.3).is_zero());
}

TEST_F(CorridorTest, ACorridorBackAgainstThePushDoesNotLeadIt) {
  // The person pushes the base forward (+x) at (1.5, 0). A detour planned back past the base
  // (along -x, e.g. round a person who stepped into the way) has its carrot behind the base: its
  // suggestion points back and turns the base round at the full yaw rate.
  PlanningConfig cfg;
  Corridor back;
  planning_detail::build_corridor({{2.0, 0.0, kPi}, {-3.0, 0.0, kPi}}, field, circumscribed_radius(cfg.footprint), cfg, back);
  const Pose2 base{1.5, 0.0, 0.0};
  const Twist2 push{0.3, 0.0, 0.0};
  const Twist2 u_back = suggest(back, base, 0.3);
  EXPECT_LT(u_back.vx, -0.29);
  EXPECT_NEAR(std::fabs(u_back.omega), cfg.max_yaw_rate, 1e-9);
  EXPECT_FALSE(leads_along(u_back, push));
  // The same corridor leads a push that goes its way, and a corridor ahead leads the forward push.
  EXPECT_TRUE(leads_along(u_back, Twist2{-0.2, 0.05, 0.0}));
  const Twist2 u_ahead = suggest(straight_corridor(8.0, field), base, 0.3);
  EXPECT_TRUE(leads_along(u_ahead, push));
  // A corridor that bends off to the side (90 deg from the push) still leads it: only one back
  // against it does not.
  EXPECT_TRUE(leads_along(Twist2{0.0, 0.3, 0.0}, push));
  EXPECT_FALSE(leads_along(Twist2{-0.01, 0.3, 0.0}, push));
}

TEST_F(CorridorTest, ProjectionGivesSignedLateralOffset) {
  const Corridor c = straight_corridor(8.0, field);
  CorridorProjection pr;
  ASSERT_TRUE(project(c, {3.0, -0.5}, pr));
  EXPECT_NEAR(pr.s, 3.0, 1e-9);
  EXPECT_NEAR(pr.lateral, -0.5, 1e-9);
  EXPECT_FALSE(project(Corridor{}, {3.0, 0.0}, pr));
  // A map change far from the tube does not touch it; one across it does.
  EXPECT_FALSE(planning_detail::box_touches_corridor(c, {20.0, 0.0}, {21.0, 1.0}, 0.257));
  EXPECT_TRUE(planning_detail::box_touches_corridor(c, {3.9, -0.1}, {4.1, 0.1}, 0.257));
}

}  // namespace walkmate
