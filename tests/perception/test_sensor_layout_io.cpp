// config/pepper_sensors.yaml is Pepper's layout, and the loader is strict.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "walkmate/core/error.hpp"
#include "walkmate/perception/sensor_layout_io.hpp"

namespace walkmate {
namespace {

const std::string kPepperYaml = WALKMATE_SOURCE_DIR "/config/pepper_sensors.yaml";

void expect_pose_eq(const Pose2& a, const Pose2& b, const std::string& what) {
  EXPECT_EQ(a.x, b.x) << what;
  EXPECT_EQ(a.y, b.y) << what;
  EXPECT_EQ(a.yaw, b.yaw) << what;
}

TEST(SensorLayoutIo, PepperFileEqualsBuiltInLayout) {
  const SensorLayout file = load_sensor_layout(kPepperYaml);
  const SensorLayout built = pepper_sensor_layout();
  EXPECT_EQ(file.band_min_z_m, built.band_min_z_m);
  EXPECT_EQ(file.band_max_z_m, built.band_max_z_m);
  ASSERT_EQ(file.lasers.size(), built.lasers.size());
  for (std::size_t i = 0; i < built.lasers.size(); ++i) {
    const LaserSpec &a = file.lasers[i], &b = built.lasers[i];
    EXPECT_EQ(a.name, b.name);
    expect_pose_eq(a.base_T_sensor, b.base_T_sensor, b.name);
    EXPECT_EQ(a.height_m, b.height_m) << b.name;
    EXPECT_EQ(a.beam_count, b.beam_count) << b.name;
    EXPECT_EQ(a.fov_rad, b.fov_rad) << b.name;
    EXPECT_EQ(a.range_min_m, b.range_min_m) << b.name;
    EXPECT_EQ(a.range_max_m, b.range_max_m) << b.name;
    EXPECT_EQ(a.rate_hz, b.rate_hz) << b.name;
    EXPECT_EQ(a.noise_std_m, b.noise_std_m) << b.name;
  }
  ASSERT_EQ(file.sonars.size(), built.sonars.size());
  for (std::size_t i = 0; i < built.sonars.size(); ++i) {
    const SonarSpec &a = file.sonars[i], &b = built.sonars[i];
    EXPECT_EQ(a.name, b.name);
    expect_pose_eq(a.base_T_sensor, b.base_T_sensor, b.name);
    EXPECT_EQ(a.height_m, b.height_m) << b.name;
    EXPECT_EQ(a.cone_rad, b.cone_rad) << b.name;
    EXPECT_EQ(a.range_min_m, b.range_min_m) << b.name;
    EXPECT_EQ(a.range_max_m, b.range_max_m) << b.name;
    EXPECT_EQ(a.rate_hz, b.rate_hz) << b.name;
    EXPECT_EQ(a.noise_std_m, b.noise_std_m) << b.name;
  }
  ASSERT_EQ(file.infrared.size(), built.infrared.size());
  for (std::size_t i = 0; i < built.infrared.size(); ++i) {
    EXPECT_EQ(file.infrared[i].name, built.infrared[i].name);
    expect_pose_eq(file.infrared[i].base_T_sensor, built.infrared[i].base_T_sensor, built.infrared[i].name);
    EXPECT_EQ(file.infrared[i].height_m, built.infrared[i].height_m);
    EXPECT_EQ(file.infrared[i].range_m, built.infrared[i].range_m);
  }
  ASSERT_EQ(file.bumpers.size(), built.bumpers.size());
  for (std::size_t i = 0; i < built.bumpers.size(); ++i) {
    EXPECT_EQ(file.bumpers[i].name, built.bumpers[i].name);
    expect_pose_eq(file.bumpers[i].base_T_sensor, built.bumpers[i].base_T_sensor, built.bumpers[i].name);
    EXPECT_EQ(file.bumpers[i].height_m, built.bumpers[i].height_m);
  }
}

class SensorLayoutBadFile : public ::testing::Test {
 protected:
  std::string write(const std::string& text) {
    const std::string path = ::testing::TempDir() + "/walkmate_sensors_" +
                             ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".yaml";
    std::ofstream(path) << text;
    return path;
  }
  // Loads and returns the InputError's message (fails the test if nothing is thrown).
  std::string error_of(const std::string& text, std::string* key = nullptr) {
    const std::string path = write(text);
    try {
      load_sensor_layout(path);
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path);
      if (key) *key = e.key();
      return e.what();
    }
    ADD_FAILURE() << "no InputError for:\n" << text;
    return "";
  }
};

TEST_F(SensorLayoutBadFile, UnknownKeyIsNamed) {
  std::string key;
  const std::string msg = error_of("lasers:\n  - name: a\n    pose: {x: 0, y: 0, yaw: 0}\n    beams: 15\n", &key);
  EXPECT_EQ(key, "lasers[0].beams") << msg;
}

TEST_F(SensorLayoutBadFile, WrongTypeNamesKeyAndValue) {
  std::string key;
  const std::string msg = error_of("sonars:\n  - name: s\n    pose: {x: 0, y: 0, yaw: 0}\n    range_max: far\n", &key);
  EXPECT_EQ(key, "sonars[0].range_max");
  EXPECT_NE(msg.find("far"), std::string::npos) << msg;
}

TEST_F(SensorLayoutBadFile, OutOfRangeBeamCount) {
  std::string key;
  error_of("lasers:\n  - name: a\n    pose: {x: 0, y: 0, yaw: 0}\n    beam_count: 65\n", &key);
  EXPECT_EQ(key, "lasers[0].beam_count");
}

TEST_F(SensorLayoutBadFile, MissingPose) {
  std::string key;
  error_of("bumpers:\n  - name: b\n    height: 0.07\n", &key);
  EXPECT_EQ(key, "bumpers[0].pose");
}

TEST_F(SensorLayoutBadFile, CrossFieldRuleFromCheck) {
  // range_min above range_max passes the per-field ranges; check() catches it.
  const std::string msg =
      error_of("lasers:\n  - name: a\n    pose: {x: 0, y: 0, yaw: 0}\n    range_min: 4.0\n    range_max: 3.0\n");
  EXPECT_NE(msg.find("lasers[0].range_min"), std::string::npos) << msg;
}

TEST_F(SensorLayoutBadFile, TooManySonars) {
  std::string text = "sonars:\n";
  for (int i = 0; i < 5; ++i) text += "  - {name: s" + std::to_string(i) + ", pose: {x: 0, y: 0, yaw: 0}}\n";
  const std::string msg = error_of(text);
  EXPECT_NE(msg.find("sonars"), std::string::npos) << msg;
}

TEST_F(SensorLayoutBadFile, MissingFileIsNamed) {
  try {
    load_sensor_layout("/nonexistent/sensors.yaml");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/sensors.yaml");
  }
}

TEST(SensorLayoutIo, DefaultsApplyToOmittedFields) {
  const std::string path = ::testing::TempDir() + "/walkmate_sensors_defaults.yaml";
  std::ofstream(path) << "lasers:\n  - name: a\n    pose: {x: 0.1, y: 0, yaw: 0}\n";
  const SensorLayout l = load_sensor_layout(path);
  ASSERT_EQ(l.lasers.size(), 1u);
  EXPECT_EQ(l.lasers[0].beam_count, LaserSpec{}.beam_count);
  EXPECT_EQ(l.lasers[0].range_max_m, LaserSpec{}.range_max_m);
  EXPECT_TRUE(l.sonars.empty());
}

}  // namespace
}  // namespace walkmate
