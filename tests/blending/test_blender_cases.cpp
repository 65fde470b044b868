// Hand-computed blends, one per constraint, with the trial's limits (0.35 m/s, 0.3 m/s^2,
// 1 rad/s, 0.75 rad/s^2), dt = 0.02 s (so |dv| <= 0.006 m/s, |domega| <= 0.015 rad/s per cycle)
// and w_s = 0.2, so u* = (R u_h + (1 - R) u_c + 0.2 u_prev) / 1.2.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "walkmate/blending/blender.hpp"

namespace walkmate {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTol = 1e-9;

class BlendCase : public ::testing::TestWithParam<BlendSolver> {
 protected:
  BlendOutput run(BlendConfig cfg, const BlendInput& in, Status expected = Status::ok) {
    cfg.solver = GetParam();
    Blender b;
    EXPECT_EQ(b.configure(cfg), "");
    BlendOutput out;
    EXPECT_EQ(b.blend(in, out), expected) << to_string(b.blend(in, out));
    return out;
  }
  static BlendInput free_input(Twist2 intent, Twist2 previous) {
    BlendInput in;
    in.intent = intent;
    in.previous = previous;
    in.clearance_m = kInf;
    return in;
  }
};

TEST_P(BlendCase, FreeSpaceFollowsThePush) {
  const auto out = run({}, free_input({0.2, 0.0, 0.0}, {0.2, 0.0, 0.0}));
  EXPECT_NEAR(out.command.vx, 0.2, 1e-7);
  EXPECT_NEAR(out.command.vy, 0.0, 1e-7);
  EXPECT_DOUBLE_EQ(out.compliance, 1.0);
  EXPECT_EQ(out.active_constraint, ActiveConstraint::none);
  EXPECT_EQ(out.fallback, Fallback::none);
}

TEST_P(BlendCase, SpeedLimit) {
  // u* = (0.5 + 0.2 * 0.34) / 1.2 = 0.473; acceleration allows [0.334, 0.346]... plus 0.35 cap.
  const auto out = run({}, free_input({0.5, 0.0, 0.0}, {0.348, 0.0, 0.0}));
  EXPECT_NEAR(out.command.vx, 0.35, 1e-7);
  EXPECT_EQ(out.active_constraint, ActiveConstraint::speed);
}

TEST_P(BlendCase, AccelerationLimitNorm) {
  // From rest toward (0.3, 0.3): the step is 0.006 m/s along the diagonal.
  const auto out = run({}, free_input({0.3, 0.3, 0.0}, {}));
  EXPECT_NEAR(out.command.vx, 0.006 / std::sqrt(2.0), 1e-7);
  EXPECT_NEAR(out.command.vy, 0.006 / std::sqrt(2.0), 1e-7);
  EXPECT_EQ(out.active_constraint, ActiveConstraint::acceleration);
}

TEST_P(BlendCase, AccelerationLimitPerAxis) {
  BlendConfig cfg;
  cfg.accel_mode = AccelMode::per_axis;
  const auto out = run(cfg, free_input({0.3, 0.3, 0.0}, {}));
  EXPECT_NEAR(out.command.vx, 0.006, 1e-7);
  EXPECT_NEAR(out.command.vy, 0.006, 1e-7);
  EXPECT_EQ(out.active_constraint, ActiveConstraint::acceleration);
}

TEST_P(BlendCase, YawAccelerationAndRateLimits) {
  auto out = run({}, free_input({0.0, 0.0, 1.0}, {}));
  EXPECT_NEAR(out.command.omega, 0.015, 1e-7);
  EXPECT_EQ(out.active_constraint, ActiveConstraint::acceleration);
  out = run({}, free_input({0.0, 0.0, 2.0}, {0.0, 0.0, 0.995}));
  EXPECT_NEAR(out.command.omega, 1.0, 1e-7);
  EXPECT_EQ(out.active_constraint, ActiveConstraint::speed);
}

TEST_P(BlendCase, ObstacleDirectionCapsEvenTheCorridor) {
  // d = 1 m: R = 0.5. The corridor pulls at 0.3 m/s toward the obstacle, the person at 0.2:
  // u* = (0.1 + 0.15 + 0.02) / 1.2 = 0.225, but n . v <= 0.5 * 0.2 = 0.1.
  BlendInput in = free_input({0.2, 0.0, 0.0}, {0.1, 0.0, 0.0});
  in.corridor = {0.3, 0.0, 0.0};
  in.corridor_valid = true;
  in.clearance_m = 1.0;
  in.obstacle_direction = {1.0, 0.0};
  const auto out = run({}, in);
  EXPECT_NEAR(out.compliance, 0.5, 1e-12);
  EXPECT_NEAR(out.target.vx, 0.225, 1e-12);
  EXPECT_NEAR(out.command.vx, 0.1, 1e-7);
  EXPECT_EQ(out.active_constraint, ActiveConstraint::obstacle_direction);
}

TEST_P(BlendCase, ObstacleDirectionLeavesOtherDirectionsFree) {
  // Obstacle to the left: the forward push is not reduced, only the lateral part toward it.
  BlendInput in = free_input({0.2, 0.1, 0.0}, {0.2, 0.1, 0.0});
  in.clearance_m = 0.5;  // R = 1 / (1 + e^3) = 0.0474
  in.obstacle_direction = {0.0, 1.0};
  const auto out = run({}, in);
  const double R = 1.0 / (1.0 + std::exp(3.0));
  EXPECT_NEAR(out.command.vy, std::max(R * 0.1, 0.1 - 0.006), 1e-7);  // deceleration-limited
  EXPECT_GT(out.command.vx, 0.0);
  EXPECT_EQ(out.active_constraint, ActiveConstraint::obstacle_direction);
}

TEST_P(BlendCase, ProxemicPlaneKeepsTheSlideAlongAnObstacleOffThePerson) {
  // Follow mode at 0.2 m/s ahead: an obstacle ahead-left (n = (0.6, 0.8), d = 0.5 m), the
  // followed person to the right (k = (0, -1)), who may not be approached at all here
  // (keep_off_speed 0). Over two seconds of cycles, sliding along the obstacle alone carries the
  // base toward the person at 0.09 m/s for good; with the plane that stops once the obstacle's
  // deceleration (which leaves no freedom for the first 0.3 s) allows, and the base goes on
  // slowly along the obstacle, away from it.
  const auto toward_person = [&](bool plane) {
    BlendConfig cfg;
    cfg.solver = GetParam();
    Blender b;
    EXPECT_EQ(b.configure(cfg), "");
    BlendInput in = free_input({0.2, 0.0, 0.0}, {0.2, 0.0, 0.0});
    in.corridor = in.intent;  // the controller's u_c without a detour
    in.corridor_valid = true;
    in.clearance_m = 0.5;
    in.obstacle_direction = {0.6, 0.8};
    if (plane) in.keep_off_direction = {0.0, -1.0};
    double moved = 0.0;
    BlendOutput out;
    for (int k = 0; k < 100; ++k) {
      EXPECT_TRUE(is_ok(b.blend(in, out)));
      moved += -out.command.vy * in.dt;
      in.previous = out.command;
    }
    if (plane) {
      EXPECT_GE(out.command.vy, -1e-7);
      EXPECT_GT(out.command.vx, 0.005);  // still going, only not toward the person
    }
    return moved;
  };
  const double without = toward_person(false), with = toward_person(true);
  EXPECT_GT(without, 0.1);
  EXPECT_LT(with, 0.5 * without);
}

TEST_P(BlendCase, ProxemicPlaneDeceleratesWithinTheLimits) {
  // Moving toward the person at 0.2 m/s when the plane closes (they walked up): the toward
  // component falls by max_accel dt (0.006 m/s) per cycle, a feasible problem, not a stop.
  BlendInput in = free_input({0.0, -0.2, 0.0}, {0.0, -0.2, 0.0});
  in.keep_off_direction = {0.0, -1.0};
  in.keep_off_speed_mps = 0.0;
  const auto out = run({}, in);
  EXPECT_NEAR(out.command.vy, -0.2 + 0.006, 1e-7);
  EXPECT_EQ(out.active_constraint, ActiveConstraint::proxemics);
  EXPECT_EQ(out.fallback, Fallback::none);
}

TEST_P(BlendCase, ClearanceHorizon) {
  // d_stop = 0.8 m, T = 1.2 s, d = 0.92 m: toward speed <= (0.92 - 0.8) / 1.2 = 0.1 m/s.
  // R(0.92) = 0.382 and 0.382 * 0.35 = 0.134 > 0.1, so the clearance rule binds.
  BlendConfig cfg;
  cfg.stop_distance_m = 0.8;
  BlendInput in = free_input({0.35, 0.0, 0.0}, {0.1, 0.0, 0.0});
  in.corridor = {0.35, 0.0, 0.0};
  in.corridor_valid = true;
  in.clearance_m = 0.92;
  in.obstacle_direction = {1.0, 0.0};
  const auto out = run(cfg, in);
  EXPECT_NEAR(out.command.vx, 0.1, 1e-7);
  EXPECT_EQ(out.active_constraint, ActiveConstraint::clearance);
}

TEST_P(BlendCase, ClearanceUsesTheGradient) {
  // Obstacle ahead-left, gradient (-0.6, -0.8), d = 0.4 m: 0.6 vx + 0.8 vy <= (0.4 - 0.1) / 1.2
  // = 0.25. A long cycle (dt = 0.5 s) leaves the acceleration limit loose; the corridor pulls
  // toward (0.3, 0.3), so u* = (0.264, 0.264) has 0.6 vx + 0.8 vy = 0.37 and is projected.
  BlendInput in = free_input({0.2, 0.2, 0.0}, {0.1, 0.1, 0.0});
  in.corridor = {0.3, 0.3, 0.0};
  in.corridor_valid = true;
  in.dt = 0.5;
  in.clearance_m = 0.4;
  in.clearance_gradient = {-0.6, -0.8};
  const auto out = run({}, in);
  EXPECT_NEAR(0.6 * out.command.vx + 0.8 * out.command.vy, 0.25, 1e-7);
  // The projection moves u* along the constraint's normal only.
  EXPECT_NEAR(cross(Vec2{0.6, 0.8}, out.target.linear() - out.command.linear()), 0.0, 1e-7);
  EXPECT_EQ(out.active_constraint, ActiveConstraint::clearance);
}

TEST_P(BlendCase, InsideStopDistanceNoMotionTowardButAwayIsFree) {
  BlendInput in = free_input({0.3, 0.1, 0.0}, {});
  in.clearance_m = 0.05;
  in.obstacle_direction = {1.0, 0.0};
  auto out = run({}, in);
  EXPECT_LE(out.command.vx, kTol);
  EXPECT_GT(out.target.vx, 0.0);
  EXPECT_NEAR(out.command.vy, out.target.vy, 1e-9);  // sideways is not toward the obstacle
  EXPECT_GT(out.command.vy, 0.0);
  // Backing away is not restricted by the obstacle rules (only by R_c's weight in the blend).
  in.intent = {-0.2, 0.0, 0.0};
  out = run({}, in);
  EXPECT_LT(out.command.vx, 0.0);
  EXPECT_NEAR(out.command.vx, out.target.vx, 1e-9);
}

TEST_P(BlendCase, InsideStopDistanceTheLeaveConeForbidsSlidingAlongTheObstacle) {
  // An obstacle dead ahead inside the stop distance, the base already sliding along it to the
  // left at 0.2 m/s. With a 30 deg leave angle a slide is not allowed: the command must point at
  // least 30 deg from the tangent, away from the obstacle (vy <= -tan(30 deg) vx with vx <= 0,
  // i.e. |vy| <= |vx| tan(60 deg)). It slows within the acceleration limit and keeps backing off.
  BlendConfig cfg;
  cfg.stop_leave_angle_rad = 0.5236;
  BlendInput in = free_input({0.0, 0.2, 0.0}, {0.0, 0.2, 0.0});
  in.clearance_m = 0.05;
  in.obstacle_direction = {1.0, 0.0};
  in.dt = 0.02;
  Twist2 previous = in.previous;
  for (int k = 0; k < 200; ++k) {
    in.previous = previous;
    const BlendOutput out = run(cfg, in);
    EXPECT_LE(norm(out.command.linear() - previous.linear()), 0.3 * in.dt + 1e-9);  // the limit
    EXPECT_LE(out.command.vx, kTol);                                               // never toward
    previous = out.command;
  }
  // Settled: inside the cone (here at rest or backing off, never along the tangent).
  const double tangential = std::fabs(previous.vy), away = -previous.vx;
  EXPECT_LE(tangential, away * std::tan(1.0472) + 1e-6);
  // Without the cone (the pushed mode's default) the slide is allowed: it goes on, changing by
  // no more than the acceleration limit toward the blend's target.
  in.previous = {0.0, 0.2, 0.0};
  const BlendOutput slide = run({}, in);
  EXPECT_NEAR(slide.command.vx, 0.0, 1e-6);
  EXPECT_GE(slide.command.vy, 0.2 - 0.3 * in.dt - 1e-9);
}

TEST_P(BlendCase, BackwardOff) {
  BlendConfig cfg;
  cfg.allow_backward = false;
  const auto out = run(cfg, free_input({-0.2, 0.0, 0.0}, {}));
  EXPECT_NEAR(out.command.vx, 0.0, 1e-9);
  EXPECT_EQ(out.active_constraint, ActiveConstraint::backward);
}

TEST_P(BlendCase, BackwardOffWhenReversedForbidsBasePlusX) {
  // A front-shoulder pusher stands in front: the person's "backward" is the base's +x.
  BlendConfig cfg;
  cfg.allow_backward = false;
  cfg.reversed = true;
  const auto forward = run(cfg, free_input({-0.2, 0.0, 0.0}, {}));  // toward the person's front
  EXPECT_LT(forward.command.vx, -1e-3);
  const auto backward = run(cfg, free_input({0.2, 0.0, 0.0}, {}));
  EXPECT_NEAR(backward.command.vx, 0.0, 1e-9);
  EXPECT_EQ(backward.active_constraint, ActiveConstraint::backward);
}

TEST_P(BlendCase, LateralOffStillAllowsASmallCorrectiveSlide) {
  BlendConfig cfg;
  cfg.allow_lateral = false;
  cfg.lateral_correction_mps = 0.05;
  // Already sliding at 0.05 m/s (so the acceleration limit does not bind first).
  const auto out = run(cfg, free_input({0.0, 0.2, 0.0}, {0.0, 0.05, 0.0}));
  EXPECT_LE(std::fabs(out.command.vy), 0.05 + 1e-9);
  EXPECT_EQ(out.active_constraint, ActiveConstraint::lateral);
}

TEST_P(BlendCase, LateralOffKeepsTurning) {
  // u*_y = 0.2 / 1.2 = 0.167 is removed; omega: u* = 0.5 / 1.2 -> 0.015 (yaw acceleration).
  BlendConfig cfg;
  cfg.allow_lateral = false;
  const auto out = run(cfg, free_input({0.0, 0.2, 0.5}, {}));
  EXPECT_NEAR(out.command.vy, 0.0, 1e-9);
  EXPECT_NEAR(out.command.omega, 0.015, 1e-7);
  EXPECT_EQ(out.active_constraint, ActiveConstraint::lateral);
}

TEST_P(BlendCase, GuardFactorLimits) {
  BlendInput in = free_input({0.35, 0.0, 0.0}, {0.175, 0.0, 0.0});
  in.speed_factor = 0.5;
  const auto out = run({}, in, Status::limited);
  EXPECT_NEAR(out.command.vx, 0.175, 1e-7);
  EXPECT_EQ(out.active_constraint, ActiveConstraint::speed);
}

TEST_P(BlendCase, MovingIntoTheStopDistanceGivesSafeStop) {
  // Moving at 0.3 m/s toward an obstacle already inside the stop distance: n . v <= 0 cannot be
  // reached in one cycle, so the base decelerates at the limit.
  BlendInput in = free_input({0.3, 0.0, 0.0}, {0.3, 0.0, 0.2});
  in.clearance_m = 0.05;
  in.obstacle_direction = {1.0, 0.0};
  const auto out = run({}, in, Status::collision_predicted);
  EXPECT_NEAR(out.command.vx, 0.294, 1e-12);
  EXPECT_NEAR(out.command.omega, 0.185, 1e-12);
  EXPECT_EQ(out.fallback, Fallback::safe_stop);
  EXPECT_EQ(out.active_constraint, ActiveConstraint::stop);
}

TEST_P(BlendCase, GuardDropBelowCurrentSpeedDecelerates) {
  BlendInput in = free_input({0.3, 0.0, 0.0}, {0.3, 0.0, 0.0});
  in.speed_factor = 0.2;  // 0.07 m/s cannot be reached from 0.3 in one cycle
  const auto out = run({}, in, Status::optimisation_failed);
  EXPECT_NEAR(out.command.vx, 0.294, 1e-12);
  EXPECT_EQ(out.fallback, Fallback::safe_stop);
}

TEST_P(BlendCase, InvalidInputStops) {
  BlendInput in = free_input({std::nan(""), 0.0, 0.0}, {0.1, 0.0, 0.0});
  const auto out = run({}, in, Status::optimisation_failed);
  EXPECT_NEAR(out.command.vx, 0.094, 1e-12);
  EXPECT_EQ(out.fallback, Fallback::safe_stop);
}

TEST_P(BlendCase, GuardFactorZeroHoldsStill) {
  // Both speed limits collapse to zero: a single admissible point (SLSQP gets equal bounds).
  BlendInput in = free_input({0.3, 0.1, 0.5}, {});
  in.speed_factor = 0.0;
  const auto out = run({}, in, Status::limited);
  EXPECT_TRUE(out.command.is_zero()) << out.command.vx << " " << out.command.vy << " " << out.command.omega;
  EXPECT_EQ(out.active_constraint, ActiveConstraint::speed);
}

INSTANTIATE_TEST_SUITE_P(Solvers, BlendCase, ::testing::Values(BlendSolver::exact, BlendSolver::slsqp),
                         [](const auto& p) { return p.param == BlendSolver::exact ? "exact" : "slsqp"; });

TEST(Blender, NotConfigured) {
  Blender b;
  BlendOutput out;
  EXPECT_EQ(b.blend(BlendInput{}, out), Status::not_configured);
  EXPECT_TRUE(out.command.is_zero());
}

// Where the exact answer keeps every rule it is SLSQP's optimum too: NLopt is not asked.
TEST(Blender, SlsqpIsNotAskedWhereTheExactAnswerKeepsEveryRule) {
  BlendConfig cfg;
  cfg.solver = BlendSolver::slsqp;
  cfg.max_evaluations = 1;
  cfg.footprint = {{0.2, -0.2}, {0.2, 0.2}, {-0.2, 0.2}, {-0.2, -0.2}};
  Blender b;
  ASSERT_EQ(b.configure(cfg), "");
  BlendInput in;
  in.intent = {0.3, 0.3, 0.0};
  in.clearance_m = kInf;
  BlendOutput out;
  EXPECT_EQ(b.blend(in, out), Status::ok);
  EXPECT_FALSE(out.slsqp_called);
  EXPECT_EQ(out.fallback, Fallback::none);
  EXPECT_NEAR(out.command.vx, 0.006 / std::sqrt(2.0), 1e-9);
}

TEST(Blender, ComplianceFallsTowardObstacles) {
  Blender b;
  ASSERT_EQ(b.configure({}), "");
  BlendInput in;
  in.obstacle_direction = {1.0, 0.0};
  double last = -1.0;
  for (double d = 0.0; d <= 3.0; d += 0.01) {
    in.clearance_m = d;
    BlendOutput out;
    b.blend(in, out);
    EXPECT_GE(out.compliance, last);
    last = out.compliance;
  }
  EXPECT_NEAR(last, 1.0, 1e-5);
}

TEST(BlendConfigCheck, NamesTheParameter) {
  EXPECT_EQ(check(BlendConfig{}), "");
  BlendConfig c;
  c.horizon_s = 0.5;
  EXPECT_NE(check(c).find("blend.horizon_s = 0.5"), std::string::npos) << check(c);
  c = {};
  c.smoothing_weight = -1.0;
  EXPECT_NE(check(c).find("blend.smoothing_weight = -1"), std::string::npos);
  c = {};
  c.stop_leave_angle_rad = 1.6;
  EXPECT_NE(check(c).find("blend.stop_leave_angle_rad = 1.6"), std::string::npos) << check(c);
  c = {};
  c.limits.max_speed = 2.0;
  EXPECT_NE(check(c).find("blend.limits.max_speed = 2"), std::string::npos);
  c = {};
  c.max_evaluations = 0;
  EXPECT_NE(check(c).find("blend.max_evaluations = 0"), std::string::npos);
  Blender b;
  EXPECT_NE(b.configure(c), "");
  EXPECT_FALSE(b.configured());
}

}  // namespace
}  // namespace walkmate
