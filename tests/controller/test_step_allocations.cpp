// What the control step allocates, counted over thousands of steps with pushes, obstacles,
// faults and recoveries: with blend.solver = exact nothing (every malloc of the process is
// counted); with the default, SLSQP, exactly one malloc in each step whose blend asks NLopt
// (nlopt_optimize: SLSQP's work arrays, freed before it returns), and no operator new.
#include <gtest/gtest.h>

#include "blending/malloc_counter.hpp"
#include "support/sanitizer.hpp"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <new>

#include "loop_harness.hpp"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
// Counts only on the thread that sets it: with the planner on, its worker allocates by design.
thread_local bool t_counting = false;
}  // namespace

#if !WALKMATE_TEST_UNDER_SANITIZER  // the sanitizer owns the allocator (support/sanitizer.hpp)
void* operator new(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed) || t_counting) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#endif

using walkmate::testing::forward_push;
using walkmate::testing::Loop;

namespace {
walkmate::SharedControllerConfig with_solver(walkmate::BlendSolver solver) {
  walkmate::SharedControllerConfig c = Loop::defaults();
  c.blend.solver = solver;
  return c;
}

// 3000 steps toward a wall across the corridor, turning toward the side walls now and then
// (where the rotation-aware rule binds), with laser dropouts now and then; per step the
// mallocs of this thread, whether the blend ran (it reports its evaluations) and asked SLSQP.
struct WalkCount {
  long operator_new = 0, mallocs = 0, blends = 0, slsqp_calls = 0, steps_with_other_counts = 0;
};
WalkCount walk_toward_a_wall(walkmate::BlendSolver solver) {
  Loop loop(with_solver(solver), walkmate::testing::corridor_grid(3.0));
  for (int i = 0; i < 50; ++i) loop.step(forward_push(15.0));  // warm up
  WalkCount w;
  g_allocations = 0;
  g_counting = true;
  for (int i = 0; i < 3000; ++i) {
    loop.lasers_fresh = (i / 400) % 3 != 2;
    long step_mallocs = 0;
    {
      walkmate::test::MallocCounter counter;
      walkmate::body::Push push = forward_push(i % 500 < 400 ? 18.0 : 0.0);
      if (i % 500 < 400) push.force.y = (i / 250) % 2 == 0 ? 8.0 : -8.0;
      loop.step(push);
      step_mallocs = counter.count();
    }
    w.mallocs += step_mallocs;
    w.blends += loop.out.solver_evaluations > 0;
    w.slsqp_calls += loop.out.solver_slsqp_called;
    w.steps_with_other_counts += step_mallocs != (loop.out.solver_slsqp_called ? 1 : 0);
  }
  g_counting = false;
  w.operator_new = g_allocations.load();
  return w;
}
}  // namespace

TEST(StepAllocations, WithTheExactBlendTheStepNeverAllocates) {
  if (WALKMATE_TEST_UNDER_SANITIZER || !walkmate::test::kMallocCounterActive) {
    GTEST_SKIP() << "allocation counting is off under a sanitizer";
  }
  const WalkCount w = walk_toward_a_wall(walkmate::BlendSolver::exact);
  EXPECT_GT(w.blends, 1500);
  EXPECT_EQ(w.operator_new, 0);
  EXPECT_EQ(w.mallocs, 0);
  EXPECT_EQ(w.slsqp_calls, 0);
}

TEST(StepAllocations, WithTheSlsqpBlendTheStepMallocsOnlyInsideNlopt) {
  if (WALKMATE_TEST_UNDER_SANITIZER || !walkmate::test::kMallocCounterActive) {
    GTEST_SKIP() << "allocation counting is off under a sanitizer";
  }
  const WalkCount w = walk_toward_a_wall(walkmate::BlendSolver::slsqp);
  std::printf("3000 steps, %ld blends, %ld of them asked SLSQP: %ld mallocs, %ld operator new\n", w.blends,
              w.slsqp_calls, w.mallocs, w.operator_new);
  EXPECT_GT(w.blends, 1500);
  EXPECT_GT(w.slsqp_calls, 0);  // walking up to the wall, the pose rule cuts the exact answer off
  EXPECT_EQ(w.operator_new, 0);
  EXPECT_EQ(w.mallocs, w.slsqp_calls);
  EXPECT_EQ(w.steps_with_other_counts, 0);
}

