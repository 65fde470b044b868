// Does the real-time blend allocate? The exact solver must not. NLopt's SLSQP is measured:
// nlopt_optimize mallocs SLSQP's work arrays once on every call (and frees them): exactly one
// malloc per blend that asks NLopt, none in the others (the step's contract counts on that).
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "blending/malloc_counter.hpp"
#include "walkmate/blending/blender.hpp"
#include "walkmate/clearance/footprint.hpp"

namespace walkmate {
namespace {

BlendInput random_input(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), d(0.0, 2.0);
  BlendInput in;
  in.intent = {0.4 * u(rng), 0.4 * u(rng), u(rng)};
  in.corridor = {0.3 * u(rng), 0.2 * u(rng), 0.5 * u(rng)};
  in.corridor_valid = u(rng) > 0.0;
  in.previous = {0.2 * u(rng), 0.2 * u(rng), 0.5 * u(rng)};
  in.clearance_m = d(rng);
  in.obstacle_direction = normalized(Vec2{u(rng), u(rng)});
  return in;
}

TEST(BlendAllocation, CounterSeesAllocations) {
  if (!test::kMallocCounterActive) GTEST_SKIP() << "allocation counting is off under a sanitizer";
  test::MallocCounter counter;
  // Through a volatile function pointer so that the compiler cannot elide the pair.
  void* (*volatile allocate)(std::size_t) = std::malloc;
  void (*volatile release)(void*) = std::free;
  release(allocate(16));
  std::vector<int> v(100, 1);
  asm volatile("" : : "g"(v.data()) : "memory");
  EXPECT_EQ(counter.count(), 2);
}

TEST(BlendAllocation, ExactSolverNeverAllocates) {
  if (!test::kMallocCounterActive) GTEST_SKIP() << "allocation counting is off under a sanitizer";
  for (const bool lateral : {true, false}) {
    BlendConfig cfg;
    cfg.solver = BlendSolver::exact;
    cfg.allow_lateral = lateral;
    cfg.allow_backward = !lateral;
    cfg.accel_mode = lateral ? AccelMode::norm : AccelMode::per_axis;
    Blender b;
    ASSERT_EQ(b.configure(cfg), "");
    std::mt19937_64 rng(3);
    BlendOutput out;
    long fallbacks = 0;
    test::MallocCounter counter;
    for (int i = 0; i < 20000; ++i) {
      b.blend(random_input(rng), out);
      fallbacks += out.fallback != Fallback::none;
    }
    EXPECT_EQ(counter.count(), 0);
    EXPECT_GT(fallbacks, 0);  // the safe-stop path ran too, and did not allocate either
  }
}

TEST(BlendAllocation, NloptSlsqpAllocatesPerCall) {
  if (!test::kMallocCounterActive) GTEST_SKIP() << "allocation counting is off under a sanitizer";
  BlendConfig cfg;
  cfg.solver = BlendSolver::slsqp;
  cfg.footprint = pepper_shell_polygon();
  Blender b;
  ASSERT_EQ(b.configure(cfg), "");
  std::mt19937_64 rng(5);
  BlendOutput out;
  b.blend(random_input(rng), out);  // warm-up
  constexpr int kCalls = 20000;
  long asked = 0, other_counts = 0, total = 0;
  for (int i = 0; i < kCalls; ++i) {
    const BlendInput in = random_input(rng);
    long count = 0;
    {
      test::MallocCounter counter;
      b.blend(in, out);
      count = counter.count();
    }
    total += count;
    asked += out.slsqp_called;
    other_counts += count != (out.slsqp_called ? 1 : 0);
  }
  std::printf("nlopt_optimize (LD_SLSQP, 3 variables, 15 + 11 constraints) asked in %ld of %d blends: %ld mallocs\n",
              asked, kCalls, total);
  EXPECT_GT(asked, 100);
  EXPECT_EQ(total, asked);
  EXPECT_EQ(other_counts, 0);
}

}  // namespace
}  // namespace walkmate
