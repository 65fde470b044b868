#include <gtest/gtest.h>

#include <set>
#include <string>

#include "walkmate/core/sensor_data.hpp"
#include "walkmate/core/sensor_layout.hpp"
#include "walkmate/core/status.hpp"

using namespace walkmate;

TEST(Status, GroupsBySign) {
  EXPECT_TRUE(is_ok(Status::ok));
  EXPECT_TRUE(is_ok(Status::finished));
  EXPECT_FALSE(is_ok(Status::input_stale_laser));
  EXPECT_EQ(stage_of(Status::input_stale_laser), 1);
  EXPECT_EQ(stage_of(Status::bumper_latched), 2);
  EXPECT_EQ(stage_of(Status::perception_no_map), 3);
  EXPECT_EQ(stage_of(Status::planning_no_path), 4);
  EXPECT_EQ(stage_of(Status::optimisation_failed), 5);
  EXPECT_EQ(stage_of(Status::not_configured), 6);
  EXPECT_EQ(stage_of(Status::ok), 0);
}

TEST(Status, EveryCodeHasADistinctNameAndDescription) {
  std::set<std::string> names;
  for (int code = -700; code <= 100; ++code) {
    const auto s = static_cast<Status>(code);
    const std::string name = to_string(s);
    if (name == "unknown_status") continue;
    EXPECT_TRUE(names.insert(name).second) << name;
    EXPECT_STRNE(describe(s), "unknown status code") << name;
  }
  EXPECT_GE(names.size(), 25u);
  EXPECT_STREQ(to_string(static_cast<Status>(12345)), "unknown_status");
}

TEST(SensorLayout, PeppersLayoutIsValidAndMatchesThePlatformDoc) {
  const SensorLayout l = pepper_sensor_layout();
  EXPECT_TRUE(check(l).empty()) << check(l);
  ASSERT_EQ(l.lasers.size(), 3u);
  EXPECT_EQ(l.sonars.size(), 2u);
  EXPECT_EQ(l.infrared.size(), 2u);
  EXPECT_EQ(l.bumpers.size(), 3u);
  for (const LaserSpec& s : l.lasers) {
    EXPECT_EQ(s.beam_count, 15);
    EXPECT_NEAR(s.fov_rad, kPi / 3, 1e-12);
    // Beams are centred in their slices: first and last 2 deg inside the 60 deg edges.
    EXPECT_NEAR(s.beam_angle(0), -kPi / 6 + kPi / 90, 1e-12);
    EXPECT_NEAR(s.beam_angle(14), kPi / 6 - kPi / 90, 1e-12);
  }
  EXPECT_NEAR(l.lasers[1].base_T_sensor.yaw, 100.7 * kPi / 180, 1e-3);
  EXPECT_NEAR(l.lasers[2].base_T_sensor.yaw, -100.7 * kPi / 180, 1e-3);
}

TEST(SensorLayout, CheckNamesTheBadField) {
  SensorLayout l = pepper_sensor_layout();
  l.lasers[1].beam_count = 100;
  EXPECT_NE(check(l).find("sensors.lasers[1].beam_count"), std::string::npos);
  l = pepper_sensor_layout();
  l.sonars[0].range_max_m = -1;
  EXPECT_NE(check(l).find("sensors.sonars[0]"), std::string::npos);
  l = pepper_sensor_layout();
  l.lasers.resize(5);
  EXPECT_NE(check(l).find("at most 4 lasers"), std::string::npos);
}

TEST(SensorData, JointNamesAreNaoqiNames) {
  EXPECT_STREQ(to_string(JointId::knee_pitch), "KneePitch");
  EXPECT_STREQ(to_string(JointId::hip_roll), "HipRoll");
  JointSignals j;
  j[JointId::head_yaw].sensed = 0.2;
  EXPECT_DOUBLE_EQ(j.joints[3].sensed, 0.2);
}
