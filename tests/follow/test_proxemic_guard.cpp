// The proxemic guard (issue 22, class 4): people do not give way to the robot, so the robot
// moves out of theirs. Each case is a meeting the follow law alone walks into.
#include <gtest/gtest.h>

#include "walkmate/follow/proxemic_guard.hpp"

namespace walkmate {
namespace {

ProxemicGuard make_guard(double horizon_s = 3.0) {
  ProxemicGuard g;
  g.configure(ProxemicGuardSettings{0.5, 0.1, horizon_s, 0.35});
  return g;
}

// Footprint reach of Pepper's shell toward a person, about its circumscribed radius.
constexpr double kReach = 0.25;

TEST(ProxemicGuard, NobodyNearKeepsTheWantedVelocity) {
  const ProxemicGuard g = make_guard();
  // The followed person walks beside the robot at the band's middle, at the same pace.
  const GuardedPerson beside{{0.0, -1.35}, {0.22, 0.0}, kReach};
  Vec2 out;
  EXPECT_EQ(g.guard({0.0, 0.0}, {0.22, 0.0}, {0.22, 0.0}, &beside, 1, KeepOff{}, out), ProxemicVerdict::clear);
  EXPECT_NEAR(out.x, 0.22, 1e-9);
  EXPECT_NEAR(out.y, 0.0, 1e-9);
}

TEST(ProxemicGuard, APersonWhoTurnsBackMakesTheStandingRobotBackOff) {
  const ProxemicGuard g = make_guard();
  // 0.9 m from the footprint, walking straight at the robot, which stands still.
  const GuardedPerson coming{{1.15, 0.0}, {-0.25, 0.0}, kReach};
  Vec2 out;
  const ProxemicVerdict v = g.guard({0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}, &coming, 1, KeepOff{}, out);
  EXPECT_EQ(v, ProxemicVerdict::giving_way);
  EXPECT_LT(out.x, -0.05) << "away from the person";
  EXPECT_LE(norm(out), 0.35 + 1e-9);
}

TEST(ProxemicGuard, APasserByStraightAtTheRobotIsAvoidedSideways) {
  const ProxemicGuard g = make_guard();
  // A passer-by 2 m ahead, coming at 1 m/s slightly to the robot's right; the robot walks at
  // 0.25 m/s toward them: the way out is to the left, not through them.
  const GuardedPerson passer{{2.0, -0.1}, {-1.0, 0.0}, kReach};
  Vec2 out;
  const ProxemicVerdict v = g.guard({0.0, 0.0}, {0.25, 0.0}, {0.25, 0.0}, &passer, 1, KeepOff{}, out);
  EXPECT_NE(v, ProxemicVerdict::clear);
  EXPECT_GT(out.y, 0.1) << "to the side away from the passer-by's line";
  EXPECT_LT(out.x, 0.25);
}

TEST(ProxemicGuard, InsideTheMinimumTheRobotMovesOutAtOnce) {
  const ProxemicGuard g = make_guard();
  // 0.35 m from the footprint, still stepping closer: out again, straight away from them.
  const GuardedPerson close{{0.0, 0.6}, {0.0, -0.15}, kReach};
  Vec2 out;
  EXPECT_NE(g.guard({0.0, 0.0}, {0.0, 0.0}, {0.1, 0.1}, &close, 1, KeepOff{}, out), ProxemicVerdict::clear);
  EXPECT_LT(out.y, -0.1);
}

TEST(ProxemicGuard, SomeoneStandingOrWalkingPastIsTheBlendsObstacle) {
  const ProxemicGuard g = make_guard();
  // Standing 0.4 m from the footprint, and walking past 0.45 m to the side.
  const GuardedPerson people[2] = {{{0.65, 0.0}, {0.0, 0.0}, kReach}, {{0.0, 0.7}, {-1.0, 0.0}, kReach}};
  Vec2 out;
  EXPECT_EQ(g.guard({0.0, 0.0}, {0.0, 0.0}, {0.0, -0.1}, people, 2, KeepOff{}, out), ProxemicVerdict::clear);
  EXPECT_NEAR(out.y, -0.1, 1e-9);
}

TEST(ProxemicGuard, GivingWayDoesNotRunIntoTheWall) {
  const ProxemicGuard g = make_guard();
  // A person walks at the robot from the front; a wall behind it allows no motion toward it:
  // the robot slides sideways instead of backing into the wall.
  const GuardedPerson coming{{1.0, 0.05}, {-0.3, 0.0}, kReach};
  const KeepOff wall{{-1.0, 0.0}, 0.0};
  Vec2 out;
  const ProxemicVerdict v = g.guard({0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}, &coming, 1, wall, out);
  EXPECT_NE(v, ProxemicVerdict::clear);
  EXPECT_GE(out.x, -1e-9) << "not toward the wall";
  EXPECT_GT(std::fabs(out.y), 0.1) << "sideways, out of the person's way";
}

TEST(ProxemicGuard, CorneredBetweenTwoPeopleItSaysSo) {
  const ProxemicGuard g = make_guard();
  // Two people closing in from both sides at once, too fast to leave between them in time.
  const GuardedPerson people[2] = {{{0.0, 0.75}, {0.0, -0.6}, kReach}, {{0.0, -0.75}, {0.0, 0.6}, kReach}};
  const KeepOff ahead_wall{{1.0, 0.0}, 0.0};
  Vec2 out;
  EXPECT_EQ(g.guard({0.0, 0.0}, {0.0, 0.0}, {0.2, 0.0}, people, 2, ahead_wall, out), ProxemicVerdict::cornered);
  EXPECT_LE(out.x, 1e-9) << "the wall still holds";
  EXPECT_TRUE(is_finite(out));
}

}  // namespace
}  // namespace walkmate
