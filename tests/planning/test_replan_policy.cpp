// The corridor planner's replan policy (replan_policy.hpp), without the thread: each rule on
// its own, and that the expensive validity check is asked only when a change reaches the corridor.
#include <gtest/gtest.h>

#include "planning/replan_policy.hpp"

namespace walkmate {
namespace {

// A corridor that serves: the base on it, far from its end, pushed along it, nothing changed.
ReplanFacts serving(bool route_mode) {
  ReplanFacts f;
  f.route_mode = route_mode;
  f.has_corridor = true;
  f.projected = true;
  f.lateral_m = 0.1;
  f.left_m = 5.0;
  f.push_mps = 0.3;
  return f;
}

struct CountingCheck {
  bool valid = true;
  int asked = 0;
  bool operator()() {
    ++asked;
    return valid;
  }
};

ReplanDecision decide(const ReplanFacts& f, CountingCheck& check) { return decide_replan(f, PlanningConfig{}, check); }

TEST(ReplanPolicy, AServingCorridorIsKeptWithoutCheckingIt) {
  for (bool route : {false, true}) {
    CountingCheck check;
    EXPECT_EQ(decide(serving(route), check).action, ReplanAction::keep);
    EXPECT_EQ(check.asked, 0);
  }
}

TEST(ReplanPolicy, NoCorridorOrANewRouteIsPlannedWithoutCheckingTheOldOne) {
  CountingCheck check;
  ReplanFacts f = serving(true);
  f.has_corridor = false;
  EXPECT_EQ(decide(f, check).action, ReplanAction::plan);
  f = serving(true);
  f.route_changed = true;
  f.map_touches = true;
  EXPECT_EQ(decide(f, check).action, ReplanAction::plan);
  EXPECT_EQ(check.asked, 0);
}

TEST(ReplanPolicy, AMapChangeAcrossTheCorridorReplansAndSaysWhetherItBecameInvalid) {
  CountingCheck check;
  check.valid = false;
  ReplanFacts f = serving(true);
  f.map_changed = f.map_touches = true;
  const ReplanDecision d = decide(f, check);
  EXPECT_EQ(d.action, ReplanAction::plan);
  EXPECT_TRUE(d.invalid);
  EXPECT_FALSE(d.live_only);
  EXPECT_EQ(check.asked, 1);
}

TEST(ReplanPolicy, StrayingOrNearingTheEndShortOfTheFinalGoalReplans) {
  const PlanningConfig c;
  CountingCheck check;
  ReplanFacts f = serving(true);
  f.lateral_m = -(c.max_deviation + 0.01);
  EXPECT_EQ(decide(f, check).action, ReplanAction::plan);
  f = serving(true);
  f.left_m = c.replan_before_end - 0.01;
  EXPECT_EQ(decide(f, check).action, ReplanAction::plan);
  f.at_final_goal = true;  // the end is the goal, reached: nothing beyond it to plan
  EXPECT_EQ(decide(f, check).action, ReplanAction::keep);
}

TEST(ReplanPolicy, APushTurnedAwayReplansInPushModeOnly) {
  const PlanningConfig c;
  CountingCheck check;
  ReplanFacts f = serving(false);
  f.push_turn_rad = c.intent_turn_threshold + 0.05;
  const ReplanDecision d = decide(f, check);
  EXPECT_EQ(d.action, ReplanAction::plan);
  EXPECT_TRUE(d.intent_turned);
  f.route_mode = true;  // along a route the route leads, not the push's direction
  EXPECT_EQ(decide(f, check).action, ReplanAction::keep);
}

TEST(ReplanPolicy, LiveChangesReplaceAValidCorridorOnlyAsLiveOnly) {
  CountingCheck check;
  ReplanFacts f = serving(true);
  f.live_touches = true;
  ReplanDecision d = decide(f, check);
  EXPECT_EQ(d.action, ReplanAction::plan);
  EXPECT_TRUE(d.live_only);
  EXPECT_FALSE(d.invalid);
  check.valid = false;
  d = decide(f, check);
  EXPECT_TRUE(d.invalid);
  EXPECT_FALSE(d.live_only);
  EXPECT_EQ(check.asked, 2);
}

TEST(ReplanPolicy, AfterAFailureItWaitsUnlessSomethingChanged) {
  CountingCheck check;
  ReplanFacts f = serving(true);
  f.has_corridor = f.projected = false;
  f.failed_recently = true;
  EXPECT_EQ(decide(f, check).action, ReplanAction::keep);
  f.live_touches = true;
  EXPECT_EQ(decide(f, check).action, ReplanAction::plan);
}

TEST(ReplanPolicy, NobodyPushingWithdrawsAnInvalidatedCorridorAndPlansNothing) {
  CountingCheck check;
  check.valid = false;
  ReplanFacts f = serving(false);
  f.push_mps = 0.0;
  f.map_changed = f.map_touches = true;
  EXPECT_EQ(decide(f, check).action, ReplanAction::withdraw);
  check.valid = true;
  EXPECT_EQ(decide(f, check).action, ReplanAction::keep);
}

}  // namespace
}  // namespace walkmate
