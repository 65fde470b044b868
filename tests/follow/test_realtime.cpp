// The per-frame path (detection, tracking, target, follow law) never allocates: the global
// allocation functions of this test executable count calls while a flag is up.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "follow/scan_sim.hpp"
#include "walkmate/follow/follower.hpp"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  if (g_counting.load()) g_allocations.fetch_add(1);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
// The nothrow forms too (std::stable_sort's temporary buffer uses them): otherwise the runtime's
// nothrow new pairs with the free() below, which ASan reports as alloc-dealloc-mismatch.
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  if (g_counting.load()) g_allocations.fetch_add(1);
  return std::malloc(n == 0 ? 1 : n);
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace walkmate {
namespace {

TEST(FollowRealtime, StepDoesNotAllocate) {
  const SensorLayout layout = pepper_sensor_layout();
  Follower follower;
  follower.configure(layout, FollowerConfig{});
  std::mt19937 rng(5);
  // Prepare the frames first (the scan simulator allocates), then run the steps counting.
  std::vector<SensorFrame> frames;
  for (int k = 0; k < 40; ++k) {
    const double t = 0.15 * k;
    test::Scene scene;
    test::add_legs(scene, {-0.42 + 0.3 * t, -0.91}, {0.3, 0.0}, t);
    test::add_legs(scene, {1.5, 0.3 - 0.2 * t}, {0.0, -0.2}, t);
    scene.walls.push_back({{-3.0, 2.0}, {6.0, 2.0}});
    SensorFrame f;
    test::fill_frame(f, layout, Pose2{0.3 * t, 0.0, 0.0}, scene, t, &rng, 0.01);
    frames.push_back(f);
  }
  Stamped<PersonObservation> cam;
  Twist2 u;
  // The counter itself works.
  g_allocations = 0;
  g_counting = true;
  auto* probe = new std::vector<int>(3);
  g_counting = false;
  delete probe;
  ASSERT_GE(g_allocations.load(), 1);
  g_allocations = 0;
  g_counting = true;
  int steps = 0;
  for (int k = 0; k < 40; ++k) {
    for (int j = 0; j < 7; ++j) {
      const double t = 0.15 * k + 0.02 * j;
      if (k == 4 && j == 0) follower.designate_nearest_behind(Pose2{0.3 * t, 0.0, 0.0}, t);
      cam = stamped(t, PersonObservation{{-0.42 + 0.3 * t, -0.91}, {0.3, 0.0}, 0.8});
      (void)follower.step(t, Pose2{0.3 * t, 0.0, 0.0}, frames[static_cast<std::size_t>(k)], cam, u);
      ++steps;
    }
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0) << "over " << steps << " steps";
  EXPECT_NE(follower.target().state(), TargetState::none);
  EXPECT_GT(follower.tracker().count(), 0);
}

}  // namespace
}  // namespace walkmate
