// What NLopt's SLSQP returns on the blend problem, and how often its "success" is infeasible:
// the evidence for checking every answer (docs/ARCHITECTURE.md) and for the exact solver as the default.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <random>

#include "blending/blend_constraints.hpp"
#include "blending/slsqp_solver.hpp"

namespace walkmate {
namespace {

TEST(SlsqpOutcomes, ResultCodesOnFeasibleBlends) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.0, 1.0);
  BlendConfig c;
  blending::SlsqpSolver solver;
  ASSERT_TRUE(solver.configure(c.max_evaluations, c.max_time_s, c.tolerance * 1e-2));
  std::map<int, long> codes;
  long feasible_problems = 0, converged_infeasible = 0, evaluations = 0, budget_stops = 0;
  const ComplianceLaw law;
  for (int i = 0; i < 20000; ++i) {
    c.allow_lateral = i % 2 == 0;
    BlendInput in;
    in.intent = {0.4 * u(rng), 0.4 * u(rng), u(rng)};
    in.corridor = {0.3 * u(rng), 0.3 * u(rng), u(rng)};
    in.corridor_valid = true;
    in.previous = {0.2 * pos(rng), c.allow_lateral ? 0.2 * u(rng) : 0.0, 0.5 * u(rng)};
    in.clearance_m = 0.2 + 1.5 * pos(rng);
    in.obstacle_direction = normalized(Vec2{u(rng), u(rng)});
    blending::BlendProblem p;
    blending::build_problem(c, in, law.value(in.clearance_m), true, p);
    blending::Projection proj;
    if (!blending::project(p.planar, {0.0, 0.0}, c.tolerance, proj)) continue;  // empty set
    ++feasible_problems;
    double x[3] = {in.previous.vx, in.previous.vy, c.angular_radius_m * in.previous.omega};
    int evals = 0;
    const int r = solver.solve(p, x, evals);
    evaluations += evals;
    ++codes[r];
    budget_stops += r == 5 || r == 6;  // NLOPT_MAXEVAL_REACHED, NLOPT_MAXTIME_REACHED
    if (blending::slsqp_converged(r) && p.planar.max_violation({x[0], x[1]}) > c.tolerance) ++converged_infeasible;
  }
  std::printf("SLSQP on %ld feasible blends: %.1f evaluations on average\n", feasible_problems,
              static_cast<double>(evaluations) / static_cast<double>(feasible_problems));
  for (const auto& [code, n] : codes) std::printf("  nlopt_result %d: %ld\n", code, n);
  std::printf("  converged but infeasible (> %g m/s): %ld; budget stops: %ld\n", c.tolerance, converged_infeasible, budget_stops);
  EXPECT_GT(feasible_problems, 10000);
  // Most runs converge; the blender's own check catches the rest.
  EXPECT_GT(codes[4] + codes[3] + codes[1], feasible_problems / 2);
}

}  // namespace
}  // namespace walkmate
