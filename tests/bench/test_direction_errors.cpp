// The two direction errors of results.json measure different things (issue 22, class 7): the
// push direction error is the estimator's own (estimated against true push, base frame); the
// intent direction error is the whole chain against where the person wants to go, so a correct
// estimate mapped to a turn (east/west by rotation) shows the heading error until the turn is done.
#include <gtest/gtest.h>

#include "walkmate/bench/metrics.hpp"

using namespace walkmate;
using namespace walkmate::bench;

namespace {

// The robot faces +x; the person pushes sideways (+y, base frame) because they want to go +y.
sim::StepRecord sideways_push(double t, Vec2 estimate, Twist2 intent) {
  sim::StepRecord r;
  r.t = t;
  r.pose = Pose2{0.0, 0.0, 0.0};
  r.wanted_velocity = {0.0, 0.3};
  r.push_force = {0.0, 12.0};
  r.push_estimate = estimate;
  r.intent = intent;
  return r;
}

RunMetrics metrics_of(const std::vector<sim::StepRecord>& steps) {
  Scenario s;
  s.mode = ControlMode::assisted;
  sim::RunLog log;
  log.steps = steps;
  return compute_metrics(s, log, sim::SimConfig{});
}

}  // namespace

TEST(DirectionErrors, ACorrectEstimateMappedToATurnHasNoPushErrorButAnIntentError) {
  // Rotation mapping: the sideways push becomes a turn toward +y with the linear part along the
  // base (+x), 90 degrees from the wish while the base has not turned yet.
  const RunMetrics m = metrics_of({sideways_push(0.0, {0.0, 11.0}, Twist2{0.1, 0.0, 0.5}),
                                   sideways_push(0.02, {0.0, 11.5}, Twist2{0.1, 0.0, 0.5})});
  EXPECT_NEAR(m.push_direction_error_deg, 0.0, 1e-9);
  EXPECT_NEAR(m.intent_direction_error_deg, 90.0, 1e-6);
}

TEST(DirectionErrors, AWrongEstimateShowsInThePushError) {
  // The estimate points 45 degrees off the true push.
  const RunMetrics m = metrics_of({sideways_push(0.0, {8.0, 8.0}, Twist2{0.0, 0.2, 0.0})});
  EXPECT_NEAR(m.push_direction_error_deg, 45.0, 1e-6);
}

TEST(DirectionErrors, CyclesWithoutAnActedOnPushAreLeftOut) {
  // No intent (below the threshold): the estimate's direction was not used.
  const RunMetrics m = metrics_of({sideways_push(0.0, {8.0, 8.0}, Twist2{}),
                                   sideways_push(0.02, {0.0, 11.0}, Twist2{0.0, 0.2, 0.0})});
  EXPECT_NEAR(m.push_direction_error_deg, 0.0, 1e-9);
}
