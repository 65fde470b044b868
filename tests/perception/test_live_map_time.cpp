// Time: live evidence decays (a person who walked away leaves no ghost), the prior stays; the
// rolling bounds keep the live map's memory bounded over a long session.
#include <gtest/gtest.h>

#include <cmath>

#include "perception/live_map_fixture.hpp"

namespace walkmate {
namespace {

using test::Circle;
using test::kLaserZ;
using test::Wall;

const SensorLayout kPepper = pepper_sensor_layout();

// Feeds the three lasers at 6.66 Hz from t0 for `seconds`, maintain() at 2 Hz.
double run_lasers(LiveMap& m, const Pose2& base, double t0, double seconds, const std::vector<Circle>& circles,
                  const std::vector<Wall>& walls) {
  const double dt = 1.0 / 6.66;
  double t = t0;
  double next_maintain = t0;
  for (; t < t0 + seconds; t += dt) {
    for (int l = 0; l < 3; ++l) {
      EXPECT_EQ(m.insert_laser(l, stamped(t, test::laser_frame(kPepper, l, base, circles, walls)), base), Status::ok);
    }
    if (t >= next_maintain) {
      m.maintain(t, base.position());
      next_maintain += 0.5;
    }
  }
  return t;
}

TEST(LiveMapDecay, PersonWhoLeavesTheViewIsForgottenWithinTheDecayTime) {
  const double decay = 4.0;
  LiveMap m = test::pepper_map(decay, 8.0);
  // The prior has a wall 2.5 m ahead; the person stands 1.2 m ahead.
  OccupancyGrid prior(200, 200, 0.05, Pose2{-5.0, -5.0, 0.0}, Cell::free);
  for (int r = 0; r < 200; ++r) prior.set(150, r, Cell::occupied);  // x in [2.5, 2.55)
  m.set_prior(prior);
  const Circle person{{1.2, 0.0}, 0.25};
  double t = run_lasers(m, Pose2{}, 0.0, 3.0, {person}, {});
  const Vec2 person_front{0.96, 0.0};
  ASSERT_EQ(m.live_cell(person_front, kLaserZ), Cell::occupied);
  OccupancyGrid g(200, 200, 0.05, Pose2{-5.0, -5.0, 0.0});
  m.project(g);
  ASSERT_EQ(g.at_world(person_front), Cell::occupied);
  // The robot turns its back (nothing sees that spot any more) while the person walks off.
  const Pose2 turned{0.0, 0.0, kPi};
  const double t_left = t;
  const std::vector<Wall> far_wall{{false, -2.0}};
  bool cleared = false;
  double cleared_after = -1.0;
  for (int i = 0; i < 30 && !cleared; ++i) {
    t = run_lasers(m, turned, t, 0.5, {}, far_wall);
    if (m.live_cell(person_front, kLaserZ) == Cell::unknown) {
      cleared = true;
      cleared_after = t - t_left;
    }
  }
  ASSERT_TRUE(cleared);
  EXPECT_LE(cleared_after, decay + 0.5);  // within the decay time (plus one maintenance period)
  EXPECT_GE(cleared_after, 0.5 * decay);  // and not instantly: evidence is kept a while
  m.project(g);
  EXPECT_NE(g.at_world(person_front), Cell::occupied);
  // The static prior is never decayed.
  EXPECT_EQ(g.at_world(Vec2{2.52, 1.0}), Cell::occupied);
}

TEST(LiveMapDecay, PersonWhoLeavesInViewIsCarvedAway) {
  LiveMap m = test::pepper_map(30.0, 8.0);  // long decay: carving must do it
  const std::vector<Wall> wall{{false, 2.78}};
  const Circle person{{1.2, 0.0}, 0.25};
  double t = run_lasers(m, Pose2{}, 0.0, 3.0, {person}, wall);
  const Vec2 person_front{0.96, 0.0};
  ASSERT_EQ(m.live_cell(person_front, kLaserZ), Cell::occupied);
  const double t_left = t;
  double cleared_after = -1.0;
  for (int i = 0; i < 20 && cleared_after < 0.0; ++i) {
    t = run_lasers(m, Pose2{}, t, 0.5, {}, wall);
    if (m.live_cell(person_front, kLaserZ) == Cell::free) cleared_after = t - t_left;
  }
  ASSERT_GT(cleared_after, 0.0);
  EXPECT_LE(cleared_after, 3.0);
  // The wall behind stays.
  EXPECT_EQ(m.live_cell(Vec2{2.79, 0.0}, kLaserZ), Cell::occupied);
}

TEST(LiveMapDecay, FreeSpaceAlsoReturnsToUnknown) {
  const double decay = 3.0;
  LiveMap m = test::pepper_map(decay, 0.0);
  run_lasers(m, Pose2{}, 0.0, 2.0, {}, {{false, 2.5}});
  ASSERT_EQ(m.live_cell(Vec2{1.0, 0.0}, kLaserZ), Cell::free);
  const std::size_t before = m.leaf_count();
  // Nothing new comes in; maintenance alone.
  for (double t = 2.5; t <= 2.0 + decay + 0.01; t += 0.5) m.maintain(t, Vec2{});
  EXPECT_EQ(m.live_cell(Vec2{1.0, 0.0}, kLaserZ), Cell::unknown);
  for (double t = 5.5; t <= 20.0; t += 0.5) m.maintain(t, Vec2{});
  EXPECT_LT(m.leaf_count(), before / 10 + 1);  // forgotten cells are deleted, not kept
}

TEST(LiveMapRolling, MemoryStaysBoundedOnALongWalk) {
  const double half = 4.0;
  LiveMap m = test::pepper_map(10.0, half);
  // A 1.6 m wide corridor along +x; the robot walks 120 m at 0.35 m/s (about 6 minutes).
  const std::vector<Wall> walls{{true, 0.8}, {true, -0.8}};
  std::size_t bytes_at_40 = 0, max_bytes_after_40 = 0;
  double t = 0.0;
  for (double x = 0.0; x <= 120.0; x += 0.35 / 6.66) {
    const Pose2 base{x, 0.0, 0.0};
    for (int l = 0; l < 3; ++l) {
      ASSERT_EQ(m.insert_laser(l, stamped(t, test::laser_frame(kPepper, l, base, {}, walls)), base), Status::ok);
    }
    if (std::fmod(t, 0.5) < 1.0 / 6.66) m.maintain(t, base.position());
    if (x >= 40.0 && bytes_at_40 == 0) bytes_at_40 = m.memory_bytes();
    if (x > 40.0) max_bytes_after_40 = std::max(max_bytes_after_40, m.memory_bytes());
    t += 1.0 / 6.66;
  }
  m.maintain(t, Vec2{120.0, 0.0});
  ASSERT_GT(bytes_at_40, 0u);
  EXPECT_LT(max_bytes_after_40, bytes_at_40 * 3 / 2);
  // Nothing is left far behind the robot.
  OccupancyGrid g;
  m.project(g);
  const Vec2 lo = g.map_T_grid().position();
  EXPECT_GT(lo.x, 120.0 - half - 0.2);
  EXPECT_EQ(m.live_cell(Vec2{100.0, 0.79}, kLaserZ), Cell::unknown);
  EXPECT_EQ(m.live_cell(Vec2{119.0, 0.81}, kLaserZ), Cell::occupied);
}

}  // namespace
}  // namespace walkmate
