// update() must never allocate: counted with a replaced global operator new.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <limits>
#include <new>

#include "harness.hpp"

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
}  // namespace

void* operator new(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

using namespace walkmate;
using namespace walkmate::intent;
using walkmate::intent::test::Harness;

TEST(IntentRealtime, UpdateNeverAllocates) {
  Harness h;
  // Exercise every path: pushes, gestures, bumper, events overflowing the ring, invalid input.
  const JointSignals quiet = h.robot.signals();
  g_allocations = 0;
  g_counting = true;
  for (int k = 0; k < 2000; ++k) {
    h.robot.step(h.dt, h.push({k % 200 < 100 ? 15.0 : 0.0, (k % 400 < 200) ? 5.0 : -5.0}));
    ContactSensors c;
    c.head_front = c.head_rear = (k % 300) < 70;
    c.head_middle = (k % 50) < 3;
    c.bumpers[0] = k % 500 == 7;
    h.t += h.dt;
    const IntentOutput o = h.est.update(h.t, k % 333 == 0 ? JointSignals{} : h.robot.signals(), c);
    (void)o;
  }
  JointSignals bad = quiet;
  bad[JointId::hip_roll].sensed = std::numeric_limits<double>::infinity();
  (void)h.est.update(h.t + 0.02, bad, ContactSensors{});
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  // The counter itself works.
  g_counting = true;
  int* probe = new int(1);
  g_counting = false;
  delete probe;
  EXPECT_EQ(g_allocations.load(), 1);
}
