// The rotation-aware clearance rule (pose_clearance.hpp) and SLSQP's use of it: its gradient
// against finite differences, its agreement with the linear rule when the base does not turn,
// a turn beside a wall where it changes the command, SLSQP against the exact oracle with the
// rule on, and the fallback when SLSQP cannot answer.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "blending/blend_constraints.hpp"
#include "blending/pose_clearance.hpp"
#include "walkmate/blending/blender.hpp"
#include "walkmate/clearance/footprint.hpp"

namespace walkmate {
namespace {

using blending::PoseRule;

PoseRule pepper_rule(const std::vector<Vec2>& shell, Vec2 n, double d) {
  PoseRule r;
  r.active = true;
  r.n = normalized(n);
  r.vertices = shell.data();
  r.count = static_cast<int>(shell.size());
  r.plane = blending::support(r.vertices, r.count, r.n) + d;
  r.margin = 0.1;
  r.horizon = 1.2;
  r.radius = 0.25;
  return r;
}

TEST(PoseClearance, GradientMatchesFiniteDifferences) {
  const std::vector<Vec2> shell = pepper_shell_polygon();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const PoseRule r = pepper_rule(shell, {u(rng), u(rng)}, 0.5 + 0.5 * u(rng));
    // Half the turns small enough for the series branch, half not; scaled x2 = r omega.
    const double omega = k % 2 == 0 ? 0.03 * u(rng) : 1.0 * u(rng);
    const double x[3] = {0.35 * u(rng), 0.35 * u(rng), r.radius * omega};
    for (int i = 0; i < r.count; ++i) {
      double g[3];
      r.constraint(i, x, g);
      for (int j = 0; j < 3; ++j) {
        constexpr double h = 1e-6;
        double xp[3] = {x[0], x[1], x[2]}, xm[3] = {x[0], x[1], x[2]};
        xp[j] += h;
        xm[j] -= h;
        const double fd = (r.constraint(i, xp, nullptr) - r.constraint(i, xm, nullptr)) / (2.0 * h);
        worst = std::max(worst, std::fabs(fd - g[j]));
      }
    }
  }
  std::printf("worst gradient error against central differences: %.3g\n", worst);
  EXPECT_LT(worst, 1e-7);
}

TEST(PoseClearance, WithoutTurningItIsTheLinearRule) {
  const std::vector<Vec2> shell = pepper_shell_polygon();
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 500; ++k) {
    const double d = 0.5 + 0.4 * u(rng);
    const PoseRule r = pepper_rule(shell, {u(rng), u(rng)}, d);
    const double x[3] = {0.35 * u(rng), 0.35 * u(rng), 0.0};
    // d + T (g . v) with g = -n: the linear rule's predicted clearance.
    EXPECT_NEAR(r.predicted_clearance(x), d - r.horizon * (r.n.x * x[0] + r.n.y * x[1]), 1e-12);
  }
  const PoseRule r = pepper_rule(shell, {0.0, 1.0}, 0.3);
  const double still[3] = {0.0, 0.0, 0.0};
  EXPECT_NEAR(r.predicted_clearance(still), 0.3, 1e-12);
}

TEST(PoseClearance, TurningInPlaceSwingsPeppersCornerTowardTheWall) {
  // Side-on to a wall on the left (+y): the side face's support is 0.237 m; turned by 30 deg a
  // front corner (support 0.255 m at +-60 deg) faces the wall instead.
  const std::vector<Vec2> shell = pepper_shell_polygon();
  PoseRule r = pepper_rule(shell, {0.0, 1.0}, 0.2);
  const double turn[3] = {0.0, 0.0, r.radius * (kPi / 6.0) / r.horizon};
  EXPECT_LT(r.predicted_clearance(turn), 0.2 - 0.015);
}

BlendConfig wall_config(BlendSolver solver) {
  BlendConfig c;
  c.solver = solver;
  c.footprint = pepper_shell_polygon();
  return c;
}

// Beside a wall on the left, pushed forward while turning toward it: the linear rule sees no
// motion toward the wall (vy = 0), but the arc carries the shell into it within the horizon.
BlendInput turning_beside_a_wall() {
  BlendInput in;
  in.intent = {0.3, 0.0, 0.8};
  in.corridor = in.intent;
  in.corridor_valid = true;
  in.previous = {0.3, 0.0, 0.8};
  in.clearance_m = 0.248;
  in.obstacle_direction = {0.0, 1.0};
  return in;
}

