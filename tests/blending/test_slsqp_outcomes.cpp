// What NLopt's SLSQP returns on the blend problem (without the pose rule), how often its
// "success" is infeasible (the evidence for checking every answer, docs/ARCHITECTURE.md), and
// whether its answer agrees with the exact oracle's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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
  // The evaluation cap alone: the counts must not depend on the machine's load.
  ASSERT_TRUE(solver.configure(c.max_evaluations, 1.0, c.tolerance * 1e-2, 0));
  std::map<int, long> codes;
  long feasible_problems = 0, converged_infeasible = 0, evaluations = 0, budget_stops = 0, accepted = 0, agree = 0;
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
    if (blending::slsqp_converged(r) && p.planar.max_violation({x[0], x[1]}) <= c.tolerance && p.x2_lo <= p.x2_hi) {
      // The oracle: the exact projection of u* (the angular part clamped to its interval).
      double target[3];
      blending::blend_target(p, target);
      if (blending::project(p.planar, {target[0], target[1]}, c.tolerance, proj)) {
        ++accepted;
        const double gap = std::max({std::fabs(x[0] - proj.point.x), std::fabs(x[1] - proj.point.y),
                                     std::fabs(x[2] - std::clamp(target[2], p.x2_lo, p.x2_hi))});
        agree += gap < 1e-5;
      }
    }
  }
  std::printf("SLSQP on %ld feasible blends: %.1f evaluations on average\n", feasible_problems,
              static_cast<double>(evaluations) / static_cast<double>(feasible_problems));
  for (const auto& [code, n] : codes) std::printf("  nlopt_result %d: %ld\n", code, n);
  std::printf("  converged but infeasible (> %g m/s): %ld; budget stops: %ld; feasible answers %ld, agreeing with "
              "the exact oracle within 1e-5 m/s: %ld\n",
              c.tolerance, converged_infeasible, budget_stops, accepted, agree);
  EXPECT_GT(feasible_problems, 10000);
  // Most runs converge; the blender's own check catches the rest.
  EXPECT_GT(codes[4] + codes[3] + codes[1], feasible_problems / 2);
  EXPECT_GE(static_cast<double>(agree), 0.99 * static_cast<double>(accepted));
}

}  // namespace
}  // namespace walkmate
