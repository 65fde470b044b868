// Randomized blends (Ruckig-style): over a million seeded inputs, independent and in closed-loop
// sequences, the command is never NaN, never over a limit, never toward an obstacle inside the
// stop distance, and when the solver cannot be used the fallbacks do their job.
#include <gtest/gtest.h>

#include <cstdio>
#include <limits>
#include <random>

#include "blending/blend_invariants.hpp"
#include "walkmate/blending/blender.hpp"
#include "walkmate/clearance/footprint.hpp"

namespace walkmate {
namespace {

constexpr double kTol = 1e-8;

struct Tally {
  long runs = 0, projection = 0, safe_stop = 0, yaw_stop = 0, evaluations = 0;
  long active[8] = {};
  void print(const char* name) const {
    std::printf("%s: %ld blends, projection %.4f%%, safe stop %.4f%%, yaw-only stop %.4f%%, %.2f evaluations/blend\n",
                name, runs, 100.0 * static_cast<double>(projection) / static_cast<double>(runs),
                100.0 * static_cast<double>(safe_stop) / static_cast<double>(runs),
                100.0 * static_cast<double>(yaw_stop) / static_cast<double>(runs),
                static_cast<double>(evaluations) / static_cast<double>(runs));
    std::printf("  active:");
    for (int i = 0; i < 8; ++i) {
      std::printf(" %s %.2f%%", to_string(static_cast<ActiveConstraint>(i)),
                  100.0 * static_cast<double>(active[i]) / static_cast<double>(runs));
    }
    std::printf("\n");
  }
};

class RandomBlends {
 public:
  explicit RandomBlends(std::uint64_t seed) : rng_(seed) {}

  BlendConfig config() {
    BlendConfig c;
    c.solver = BlendSolver::exact;  // the oracle; the SLSQP tests switch it
    c.allow_backward = coin(0.5);
    c.allow_lateral = coin(0.6);
    c.accel_mode = coin(0.5) ? AccelMode::norm : AccelMode::per_axis;
    c.smoothing_weight = coin(0.2) ? 0.0 : uniform(0.0, 2.0);
    c.stop_distance_m = uniform(0.0, 0.4);
    c.horizon_s = uniform(1.2, 3.0);
    return c;
  }

  BlendInput input(const BlendConfig& c) {
    BlendInput in;
    in.intent = {uniform(-0.6, 0.6), uniform(-0.6, 0.6), uniform(-2.0, 2.0)};
    in.corridor_valid = coin(0.6);
    in.corridor = {uniform(-0.4, 0.4), uniform(-0.4, 0.4), uniform(-1.0, 1.0)};
    in.dt = coin(0.9) ? 0.02 : uniform(0.001, 0.2);
    in.speed_factor = coin(0.7) ? 1.0 : uniform(0.0, 1.0);
    in.clearance_m = coin(0.1) ? std::numeric_limits<double>::infinity() : uniform(-0.05, 2.0);
    const double a = uniform(-kPi, kPi);
    in.obstacle_direction = coin(0.9) ? Vec2{std::cos(a), std::sin(a)} : Vec2{};
    const double e = uniform(-0.3, 0.3);  // the gradient is not always exactly -n
    in.clearance_gradient = coin(0.5) ? Vec2{} : rotate(-in.obstacle_direction, e) * uniform(0.5, 1.0);
    // A previous command within the nominal limits (lateral/backward as configured).
    const double s = c.limits.max_speed * std::sqrt(uniform(0.0, 1.0)), b = uniform(-kPi, kPi);
    in.previous = {s * std::cos(b), c.allow_lateral ? s * std::sin(b) : 0.0, uniform(-1.0, 1.0) * c.limits.max_omega};
    if (!c.allow_backward) in.previous.vx = std::fabs(in.previous.vx);
    return in;
  }

  bool coin(double p) { return std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < p; }
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }

