// The control step never allocates: every operator new in this test binary is counted while the
// window is open, over thousands of steps with pushes, obstacles, faults and recoveries.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "loop_harness.hpp"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

using walkmate::testing::forward_push;
using walkmate::testing::Loop;

TEST(StepAllocations, TheStepNeverAllocates) {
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
