// Each sensor model of the live map, on Pepper's layout.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "perception/live_map_fixture.hpp"

namespace walkmate {
namespace {

using test::kLaserZ;

const SensorLayout kPepper = pepper_sensor_layout();

LaserFrame uniform_frame(float r) {
  LaserFrame f;
  f.beam_count = 15;
  for (int i = 0; i < 15; ++i) f.ranges[static_cast<std::size_t>(i)] = r;
  return f;
}

// Point at distance d along beam i of the front laser, for a robot at the origin facing +x.
Vec2 front_beam_point(int i, double d) {
  const LaserSpec& s = kPepper.lasers[0];
  const double a = s.beam_angle(i);
  return s.base_T_sensor.position() + Vec2{d * std::cos(a), d * std::sin(a)};
}

TEST(LiveMapLaser, CarvesFreeAndMarksEnd) {
  LiveMap m = test::pepper_map();
  for (int k = 0; k < 3; ++k) {
    ASSERT_EQ(m.insert_laser(0, stamped(0.15 * k, uniform_frame(2.0f)), Pose2{}), Status::ok);
  }
  for (int i : {0, 7, 14}) {
    EXPECT_EQ(m.live_cell(front_beam_point(i, 2.0 + 0.01), kLaserZ), Cell::occupied) << "beam " << i;
    EXPECT_EQ(m.live_cell(front_beam_point(i, 1.0), kLaserZ), Cell::free) << "beam " << i;
    EXPECT_EQ(m.live_cell(front_beam_point(i, 2.5), kLaserZ), Cell::unknown) << "beam " << i;
  }
  // Other heights are not touched by a planar laser.
  EXPECT_EQ(m.live_cell(front_beam_point(7, 1.0), 0.3), Cell::unknown);
  // The projection sees the same.
  OccupancyGrid g;
  m.project(g);
  EXPECT_EQ(g.at_world(front_beam_point(7, 2.01)), Cell::occupied);
  EXPECT_EQ(g.at_world(front_beam_point(7, 1.0)), Cell::free);
}

TEST(LiveMapLaser, OneHitIsOccupiedOneMissIsNotYetFree) {
  LiveMap m = test::pepper_map();
  ASSERT_EQ(m.insert_laser(0, stamped(0.0, uniform_frame(2.0f)), Pose2{}), Status::ok);
  EXPECT_EQ(m.live_cell(front_beam_point(7, 2.01), kLaserZ), Cell::occupied);
  EXPECT_NEAR(m.live_probability(front_beam_point(7, 1.0), kLaserZ), 0.4, 1e-3);
  EXPECT_EQ(m.live_cell(front_beam_point(7, 1.0), kLaserZ), Cell::unknown);
}

TEST(LiveMapLaser, NoReturnCarvesToMaxRangeAndMarksNothing) {
  for (float r : {std::numeric_limits<float>::infinity(), 3.0f, 7.0f}) {
    LiveMap m = test::pepper_map();
    for (int k = 0; k < 3; ++k) ASSERT_EQ(m.insert_laser(0, stamped(0.2 * k, uniform_frame(r)), Pose2{}), Status::ok);
    EXPECT_EQ(m.live_cell(front_beam_point(7, 2.8), kLaserZ), Cell::free) << r;
    EXPECT_EQ(m.live_cell(front_beam_point(7, 3.2), kLaserZ), Cell::unknown) << r;
    OccupancyGrid g;
    m.project(g);
    EXPECT_EQ(g.count(Cell::occupied), 0u) << r;
    EXPECT_GT(g.count(Cell::free), 200u) << r;
  }
}

TEST(LiveMapLaser, BelowMinRangeSaysNothing) {
  LiveMap m = test::pepper_map();
  ASSERT_EQ(m.insert_laser(0, stamped(0.0, uniform_frame(0.05f)), Pose2{}), Status::ok);
  EXPECT_EQ(m.leaf_count(), 0u);
}

TEST(LiveMapLaser, SideLasersLookSideways) {
  LiveMap m = test::pepper_map();
  const Pose2 base{2.0, 1.0, 0.5};
  // A wall 1.5 m to the robot's left (in its frame): seen by the left laser only.
  const std::vector<test::Wall> walls{};
  const std::vector<test::Circle> post{{base.transform(Vec2{0.0, 1.2}), 0.3}};
  for (int k = 0; k < 2; ++k) {
    for (int l = 0; l < 3; ++l) {
      ASSERT_EQ(m.insert_laser(l, stamped(0.15 * k, test::laser_frame(kPepper, l, base, post, walls)), base), Status::ok);
    }
  }
  EXPECT_EQ(m.live_cell(base.transform(Vec2{0.0, 0.91}), kLaserZ), Cell::occupied);
  OccupancyGrid g;
  m.project(g);
  EXPECT_EQ(g.at_world(base.transform(Vec2{0.0, 0.91})), Cell::occupied);
  EXPECT_EQ(g.at_world(base.transform(Vec2{0.0, -0.9})), Cell::free);  // right laser, nothing there
}

TEST(LiveMapSonar, ConeIsFreeAndEchoArcIsWeakEvidence) {
  LiveMap m = test::pepper_map();
  const SonarSpec& s = kPepper.sonars[0];
  const double z = s.height_m;
  auto at = [&](double d, double a) { return s.base_T_sensor.position() + Vec2{d * std::cos(a), d * std::sin(a)}; };
  SonarReading echo;
  echo.range = 1.5f;
  ASSERT_EQ(m.insert_sonar(0, stamped(0.0, echo), Pose2{}), Status::ok);
  // One echo is not yet an obstacle: the cone does not say where on the arc it came from.
  const double p1 = m.live_probability(at(1.5, 0.0), z);
  EXPECT_GT(p1, 0.5);
  EXPECT_LT(p1, 0.65);
  for (int k = 1; k < 6; ++k) ASSERT_EQ(m.insert_sonar(0, stamped(0.1 * k, echo), Pose2{}), Status::ok);
  for (double a : {-0.4, 0.0, 0.4}) {
    EXPECT_EQ(m.live_cell(at(1.5, a), z), Cell::occupied) << a;
    EXPECT_EQ(m.live_cell(at(0.8, a), z), Cell::free) << a;
  }
  EXPECT_EQ(m.live_cell(at(2.0, 0.0), z), Cell::unknown);          // behind the echo
  EXPECT_EQ(m.live_cell(at(1.0, 0.8), z), Cell::unknown);          // outside the 60 deg cone
  EXPECT_EQ(m.live_cell(at(1.0, 0.0), test::kLaserZ), Cell::unknown);  // another height
}

TEST(LiveMapSonar, NoEchoCarvesTheConeToMaxRange) {
  LiveMap m = test::pepper_map();
  const SonarSpec& back = kPepper.sonars[1];
  const Pose2 base{0.0, 0.0, 0.0};
  for (int k = 0; k < 6; ++k) ASSERT_EQ(m.insert_sonar(1, stamped(0.1 * k, SonarReading{}), base), Status::ok);
  // The back sonar faces -x.
  EXPECT_EQ(m.live_cell(Vec2{back.base_T_sensor.x - 2.3, 0.0}, back.height_m), Cell::free);
  EXPECT_EQ(m.live_cell(Vec2{back.base_T_sensor.x - 2.7, 0.0}, back.height_m), Cell::unknown);
  OccupancyGrid g;
  m.project(g);
  EXPECT_EQ(g.count(Cell::occupied), 0u);
}

TEST(LiveMapContacts, BumperPressIsACertainObstacle) {
  LiveMap m = test::pepper_map();
  const Pose2 base{1.0, 2.0, kPi / 2};
  ContactSensors c;
  c.bumpers[0] = true;  // front-left
  ASSERT_EQ(m.insert_contacts(stamped(0.0, c), base), Status::ok);
  const BumperSpec& b = kPepper.bumpers[0];
  const Vec2 p = base.transform(b.base_T_sensor.transform(Vec2{0.025, 0.0}));
  EXPECT_EQ(m.live_cell(p, b.height_m), Cell::occupied);
  EXPECT_NEAR(m.live_probability(p, b.height_m), m.config().clamp_max, 1e-3);
  // The other bumpers report nothing.
  const Vec2 back = base.transform(kPepper.bumpers[2].base_T_sensor.transform(Vec2{0.025, 0.0}));
  EXPECT_LT(m.live_probability(back, 0.07), 0.0);
}

TEST(LiveMapContacts, InfraredFiresOnItsAxisAndSilentSpotCarves) {
  LiveMap m = test::pepper_map();
  const InfraredSpec& left = kPepper.infrared[0];
  const InfraredSpec& right = kPepper.infrared[1];
  ContactSensors c;
  c.infrared[0] = true;
  for (int k = 0; k < 2; ++k) ASSERT_EQ(m.insert_contacts(stamped(0.1 * k, c), Pose2{}), Status::ok);
  const Vec2 on_left = left.base_T_sensor.transform(Vec2{0.3, 0.0});
  const Vec2 on_right = right.base_T_sensor.transform(Vec2{0.3, 0.0});
  EXPECT_EQ(m.live_cell(on_left, left.height_m), Cell::occupied);
  EXPECT_EQ(m.live_cell(on_right, right.height_m), Cell::free);
  // Beyond the spot's range nothing is known.
  EXPECT_EQ(m.live_cell(left.base_T_sensor.transform(Vec2{0.7, 0.0}), left.height_m), Cell::unknown);
}

TEST(LiveMapFrame, InsertsOnlyNewStampsOfEachSource) {
  LiveMap m = test::pepper_map();
  SensorFrame f;
  for (int l = 0; l < 3; ++l) f.lasers[static_cast<std::size_t>(l)] = stamped(0.0, uniform_frame(2.0f));
  f.sonars[0] = stamped(0.0, SonarReading{});
  ASSERT_EQ(m.insert(f, Pose2{}), Status::ok);
  const double p = m.live_probability(front_beam_point(7, 1.0), kLaserZ);
  // The 50 Hz loop hands the same (not yet refreshed) laser frames again: no double counting.
  ASSERT_EQ(m.insert(f, Pose2{}), Status::ok);
  EXPECT_EQ(m.live_probability(front_beam_point(7, 1.0), kLaserZ), p);
  f.lasers[0].stamp = 0.15;
  ASSERT_EQ(m.insert(f, Pose2{}), Status::ok);
  EXPECT_LT(m.live_probability(front_beam_point(7, 1.0), kLaserZ), p);
}

TEST(LiveMapGenericScan, CarmenStyleBeamsOver180Degrees) {
  PerceptionConfig cfg;
  cfg.decay_time_s = 0.0;
  cfg.rolling_half_extent_m = 0.0;
  LiveMap m;
  SensorLayout layout;
  m.configure(cfg, layout);
  std::vector<float> ranges(360, 4.0f);
  ScanView v;
  v.map_T_sensor = Pose2{1.0, 1.0, 0.0};
  v.height_m = 0.2;
  v.angle_min = -kPi / 2;
  v.angle_increment = kPi / 360;
  v.ranges = ranges.data();
  v.count = 360;
  ASSERT_EQ(m.insert_scan(v, 0.0), Status::ok);
  ASSERT_EQ(m.insert_scan(v, 1.0), Status::ok);
  // A half circle of radius 4 in front (+x), free inside, nothing behind.
  EXPECT_EQ(m.live_cell(Vec2{5.01, 1.0}, 0.2), Cell::occupied);
  EXPECT_EQ(m.live_cell(Vec2{1.0 + 4.0 * std::sin(kPi / 360), 4.99}, 0.2), Cell::occupied);  // last beam, 89.5 deg
  EXPECT_EQ(m.live_cell(Vec2{3.0, 1.0}, 0.2), Cell::free);
  EXPECT_EQ(m.live_cell(Vec2{-1.0, 1.0}, 0.2), Cell::unknown);
}

}  // namespace
}  // namespace walkmate
