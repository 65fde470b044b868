// Proves that the real-time path allocates nothing: this test binary replaces the global
// operator new and counts calls around LocalClearanceMap::update() and every query.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>

#include "clearance/map_fixtures.hpp"
#include "walkmate/clearance/footprint_clearance.hpp"
#include "walkmate/clearance/local_clearance_map.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n > 0 ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n > 0 ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n > 0 ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n > 0 ? n : 1);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace walkmate {
namespace {

TEST(NoAllocation, CounterSeesAllocations) {
  const long before = g_allocations.load();
  auto* v = new std::vector<int>(100);
  delete v;
  EXPECT_GE(g_allocations.load() - before, 2);  // the counting itself works
}

TEST(NoAllocation, LocalClearanceMapUpdateAndQueriesAllocateNothing) {
  const OccupancyGrid g = test::load_map("intel_lab");
  const SensorLayout layout = pepper_sensor_layout();
  const Footprint fp;
  LocalClearanceMap local;
  local.configure(LocalClearanceConfig{}, fp, layout, &g);
  FootprintClearance global;
  global.configure(g, fp);
  // Inputs prepared before counting: a walk through free space with synthetic laser/sonar data.
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> range(0.2f, 3.5f);
  std::vector<Pose2> poses;
  std::vector<SensorFrame> frames;
  Pose2 p{10.0, 10.0, 0.3};
  while (g.at_world(p.position()) != Cell::free) p.x += 0.05;
  for (int k = 0; k < 100; ++k) {
    poses.push_back(integrate(p, Twist2{0.3, 0.0, 0.2}, 0.02 * k));
    SensorFrame f;
    for (std::size_t i = 0; i < layout.lasers.size(); ++i) {
      f.lasers[i].stamp = 0.02 * k;
      f.lasers[i].value.beam_count = layout.lasers[i].beam_count;
      for (int b = 0; b < layout.lasers[i].beam_count; ++b) f.lasers[i].value.ranges[static_cast<std::size_t>(b)] = range(rng);
    }
    f.sonars[0].stamp = 0.02 * k;
    f.sonars[0].value.range = range(rng);
    f.contacts.stamp = 0.02 * k;
    f.contacts.value.bumpers[0] = k % 10 == 0;
    frames.push_back(f);
  }
  double sink = 0.0;
  const long before = g_allocations.load();
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const Pose2& q = poses[k];
    const Status s = local.update(0.02 * static_cast<double>(k), q, frames[k]);
    sink += static_cast<double>(s);
    sink += local.clearance(q).distance;
    sink += local.in_collision(q) ? 1.0 : 0.0;
    sink += local.sweep(q, {1.0, 0.0}, DirectionFrame::base, 1.0).distance;
    Vec2 grad;
    sink += local.distance_and_gradient(q.position(), grad) + grad.x;
    sink += global.clearance(q).distance + global.sweep(q, {0.0, 1.0}, DirectionFrame::map, 1.0).distance;
    sink += global.in_collision(q) ? 1.0 : 0.0;
    sink += global.field().distance_and_gradient(q.position(), grad);
  }
  const long after = g_allocations.load();
  EXPECT_EQ(after - before, 0);
  EXPECT_TRUE(std::isfinite(sink));
  EXPECT_GT(local.live_cells(), 0);
}

}  // namespace
}  // namespace walkmate