// With the planner on and the front laser seeing an obstacle the map lacks, the step also fills
// the live-obstacle snapshot and hands it to the planner (decimated): still no operator new on
// the step's thread while the worker replans around it (the worker allocates by design).
TEST(StepAllocations, LiveObstaclesToThePlannerAllocateNothingOnTheStep) {
  if (WALKMATE_TEST_UNDER_SANITIZER) GTEST_SKIP() << "allocation counting is off under a sanitizer";
  Loop loop(Loop::defaults(), walkmate::testing::corridor_grid());
  walkmate::SharedControllerConfig c = Loop::defaults();
  c.use_planner = true;
  loop.controller.configure(c, walkmate::testing::corridor_grid());
  for (int i = 0; i < 60; ++i) loop.step(walkmate::body::Push{});  // calibration again
  loop.controller.set_locked(false);
  const auto step_with_obstacle = [&](int i) {
    loop.body.step(0.02, forward_push(i % 500 < 400 ? 18.0 : 0.0));
    loop.fill_inputs();
    // A 0.6 m wide object 1.5 m ahead (front laser, centre beams), moving a little so the
    // snapshot changes; the rest of the beams see nothing.
    auto& front = loop.in.sensors.lasers[0].value;
    for (int b = 5; b <= 9; ++b) front.ranges[static_cast<std::size_t>(b)] = static_cast<float>(1.5 + 0.1 * ((i / 25) % 3));
    loop.controller.step(loop.in, loop.out);
    loop.velocity = loop.out.command;
    loop.pose = walkmate::integrate(loop.pose, loop.velocity, 0.02);
    loop.now += 0.02;
  };
  for (int i = 0; i < 100; ++i) step_with_obstacle(i);  // warm up
  g_allocations = 0;
  t_counting = true;
  for (int i = 0; i < 2000; ++i) step_with_obstacle(i);
  t_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
}

// local_clearance.world_model = octomap keeps the mapping in the step (deterministic in simulated
// time, no hand-off latency), and OctoMap allocates its nodes and change-detection entries: the
// step allocates only while the world it sees changes. Standing in a still scene it allocates
// nothing; driving, the count per step is measured here (and printed).
TEST(StepAllocations, TheOctomapWorldModelAllocatesOnlyWhileTheSceneChanges) {
  if (WALKMATE_TEST_UNDER_SANITIZER) GTEST_SKIP() << "allocation counting is off under a sanitizer";
  walkmate::SharedControllerConfig c = Loop::defaults();
  c.clearance.world_model = walkmate::WorldModel::octomap;
  Loop loop(c, walkmate::testing::corridor_grid(3.0));
  for (int i = 0; i < 200; ++i) loop.step(forward_push(0.0));  // warm up, standing
  g_allocations = 0;
  t_counting = true;
  for (int i = 0; i < 1000; ++i) loop.step(forward_push(0.0));
  t_counting = false;
  EXPECT_EQ(g_allocations.load(), 0) << "standing still in a still scene";
  long total = 0, most = 0;
  int steps = 0;
  for (int i = 0; i < 1500; ++i) {
    g_allocations = 0;
    t_counting = true;
    loop.step(forward_push(18.0));
    t_counting = false;
    total += g_allocations.load();
    most = std::max(most, g_allocations.load());
    ++steps;
  }
  std::printf("octomap world model, driving: %.1f allocations per step on average, %ld at most (%d steps)\n",
              static_cast<double>(total) / steps, most, steps);
  EXPECT_GT(total, 0) << "driving into new cells makes nodes: the world model ran";
}
