// The control step never allocates: every operator new in this test binary is counted while the
// window is open, over thousands of steps with pushes, obstacles, faults and recoveries.
#include <gtest/gtest.h>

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

TEST(StepAllocations, TheStepNeverAllocates) {
  if (WALKMATE_TEST_UNDER_SANITIZER) GTEST_SKIP() << "allocation counting is off under a sanitizer";
  Loop loop(Loop::defaults(), walkmate::testing::corridor_grid(3.0));
  for (int i = 0; i < 50; ++i) loop.step(forward_push(15.0));  // warm up
  g_allocations = 0;
  g_counting = true;
  for (int i = 0; i < 3000; ++i) {
    loop.lasers_fresh = (i / 400) % 3 != 2;  // laser dropouts now and then
    loop.step(forward_push(i % 500 < 400 ? 18.0 : 0.0));
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
}

// With the planner on and the front laser seeing an obstacle the map lacks, the step also fills
// the live-obstacle snapshot and hands it to the planner (decimated): still nothing allocated on
// the step's thread while the worker replans around it.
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
