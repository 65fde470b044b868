// Proves that the real-time path allocates nothing: this test binary replaces the global
// operator new and counts calls around LocalClearanceMap::update() and every query.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <random>

#include <fcl/fcl.h>

#include "clearance/fcl_narrow_phase.hpp"
#include "clearance/fcl_prism.hpp"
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

// What FCL allocates per prism-cell pair, counted: fcl::distance() news libccd's two objects and
// fcl::Convex's support search a std::vector per call; EPA's bookkeeping allocates in contact.
// The step's narrow phase (GJK on stack objects, the support search without a vector) allocates
// nothing; only the fcl_epa option's contact depth does.
TEST(NoAllocation, FclNarrowPhaseAllocatesOnlyForEpaWhileFclDistanceAllocatesPerPair) {
  const Footprint fp;
  const clearance_detail::FclNarrowPhase gjk(fp, 0.05, 1.55, false), epa(fp, 0.05, 1.55, true);
  const clearance_detail::Box cell{0.0, 0.0, 0.05, 0.05};
  const Pose2 apart{0.6, 0.2, 0.3}, touching{0.1, 0.05, 0.3};
  const auto count = [](auto&& f) {
    const long before = g_allocations.load();
    f();
    return g_allocations.load() - before;
  };
  clearance_detail::PairResult pr;
  EXPECT_EQ(count([&] { gjk.pair(apart, cell, pr); }), 0);
  EXPECT_EQ(count([&] { gjk.pair(touching, cell, pr); }), 0);
  EXPECT_EQ(count([&] { epa.pair(apart, cell, pr); }), 0);
  const long epa_contact = count([&] { epa.pair(touching, cell, pr); });
  EXPECT_GT(epa_contact, 0);

  fcl::Transform3d tf_robot = fcl::Transform3d::Identity();
  tf_robot.linear() = Eigen::AngleAxisd(apart.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  tf_robot.translation() = Eigen::Vector3d(apart.x, apart.y, 0.0);
  fcl::Transform3d tf_cell = fcl::Transform3d::Identity();
  tf_cell.translation() = Eigen::Vector3d(0.025, 0.025, 0.2);
  const fcl::CollisionObjectd robot(clearance_detail::make_prism(fp), tf_robot);
  const fcl::CollisionObjectd column(std::make_shared<fcl::Boxd>(0.05, 0.05, 2.0 * gjk.column_half_height()), tf_cell);
  fcl::DistanceRequestd request(true, true);
  fcl::DistanceResultd result;
  fcl::distance(&robot, &column, request, result);  // first call: FCL's static function tables
  const long fcl_distance = count([&] {
    fcl::DistanceResultd r;
    fcl::distance(&robot, &column, request, r);
  });
  EXPECT_GE(fcl_distance, 2);
  std::printf("allocations per pair: fcl::distance %ld (separated), EPA in contact %ld, the step's GJK 0\n", fcl_distance,
              epa_contact);
}

}  // namespace
}  // namespace walkmate