TEST(PoseClearance, TurningBesideAWallTheRotationAwareRuleChangesTheCommand) {
  const BlendInput in = turning_beside_a_wall();
  Blender exact, slsqp;
  ASSERT_EQ(exact.configure(wall_config(BlendSolver::exact)), "");
  ASSERT_EQ(slsqp.configure(wall_config(BlendSolver::slsqp)), "");
  BlendOutput oe, os;
  EXPECT_EQ(exact.blend(in, oe), Status::ok);
  EXPECT_EQ(slsqp.blend(in, os), Status::ok);
  ASSERT_EQ(os.fallback, Fallback::none);

  const std::vector<Vec2> shell = pepper_shell_polygon();
  const PoseRule r = pepper_rule(shell, in.obstacle_direction, in.clearance_m);
  const double xe[3] = {oe.command.vx, oe.command.vy, r.radius * oe.command.omega};
  const double xs[3] = {os.command.vx, os.command.vy, r.radius * os.command.omega};
  std::printf("exact (%.3f, %.3f, %.3f) predicted clearance %.3f m; slsqp (%.3f, %.3f, %.3f) %.3f m\n",
              oe.command.vx, oe.command.vy, oe.command.omega, r.predicted_clearance(xe), os.command.vx,
              os.command.vy, os.command.omega, r.predicted_clearance(xs));
  // The linear model keeps the push; at its pose after T the shell is inside the stop distance.
  EXPECT_LT(r.predicted_clearance(xe), r.margin - 0.005);
  EXPECT_GE(r.predicted_clearance(xs), r.margin - 1e-9);
  EXPECT_LT(os.command.omega, oe.command.omega - 1e-3);  // it turns less (within the yaw limits)
  EXPECT_EQ(os.active_constraint, ActiveConstraint::clearance);
  EXPECT_GE(os.objective, oe.objective);  // the exact problem is the relaxation

  // Turning away from the wall, the same rule leaves the command alone: both solvers agree.
  BlendInput away = in;
  away.intent.omega = away.corridor.omega = away.previous.omega = -0.3;
  away.intent.vx = away.corridor.vx = away.previous.vx = 0.1;
  EXPECT_EQ(exact.blend(away, oe), Status::ok);
  EXPECT_EQ(slsqp.blend(away, os), Status::ok);
  EXPECT_EQ(os.fallback, Fallback::none);
  EXPECT_NEAR(os.command.vx, oe.command.vx, 1e-5);
  EXPECT_NEAR(os.command.omega, oe.command.omega, 1e-4);
}

TEST(PoseClearance, WhenSlsqpCannotAnswerTheExactProjectionDoes) {
  const BlendInput in = turning_beside_a_wall();
  BlendConfig c = wall_config(BlendSolver::slsqp);
  c.max_evaluations = 1;
  Blender starved, exact;
  ASSERT_EQ(starved.configure(c), "");
  ASSERT_EQ(exact.configure(wall_config(BlendSolver::exact)), "");
  BlendOutput os, oe;
  EXPECT_EQ(starved.blend(in, os), Status::ok);
  EXPECT_EQ(exact.blend(in, oe), Status::ok);
  EXPECT_EQ(os.fallback, Fallback::projection);
  EXPECT_NEAR(os.command.vx, oe.command.vx, 1e-12);
  EXPECT_NEAR(os.command.vy, oe.command.vy, 1e-12);
  EXPECT_NEAR(os.command.omega, oe.command.omega, 1e-12);
}

TEST(PoseClearance, SlsqpWithTheRuleAgreesWithTheExactOracleWhereTheRuleIsSlack) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.0, 1.0);
  const std::vector<Vec2> shell = pepper_shell_polygon();
  Blender exact, slsqp;
  ASSERT_EQ(exact.configure(wall_config(BlendSolver::exact)), "");
  BlendConfig with_rule = wall_config(BlendSolver::slsqp);
  with_rule.max_time_s = 1.0;  // the evaluation cap alone: the count must not depend on the machine's load
  ASSERT_EQ(slsqp.configure(with_rule), "");
  long rejected_rule_broken = 0;
  long runs = 0, accepted = 0, slack = 0, agree = 0, binding = 0, binding_held = 0, lower = 0;
  for (int i = 0; i < 20000; ++i) {
    BlendInput in;
    in.intent = {0.4 * u(rng), 0.4 * u(rng), u(rng)};
    in.corridor = {0.3 * u(rng), 0.3 * u(rng), u(rng)};
    in.corridor_valid = u(rng) > -0.2;
    in.previous = {0.3 * u(rng), 0.3 * u(rng), 0.8 * u(rng)};
    in.clearance_m = 0.1 + 0.4 * pos(rng);
    in.obstacle_direction = normalized(Vec2{u(rng), u(rng)});
    BlendOutput oe, os;
    exact.blend(in, oe);
    slsqp.blend(in, os);
    if (oe.fallback != Fallback::none || os.active_constraint == ActiveConstraint::stop) continue;
    ++runs;
    const PoseRule r = pepper_rule(shell, in.obstacle_direction, in.clearance_m);
    const double xe[3] = {oe.command.vx, oe.command.vy, r.radius * oe.command.omega};
    const double xs[3] = {os.command.vx, os.command.vy, r.radius * os.command.omega};
    if (os.fallback != Fallback::none) {
      rejected_rule_broken += r.max_violation(xe) > 0.0;
      continue;
    }
    ++accepted;
    if (r.max_violation(xe) <= 0.0) {
      // The exact optimum keeps the rule: it is the optimum of the smaller set too.
      ++slack;
      const double gap = std::max({std::fabs(xs[0] - xe[0]), std::fabs(xs[1] - xe[1]), std::fabs(xs[2] - xe[2])});
      agree += gap < 1e-5;
    } else {
      ++binding;
      binding_held += r.max_violation(xs) <= 1e-9;
      // Within the feasibility tolerance SLSQP may sit outside the exact set; at a near-tangent
      // corner of a plane and a disc 1e-9 m/s of violation moves the corner by ~1e-5 m/s.
      lower += oe.objective <= os.objective + 1e-5;
    }
  }
  std::printf("%ld blends: SLSQP accepted %ld; rule slack %ld (agree within 1e-5 m/s: %ld), "
              "binding %ld (rule held: %ld, exact objective a lower bound: %ld); of the rejected, %ld where "
              "the exact answer breaks the rule\n",
              runs, accepted, slack, agree, binding, binding_held, lower, rejected_rule_broken);
  EXPECT_GT(accepted, runs * 9 / 10);
  EXPECT_GT(binding, 5);
  EXPECT_GE(agree, slack * 99 / 100);
  EXPECT_EQ(binding_held, binding);
  EXPECT_EQ(lower, binding);
}

}  // namespace
}  // namespace walkmate
