// Reversed driving where no laser sees (issue 22, class 1), in the full simulator: the person
// pushes the front shoulders, the base's back leads, and a box not in the robot's map stands on
// the route behind it (maps/scenarios/care_home_front_shoulders_box_behind.yaml). Only the back
// sonar sees it. With the blind-lead limit the base stops short of the box and says why
// (blind_way_blocked); without it (blind_lead_reaction_s = 0) it crept into the box, until the
// leave-only guard (inside the stop distance no motion that brings the shell nearer) came as a
// second line: now it stops without saying why.
#include <gtest/gtest.h>

#include <iostream>

#include "reliability/run_helpers.hpp"

using namespace walkmate;
using namespace walkmate::reliability;

namespace {
// The benchmark's "blend" controller for a front-shoulder walk (src/bench/controllers.cpp), with
// the blind-lead limit's reaction time set.
bench::ControllerFactory reversed_blend(double blind_lead_reaction_s) {
  return [blind_lead_reaction_s](const bench::ControllerSetup& s) -> std::unique_ptr<Controller> {
    SharedControllerConfig c;
    c.mode = ControlMode::assisted;
    c.planner.limits.max_speed = s.scenario.limits.max_speed;
    c.planner.limits.max_accel = s.scenario.limits.max_accel;
    c.planner.control.blind_lead_reaction_s = blind_lead_reaction_s;
    c.intent.supervision.start_locked = false;
    c.patient.contact = ContactPoint::front_shoulders;
    c.patient.reversed = true;
    c.layout = s.layout;
    c.inline_planning = true;
    c.planning.seed = static_cast<unsigned long>(s.scenario.seed) + 1;
    c.planning.time_budget = 0.1;
    auto controller = std::make_unique<SharedController>();
    controller->configure(c, std::make_shared<const OccupancyGrid>(s.prior_map));
    return controller;
  };
}

int steps_with(const ProbedRun& r, Status s) {
  int n = 0;
  for (const sim::StepRecord& st : r.log.steps) n += st.status == s;
  return n;
}
}  // namespace

TEST(BlindLead, ReversedWalkStopsShortOfABoxOnlyTheBackSonarSees) {
  const Scenario s = suite_scenario("care_home_front_shoulders_box_behind");
  ASSERT_EQ(s.user.contact, ContactPoint::front_shoulders);
  const ProbedRun with = run_probed(s);  // the benchmark's blend, the default configuration
  const ProbedRun without = run_probed(s, "", {}, reversed_blend(0.0));
  std::cout << "box behind a reversed walk: with the blind-lead limit " << with.log.collisions
            << " collisions, min clearance " << with.metrics.min_clearance_m << " m, "
            << steps_with(with, Status::blind_way_blocked) << " steps blind_way_blocked; without it "
            << without.log.collisions << " collisions, min clearance " << without.metrics.min_clearance_m << " m\n";
  EXPECT_EQ(with.log.collisions, 0);
  EXPECT_GT(with.metrics.min_clearance_m, 0.0);
  EXPECT_GT(steps_with(with, Status::blind_way_blocked), 0) << "the therapist must be told why the robot stands";
  EXPECT_LE(with.metrics.max_speed_mps, s.limits.max_speed + 1e-9);
  // Without the limit the leave-only guard still keeps the base off the box, but the therapist
  // is not told why it stands: the limit is what says so.
  EXPECT_EQ(without.log.collisions, 0) << "the leave-only guard is the second line";
  EXPECT_EQ(steps_with(without, Status::blind_way_blocked), 0);
  // The same configuration through the test's factory, to show it is the limit that differs.
  const ProbedRun same = run_probed(s, "", {}, reversed_blend(ControlLoopConfig{}.blind_lead_reaction_s));
  EXPECT_EQ(same.log.collisions, 0);
}
