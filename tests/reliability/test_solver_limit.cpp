// The blend solver hits its limit: SLSQP with a budget of one objective evaluation
// (BlendConfig{solver = slsqp, max_evaluations = 1}) cannot converge, so every cycle that asks
// it (where the exact answer breaks the rotation-aware rule) ends in the exact projection fallback. Through the full simulator on the care home's chair
// scenario the shared controller must still keep every limit and never touch anything.
#include <gtest/gtest.h>

#include <iostream>

#include "reliability/run_helpers.hpp"

using namespace walkmate;
using namespace walkmate::reliability;

namespace {
// The benchmark's "blend" controller (src/bench/controllers.cpp), with the solver limited.
std::unique_ptr<Controller> slsqp_one_evaluation(const bench::ControllerSetup& s) {
  SharedControllerConfig c;
  c.mode = ControlMode::assisted;
  c.planner.limits.max_speed = s.scenario.limits.max_speed;
  c.planner.limits.max_accel = s.scenario.limits.max_accel;
  c.intent.supervision.start_locked = false;
  c.layout = s.layout;
  c.blend.solver = BlendSolver::slsqp;
  c.blend.max_evaluations = 1;
  // Planned inline and seeded, as the benchmark's blend row: whether the rotation-aware rule
  // binds (and SLSQP is asked) depends on the path, which must not depend on the machine's load.
  c.inline_planning = true;
  c.planning.seed = static_cast<unsigned long>(s.scenario.seed) + 1;
  auto controller = std::make_unique<SharedController>();
  controller->configure(c, std::make_shared<const OccupancyGrid>(s.prior_map));
  return controller;
}
}  // namespace

// With SLSQP limited to one evaluation the projection fallback drives toward the chair: no
// contact, every limit kept. (It used to touch the chair's corner in some runs: the sparse
// lasers, 15 beams per 60 deg and blind from 30 to 70 deg, under-sample it and the fallback
// guards only the nearest point; since the stop zone ahead of the base, runs keep 0.1 m or more.)
TEST(SolverLimit, OneEvaluationFallsBackSafelyPastTheChair) {
  const ProbedRun r = run_probed(suite_scenario("care_home_chair"), "", {}, slsqp_one_evaluation);
  int blended = 0, projected = 0, safe_stops = 0, over_budget = 0;
  for (const ProbeRecord& p : r.probe->records()) {
    if (p.solver_evaluations > 0) ++blended;
    // (with a fallback, the count also includes the projection's candidates; where SLSQP was not
    // asked it is the projection's count alone)
    if (p.solver_slsqp_called && p.fallback == Fallback::none && p.solver_evaluations > 1) ++over_budget;
    projected += p.fallback == Fallback::projection;
    safe_stops += p.fallback == Fallback::safe_stop;
  }
  EXPECT_GT(blended, 500) << "the blend should have run most of the walk";
  EXPECT_EQ(over_budget, 0) << "the solver must stop at its budget";
  EXPECT_GT(projected, 0) << "one evaluation cannot converge: the projection must have been used";
  EXPECT_EQ(r.log.collisions, 0);
  EXPECT_GT(r.metrics.min_clearance_m, 0.0);
  EXPECT_LE(r.metrics.max_speed_mps, r.scenario.limits.max_speed + 1e-9);
  EXPECT_LE(r.metrics.max_accel_mps2, r.scenario.limits.max_accel + 1e-6);
  std::cout << "slsqp max_evaluations = 1 on care_home_chair: blended cycles " << blended << ", projection "
            << projected << ", safe stop " << safe_stops << ", success " << r.metrics.success << ", time "
            << r.metrics.time_s << " s, min clearance " << r.metrics.min_clearance_m << " m, collisions "
            << r.log.collisions;
  for (std::size_t k = 0; k < r.log.steps.size(); ++k) {
    const sim::StepRecord& st = r.log.steps[k];
    if (!st.contact) continue;
    const ProbeRecord& p = r.probe->records()[k];
    std::cout << "; first contact t = " << st.t << " s at (" << st.pose.x << ", " << st.pose.y << ") with "
              << (r.metrics.collided_with.empty() ? "?" : r.metrics.collided_with.front()) << ", command "
              << planar_speed(st.command) << " m/s, status " << to_string(st.status) << ", fallback "
              << to_string(p.fallback) << ", constraint " << to_string(p.active_constraint) << ", clearance estimate "
              << st.clearance_estimate << " m";
    break;
  }
  std::cout << "\n";
}
