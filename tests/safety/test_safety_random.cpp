// Randomized cycles through the safety layer: corrupted, stale, backwards and frozen inputs in
// any mix. The command is never NaN, never changes faster than the acceleration limits, never
// exceeds the (guarded) speed limits unless it is braking at the limit, and nothing allocates.
#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "blending/malloc_counter.hpp"  // the one allocation counter of this test executable
#include "safety/safety_fixture.hpp"
#include "walkmate/safety/safety_monitor.hpp"

namespace walkmate {
namespace {

TEST(SafetyRandom, InvariantsOverHalfAMillionCycles) {
  SafetyMonitor m;
  ASSERT_EQ(m.configure({}), "");
  const MotionLimits l = m.config().limits;
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  long stops = 0, violations = 0, allocations = 0;
  double now = 0.0;
  StepInput in = test::valid_input(now);
  for (int k = 0; k < 500000; ++k) {
    const double r = u(rng);
    if (r < 0.001) {
      now -= 0.05;  // backwards
    } else {
      now += r < 0.01 ? 0.3 : 0.02;
    }
    in = test::valid_input(now, k);
    const double c = u(rng);
    if (c < 0.01) in.sensors.lasers[k % 3].stamp = now - 1.0;
    else if (c < 0.02) in.joints.value[JointId::hip_pitch].sensed = nan;
    else if (c < 0.025) in.sensors.contacts.value.bumpers[0] = true;
    else if (c < 0.03) in.joints.value[JointId::knee_pitch].temperature = 55.0 + 20.0 * u(rng);
    else if (c < 0.035) in.base_velocity.stamp = nan;
    if (m.bumper_latched() && u(rng) < 0.05) m.reset_bumper_latch();
    const Twist2 proposed{u(rng) < 0.01 ? nan : 0.8 * (u(rng) - 0.3), 0.4 * (u(rng) - 0.5), 3.0 * (u(rng) - 0.5)};
    const double clearance = u(rng) < 0.1 ? 0.05 : 1.0;
    const Vec2 dir{1.0, 0.0};
    const Twist2 before = m.last_command();
    SafetyVerdict v;
    Twist2 cmd;
    Status s;
    {
      test::MallocCounter counter;
      m.assess(in, v);
      s = m.apply(v, proposed, clearance, dir, cmd);
      allocations += counter.count();
    }
    const double dt = m.dt();
    stops += !is_ok(s);
    bool bad = !is_finite(cmd);
    bad = bad || norm(cmd.linear() - before.linear()) > l.max_accel * dt + 1e-12;
    bad = bad || std::fabs(cmd.omega - before.omega) > l.max_alpha * dt + 1e-12;
    const bool braking = cmd.speed() <= std::max(0.0, before.speed() - l.max_accel * dt) + 1e-12;
    bad = bad || (cmd.speed() > l.max_speed * v.speed_factor + 1e-12 && !braking);
    // Inside the stop distance the base never gains speed toward the obstacle.
    bad = bad || (clearance < 0.1 && cmd.vx > 0.0 && cmd.vx > before.vx + 1e-12);
    if (!is_ok(s)) bad = bad || cmd.speed() > before.speed() + 1e-12;  // a stop never speeds up
    violations += bad;
  }
  EXPECT_EQ(violations, 0);
  // The sanitizer owns malloc there and nothing is counted; the invariants above still run.
  if (test::kMallocCounterActive) {
    EXPECT_EQ(allocations, 0);
  }
  EXPECT_GT(stops, 1000);
  std::printf("safety: 500000 cycles, %.2f%% stop cycles\n", 100.0 * static_cast<double>(stops) / 500000.0);
}

}  // namespace
}  // namespace walkmate
