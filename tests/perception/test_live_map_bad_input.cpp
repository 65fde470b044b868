// Bad input is rejected with a Status, counted per reason, and never touches the map.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "perception/live_map_fixture.hpp"
#include "walkmate/core/error.hpp"

namespace walkmate {
namespace {

constexpr float kNaNf = std::numeric_limits<float>::quiet_NaN();
constexpr float kInff = std::numeric_limits<float>::infinity();

LaserFrame frame(float r) {
  LaserFrame f;
  f.beam_count = 15;
  for (int i = 0; i < 15; ++i) f.ranges[static_cast<std::size_t>(i)] = r;
  return f;
}

// A map with some content, and its projection to compare against after the bad input.
struct Baseline {
  LiveMap map = test::pepper_map();
  OccupancyGrid grid;
  std::size_t leaves = 0;
  Baseline() {
    EXPECT_EQ(map.insert_laser(0, stamped(1.0, frame(2.0f)), Pose2{}), Status::ok);
    EXPECT_EQ(map.insert_sonar(0, stamped(1.0, SonarReading{1.2f}), Pose2{}), Status::ok);
    map.project(grid);
    leaves = map.leaf_count();
  }
  void expect_untouched() {
    EXPECT_EQ(map.leaf_count(), leaves);
    OccupancyGrid again(grid.width(), grid.height(), grid.resolution(), grid.map_T_grid());
    map.project(again);
    EXPECT_EQ(again.cells(), grid.cells());
  }
};

TEST(LiveMapBadInput, NaNRange) {
  Baseline b;
  LaserFrame f = frame(2.0f);
  f.ranges[3] = kNaNf;
  EXPECT_EQ(b.map.insert_laser(0, stamped(2.0, f), Pose2{}), Status::input_invalid_laser);
  EXPECT_EQ(b.map.rejected_counts()[RejectReason::range_nan], 1u);
  EXPECT_EQ(b.map.rejected_counts().total(), 1u);
  b.expect_untouched();
}

TEST(LiveMapBadInput, NegativeAndMinusInfinityRanges) {
  Baseline b;
  LaserFrame f = frame(2.0f);
  f.ranges[14] = -0.5f;
  EXPECT_EQ(b.map.insert_laser(0, stamped(2.0, f), Pose2{}), Status::input_invalid_laser);
  f.ranges[14] = -kInff;
  EXPECT_EQ(b.map.insert_laser(0, stamped(2.1, f), Pose2{}), Status::input_invalid_laser);
  EXPECT_EQ(b.map.rejected_counts()[RejectReason::range_negative], 2u);
  b.expect_untouched();
  // +inf is "no return", not an error.
  f.ranges[14] = kInff;
  EXPECT_EQ(b.map.insert_laser(0, stamped(2.2, f), Pose2{}), Status::ok);
}

TEST(LiveMapBadInput, WrongBeamCount) {
  Baseline b;
  LaserFrame f = frame(2.0f);
  f.beam_count = 14;
  EXPECT_EQ(b.map.insert_laser(0, stamped(2.0, f), Pose2{}), Status::input_invalid_laser);
  f.beam_count = 0;
  EXPECT_EQ(b.map.insert_laser(1, stamped(2.0, f), Pose2{}), Status::input_invalid_laser);
  EXPECT_EQ(b.map.rejected_counts()[RejectReason::beam_count], 2u);
  b.expect_untouched();
}

TEST(LiveMapBadInput, TimeGoingBackwardsPerSource) {
  Baseline b;
  EXPECT_EQ(b.map.insert_laser(0, stamped(0.5, frame(1.0f)), Pose2{}), Status::input_invalid_time);
  EXPECT_EQ(b.map.insert_sonar(0, stamped(0.9, SonarReading{0.5f}), Pose2{}), Status::input_invalid_time);
  EXPECT_EQ(b.map.insert_laser(0, stamped(std::numeric_limits<double>::infinity(), frame(1.0f)), Pose2{}),
            Status::input_invalid_time);
  EXPECT_EQ(b.map.rejected_counts()[RejectReason::time_backwards], 2u);
  EXPECT_EQ(b.map.rejected_counts()[RejectReason::time_not_finite], 1u);
  b.expect_untouched();
  // Each source keeps its own clock: laser 1 has not reported yet, so an early stamp is fine.
  EXPECT_EQ(b.map.insert_laser(1, stamped(0.5, frame(1.0f)), Pose2{}), Status::ok);
}

TEST(LiveMapBadInput, NonFinitePose) {
  Baseline b;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(b.map.insert_laser(0, stamped(2.0, frame(1.0f)), Pose2{nan, 0, 0}), Status::input_invalid_odometry);
  EXPECT_EQ(b.map.insert_sonar(0, stamped(2.0, SonarReading{0.5f}), Pose2{0, 0, std::numeric_limits<double>::infinity()}),
            Status::input_invalid_odometry);
  ContactSensors c;
  c.bumpers[0] = true;
  EXPECT_EQ(b.map.insert_contacts(stamped(2.0, c), Pose2{0, nan, 0}), Status::input_invalid_odometry);
  ScanView v;
  std::vector<float> r(10, 1.0f);
  v.ranges = r.data();
  v.count = 10;
  v.map_T_sensor = Pose2{0, 0, nan};
  EXPECT_EQ(b.map.insert_scan(v, 2.0), Status::input_invalid_odometry);
  EXPECT_EQ(b.map.rejected_counts()[RejectReason::pose_not_finite], 4u);
  b.expect_untouched();
}

TEST(LiveMapBadInput, InvalidSonar) {
  Baseline b;
  EXPECT_EQ(b.map.insert_sonar(0, stamped(2.0, SonarReading{kNaNf}), Pose2{}), Status::input_invalid_sonar);
  EXPECT_EQ(b.map.insert_sonar(0, stamped(2.1, SonarReading{-1.0f}), Pose2{}), Status::input_invalid_sonar);
  EXPECT_EQ(b.map.insert_sonar(7, stamped(2.2, SonarReading{1.0f}), Pose2{}), Status::input_invalid_sonar);
  EXPECT_EQ(b.map.rejected_counts()[RejectReason::sonar_invalid], 2u);
  EXPECT_EQ(b.map.rejected_counts()[RejectReason::sensor_index], 1u);
  b.expect_untouched();
}

TEST(LiveMapBadInput, WholeFrameReportsFirstFaultButKeepsValidSources) {
  LiveMap m = test::pepper_map();
  SensorFrame f;
  f.lasers[0] = stamped(0.0, frame(2.0f));
  LaserFrame bad = frame(2.0f);
  bad.ranges[0] = kNaNf;
  f.lasers[1] = stamped(0.0, bad);
  EXPECT_EQ(m.insert(f, Pose2{}), Status::input_invalid_laser);
  EXPECT_EQ(m.rejected_counts().total(), 1u);
  EXPECT_EQ(m.live_cell(pepper_sensor_layout().lasers[0].base_T_sensor.transform(Vec2{2.01, 0.0}), test::kLaserZ),
            Cell::occupied);
}

TEST(LiveMapBadInput, NoSuchLaser) {
  Baseline b;
  EXPECT_EQ(b.map.insert_laser(3, stamped(2.0, frame(1.0f)), Pose2{}), Status::input_invalid_laser);
  EXPECT_EQ(b.map.insert_laser(-1, stamped(2.0, frame(1.0f)), Pose2{}), Status::input_invalid_laser);
  EXPECT_EQ(b.map.rejected_counts()[RejectReason::sensor_index], 2u);
  b.expect_untouched();
}

TEST(LiveMapBadInput, NotConfigured) {
  LiveMap m;
  EXPECT_EQ(m.insert_laser(0, stamped(0.0, frame(1.0f)), Pose2{}), Status::not_configured);
}

TEST(PerceptionConfigCheck, NamesKeyAndValue) {
  PerceptionConfig c;
  EXPECT_EQ(check(c), "");
  c.free_thresh = 0.6;
  EXPECT_NE(check(c).find("perception.free_thresh = 0.6"), std::string::npos) << check(c);
  c = PerceptionConfig{};
  c.resolution_m = -1;
  EXPECT_NE(check(c).find("perception.resolution"), std::string::npos);
  LiveMap m;
  EXPECT_THROW(m.configure(c, pepper_sensor_layout()), InputError);
}

}  // namespace
}  // namespace walkmate
