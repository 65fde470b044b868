#include <gtest/gtest.h>

#include <string>

#include "walkmate/control/planner_config.hpp"
#include "walkmate/core/error.hpp"

using namespace walkmate;

namespace {
std::string error_of(const std::string& text) {
  try {
    parse_planner_config(text, "walkmate.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(PlannerConfig, TheShippedExampleLoadsWithTheDocumentedDefaults) {
  const PlannerConfig c = load_planner_config(std::string(WALKMATE_SOURCE_DIR) + "/config/walkmate.yaml");
  const PlannerConfig d;
  EXPECT_DOUBLE_EQ(c.compliance.growth, d.compliance.growth);
  EXPECT_DOUBLE_EQ(c.compliance.midpoint_m, 1.0);
  EXPECT_DOUBLE_EQ(c.limits.max_speed, 0.35);
  EXPECT_DOUBLE_EQ(c.limits.max_accel, 0.3);
  EXPECT_DOUBLE_EQ(c.control.rate_hz, 50.0);
  EXPECT_DOUBLE_EQ(c.control.stop_zone_time_s, d.control.stop_zone_time_s);
  EXPECT_NE(c.patient_profile.find("config/patients/example.yaml"), std::string::npos) << c.patient_profile;
  EXPECT_NE(c.sensor_layout.find("config/pepper_sensors.yaml"), std::string::npos) << c.sensor_layout;
}

TEST(PlannerConfig, EmptyFileMeansDefaults) {
  const PlannerConfig c = parse_planner_config("", "empty.yaml");
  EXPECT_TRUE(check(c).empty());
  EXPECT_TRUE(c.sensor_layout.empty());
}

TEST(PlannerConfig, UnknownKeyIsNamed) {
  const std::string e = error_of("limits:\n  max_sped: 0.3\n");
  EXPECT_NE(e.find("walkmate.yaml:2:"), std::string::npos) << e;
  EXPECT_NE(e.find("limits.max_sped: unknown key"), std::string::npos) << e;
}

TEST(PlannerConfig, WrongTypeIsNamed) {
  const std::string e = error_of("control:\n  rate_hz: fifty\n");
  EXPECT_NE(e.find("control.rate_hz = 'fifty'"), std::string::npos) << e;
}

TEST(PlannerConfig, OutOfRangeValueIsNamed) {
  const std::string e = error_of("limits: {max_speed: 0.8}\n");
  EXPECT_NE(e.find("limits.max_speed = '0.8'"), std::string::npos) << e;
  EXPECT_NE(e.find("[0.01, 0.55]"), std::string::npos) << e;
  EXPECT_NE(error_of("sensor_layout: [a, b]\n").find("expected text"), std::string::npos);
  EXPECT_NE(error_of("control: {stop_zone_time_s: -1}\n").find("control.stop_zone_time_s = '-1'"), std::string::npos)
      << error_of("control: {stop_zone_time_s: -1}\n");
}

TEST(PlannerConfig, InvalidComplianceIsNamed) {
  const std::string e = error_of("compliance:\n  v: 0\n");
  EXPECT_NE(e.find("compliance.v"), std::string::npos) << e;
  EXPECT_NE(e.find("must be > 0"), std::string::npos) << e;
  EXPECT_NE(error_of("compliance: {upper: -1}\n").find("compliance.upper"), std::string::npos);
}