 private:
  std::mt19937_64 rng_;
};

// Checks one answer against the specification; returns false (and reports) on a violation.
bool check_answer(const BlendConfig& c, const BlendInput& in, Status st, const BlendOutput& out, Tally& t) {
  const ComplianceLaw law(c.compliance);
  ++t.runs;
  t.evaluations += out.evaluations;
  ++t.active[static_cast<int>(out.active_constraint)];
  if (!is_finite(out.command)) {
    ADD_FAILURE() << "NaN command";
    return false;
  }
  if (out.compliance != law.value(in.clearance_m)) {
    ADD_FAILURE() << "compliance " << out.compliance;
    return false;
  }
  double v = 0.0;
  const bool full_stop = out.fallback == Fallback::safe_stop && st != Status::limited;
  const bool yaw_stop = out.fallback == Fallback::safe_stop && st == Status::limited;
  if (full_stop) {
    ++t.safe_stop;
    v = test::safe_stop_violation(c, in, out.command);
    if (st != Status::collision_predicted && st != Status::optimisation_failed) v = 1.0;
  } else {
    t.projection += out.fallback == Fallback::projection;
    t.yaw_stop += yaw_stop;
    v = test::blend_violation(c, in, law, out.command, !yaw_stop);
    if (yaw_stop) {
      const double expect = std::max(0.0, std::fabs(in.previous.omega) - c.limits.max_alpha * in.dt);
      v = std::max(v, std::fabs(std::fabs(out.command.omega) - expect));
    }
    if (st != Status::ok && st != Status::limited) v = 1.0;
  }
  if (v > kTol) {
    ADD_FAILURE() << "violation " << v << " status " << to_string(st) << " fallback " << to_string(out.fallback)
                  << " cmd (" << out.command.vx << ", " << out.command.vy << ", " << out.command.omega << ") prev ("
                  << in.previous.vx << ", " << in.previous.vy << ", " << in.previous.omega << ") d "
                  << in.clearance_m << " f " << in.speed_factor;
    return false;
  }
  return true;
}

TEST(BlendRandom, MillionIndependentInputsExact) {
  RandomBlends gen(20261214);
  Tally t;
  int failures = 0;
  for (int k = 0; k < 1000 && failures < 5; ++k) {
    const BlendConfig c = gen.config();
    Blender b;
    ASSERT_EQ(b.configure(c), "");
    for (int i = 0; i < 1000 && failures < 5; ++i) {
      const BlendInput in = gen.input(c);
      BlendOutput out;
      const Status st = b.blend(in, out);
      if (!check_answer(c, in, st, out, t)) ++failures;
    }
  }
  t.print("exact, independent");
  EXPECT_EQ(failures, 0);
  EXPECT_GT(t.safe_stop, 0);
  EXPECT_GT(t.yaw_stop, 0);
  for (int i = 0; i < 7; ++i) EXPECT_GT(t.active[i], 0) << to_string(static_cast<ActiveConstraint>(i));
}

TEST(BlendRandom, ExactAnswerIsOptimal) {
  // No feasible point near the answer has a lower objective (sampled), for 20000 inputs.
  RandomBlends gen(99);
  const BlendConfig c = gen.config();
  const ComplianceLaw law(c.compliance);
  Blender b;
  ASSERT_EQ(b.configure(c), "");
  long better = 0, compared = 0;
  for (int i = 0; i < 20000; ++i) {
    const BlendInput in = gen.input(c);
    BlendOutput out;
    b.blend(in, out);
    if (out.fallback != Fallback::none) continue;
    const double r = c.angular_radius_m, R = out.compliance, w = c.smoothing_weight;
    const Twist2 uc = in.corridor_valid ? in.corridor : Twist2{};
    auto cost = [&](const Twist2& u) {
      auto sq = [](double x) { return x * x; };
      auto part = [&](const Twist2& a) { return sq(u.vx - a.vx) + sq(u.vy - a.vy) + r * r * sq(u.omega - a.omega); };
      return R * part(in.intent) + (1.0 - R) * part(uc) + w * part(in.previous);
    };
    const double best = cost(out.command);
    for (int j = 0; j < 30; ++j) {
      const double s = std::pow(10.0, gen.uniform(-6.0, -2.0));
      Twist2 q{out.command.vx + s * gen.uniform(-1, 1), out.command.vy + s * gen.uniform(-1, 1),
               out.command.omega + s * gen.uniform(-1, 1)};
      if (!c.allow_lateral) q.vy = 0.0;
      if (test::blend_violation(c, in, law, q) > 0.0) continue;
      ++compared;
      if (cost(q) < best - 1e-12) ++better;
    }
  }
  EXPECT_GT(compared, 10000);
  EXPECT_EQ(better, 0);
}

TEST(BlendRandom, ClosedLoopSequencesTowardObstacles) {
  // 1000 runs of 300 cycles: the previous command is the last output, the clearance shrinks with
  // the motion toward the obstacle, and obstacles sometimes jump closer (a person steps in).
  RandomBlends gen(7);
  Tally t;
  int failures = 0;
  long inside_and_toward = 0;
  for (int k = 0; k < 1000 && failures < 5; ++k) {
    const BlendConfig c = gen.config();
    Blender b;
    ASSERT_EQ(b.configure(c), "");
    BlendInput in = gen.input(c);
    in.previous = {};
    in.dt = 0.02;
    in.clearance_m = gen.uniform(0.5, 2.5);
    in.clearance_gradient = {};
    for (int i = 0; i < 300 && failures < 5; ++i) {
      if (gen.coin(0.05)) in.intent = {gen.uniform(-0.2, 0.6), gen.uniform(-0.3, 0.3), gen.uniform(-1, 1)};
      if (gen.coin(0.005)) in.clearance_m = gen.uniform(0.0, 0.6);
      BlendOutput out;
      const Status st = b.blend(in, out);
      if (!check_answer(c, in, st, out, t)) ++failures;
      // Stop-distance invariant: once inside the stop distance with no approach left over
      // from before, the base never moves toward the obstacle.
      const Vec2 n = normalized(in.obstacle_direction);
      if (in.clearance_m < c.stop_distance_m && dot(n, in.previous.linear()) <= 0.0 &&
          dot(n, out.command.linear()) > kTol) {
        ++inside_and_toward;
      }
      in.clearance_m -= in.dt * dot(n, out.command.linear());
      in.previous = out.command;
    }
  }
  t.print("exact, closed loop");
  EXPECT_EQ(failures, 0);
  EXPECT_EQ(inside_and_toward, 0);
}

TEST(BlendRandom, ApproachingAWallNeverPassesTheStopDistance) {
  // Full push straight at a wall from 2 m, no jumps: the clearance rule keeps d >= d_stop.
  BlendConfig c;
  c.stop_distance_m = 0.15;
  Blender b;
  ASSERT_EQ(b.configure(c), "");
  for (const double push : {0.1, 0.35, 0.6}) {
    BlendInput in;
    in.intent = {push, 0.0, 0.0};
    in.corridor = {0.35, 0.0, 0.0};
    in.corridor_valid = true;
    in.clearance_m = 2.0;
    in.obstacle_direction = {1.0, 0.0};
    double min_d = in.clearance_m;
    long stops = 0;
    for (int i = 0; i < 3000; ++i) {
      BlendOutput out;
      b.blend(in, out);
      stops += out.fallback == Fallback::safe_stop;
      in.clearance_m -= in.dt * out.command.vx;
      in.previous = out.command;
      min_d = std::min(min_d, in.clearance_m);
    }
    EXPECT_GE(min_d, c.stop_distance_m - 1e-9) << push;
    EXPECT_LT(in.clearance_m, 0.5) << push;  // it did approach
    EXPECT_EQ(stops, 0) << push;             // and never needed the emergency stop
  }
}

TEST(BlendRandom, ComplianceIsMonotoneInClearance) {
  RandomBlends gen(11);
  Blender b;
  ASSERT_EQ(b.configure({}), "");
  long violations = 0;
  for (int i = 0; i < 200000; ++i) {
    BlendInput in = gen.input(BlendConfig{});
    const double d1 = gen.uniform(-0.5, 3.0), d2 = d1 + gen.uniform(0.0, 1.0);
    BlendOutput o1, o2;
    in.clearance_m = d1;
    b.blend(in, o1);
    in.clearance_m = d2;
    b.blend(in, o2);
    violations += o1.compliance > o2.compliance;
    violations += !(o1.compliance >= 0.0 && o2.compliance <= 1.0);
  }
  EXPECT_EQ(violations, 0);
}

// With the rotation-aware rule on Pepper's shell: every answer keeps the exact problem's rules;
// where SLSQP is not asked the answer is the exact one, where it is and answers, the exact
// objective is a lower bound (the exact problem is the relaxation). Independent random inputs
// mostly ask SLSQP where the rule cannot be met within one cycle's acceleration (a previous
// command heading into the obstacle): there it fails and the exact answer is the fallback.
TEST(BlendRandom, SlsqpKeepsEveryRuleAndFallsBackSafely) {
  RandomBlends gen(31);
  Tally t;
  int failures = 0;
  long asked = 0, accepted = 0, same_as_exact = 0, not_asked = 0, above_exact = 0;
  for (int k = 0; k < 200 && failures < 5; ++k) {
    BlendConfig c = gen.config();
    c.footprint = pepper_shell_polygon();
    Blender exact;
    ASSERT_EQ(exact.configure(c), "");
    c.solver = BlendSolver::slsqp;
    Blender slsqp;
    ASSERT_EQ(slsqp.configure(c), "");
    for (int i = 0; i < 500 && failures < 5; ++i) {
      const BlendInput in = gen.input(c);
      BlendOutput oe, os;
      exact.blend(in, oe);
      const Status st = slsqp.blend(in, os);
      if (!check_answer(c, in, st, os, t)) ++failures;
      if (!os.slsqp_called) {
        ++not_asked;
        same_as_exact += os.command.vx == oe.command.vx && os.command.vy == oe.command.vy &&
                         os.command.omega == oe.command.omega;
      } else {
        ++asked;
        if (os.fallback == Fallback::none) {
          ++accepted;
          above_exact += oe.objective <= os.objective + 1e-5;
        }
      }
    }
  }
  t.print("slsqp");
  std::printf("  SLSQP asked in %ld of %ld blends, answered %ld (objective >= exact's: %ld); not asked: the "
              "exact answer in %ld of %ld\n",
              asked, t.runs, accepted, above_exact, same_as_exact, not_asked);
  EXPECT_EQ(failures, 0);
  EXPECT_GT(asked, 100);
  EXPECT_GT(accepted, 0);
  EXPECT_EQ(above_exact, accepted);
  EXPECT_EQ(same_as_exact, not_asked);
}

TEST(BlendRandom, SlsqpWithOneEvaluationAlwaysFallsBack) {
  RandomBlends gen(41);
  Tally t;
  int failures = 0;
  long asked = 0;
  BlendConfig c = gen.config();
  c.solver = BlendSolver::slsqp;
  c.footprint = pepper_shell_polygon();
  c.max_evaluations = 1;
  Blender b;
  ASSERT_EQ(b.configure(c), "");
  for (int i = 0; i < 50000 && failures < 5; ++i) {
    const BlendInput in = gen.input(c);
    BlendOutput out;
    const Status st = b.blend(in, out);
    if (!check_answer(c, in, st, out, t)) ++failures;
    if (!out.slsqp_called) continue;
    ++asked;
    if (out.fallback == Fallback::none) ++failures;
  }
  t.print("slsqp maxeval=1");
  std::printf("  SLSQP asked in %ld blends\n", asked);
  EXPECT_EQ(failures, 0);
  EXPECT_GT(asked, 500);
}

TEST(BlendRandom, InvalidInputsNeverGiveNaN) {
  RandomBlends gen(53);
  Blender b;
  ASSERT_EQ(b.configure({}), "");
  const double bad[] = {std::nan(""), std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -1.0, 1e308};
  long nans = 0;
  for (int i = 0; i < 100000; ++i) {
    BlendInput in = gen.input(BlendConfig{});
    double* fields[] = {&in.intent.vx, &in.intent.omega, &in.corridor.vy, &in.previous.vx, &in.dt,
                        &in.clearance_m, &in.obstacle_direction.x, &in.clearance_gradient.y, &in.speed_factor};
    const int which = static_cast<int>(gen.uniform(0.0, 9.0));
    *fields[std::min(which, 8)] = bad[static_cast<int>(gen.uniform(0.0, 5.0)) % 5];
    in.corridor_valid = true;
    BlendOutput out;
    b.blend(in, out);
    nans += !is_finite(out.command);
  }
  EXPECT_EQ(nans, 0);
}

}  // namespace
}  // namespace walkmate
