// Patient profiles: the shipped examples load; every bad key, type or value is named.
#include <gtest/gtest.h>

#include <string>

#include "walkmate/core/error.hpp"
#include "walkmate/intent/intent_config.hpp"
#include "walkmate/intent/patient_profile.hpp"

using namespace walkmate;
using namespace walkmate::intent;

namespace {
std::string error_of(const std::string& text) {
  try {
    parse_patient_profile(text, "p.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(PatientProfile, ExampleFilesLoad) {
  const std::string dir = std::string(WALKMATE_SOURCE_DIR) + "/config/patients/";
  const PatientProfile p = load_patient_profile(dir + "example.yaml");
  EXPECT_EQ(p.name, "example");
  EXPECT_EQ(p.contact, ContactPoint::back);
  EXPECT_FALSE(p.reversed);
  EXPECT_FALSE(p.backward);
  EXPECT_EQ(p.east_west, EastWest::rotation);
  EXPECT_TRUE(p.inputs[0].enabled && p.inputs[1].enabled && p.inputs[2].enabled);
  EXPECT_FALSE(p.inputs[3].enabled || p.inputs[4].enabled);
  const PatientProfile n = load_patient_profile(dir + "neck_hemiplegic.yaml");
  EXPECT_EQ(n.contact, ContactPoint::neck);
  // Forward from the knee and hip pitch, sideways from the hip roll (not the head joints).
  EXPECT_TRUE(n.inputs[static_cast<int>(JointId::knee_pitch)].enabled);
  EXPECT_TRUE(n.inputs[static_cast<int>(JointId::hip_pitch)].enabled);
  EXPECT_TRUE(n.inputs[static_cast<int>(JointId::hip_roll)].enabled);
  EXPECT_FALSE(n.inputs[static_cast<int>(JointId::head_pitch)].enabled);
  EXPECT_FALSE(n.inputs[static_cast<int>(JointId::head_yaw)].enabled);
  EXPECT_DOUBLE_EQ(n.push_threshold, 3.0);
  const PatientProfile f = load_patient_profile(dir + "front_shoulders.yaml");
  EXPECT_TRUE(f.reversed);
  EXPECT_EQ(f.contact, ContactPoint::front_shoulders);
}

TEST(PatientProfile, DefaultsFromAMinimalFile) {
  const PatientProfile p = parse_patient_profile("version: 1\n", "p.yaml");
  EXPECT_TRUE(check(p).empty());
  EXPECT_FALSE(p.backward);  // backward motion off unless asked for
  EXPECT_EQ(p.east_west, EastWest::rotation);
  const PatientProfile l = parse_patient_profile("version: 1\neast_west: lateral\nbackward: true\n", "p.yaml");
  EXPECT_EQ(l.east_west, EastWest::lateral);
  EXPECT_TRUE(l.backward);
}

TEST(PatientProfile, ErrorsNameFileKeyAndValue) {
  std::string e = error_of("version: 1\ncontact: elbow\n");
  EXPECT_NE(e.find("p.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("contact"), std::string::npos) << e;
  EXPECT_NE(e.find("elbow"), std::string::npos) << e;

  e = error_of("version: 1\ninputs: {knee_pitch: 1.0, knee_pich: 2.0}\n");
  EXPECT_NE(e.find("knee_pich"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;

  e = error_of("version: 1\ninputs: {knee_pitch: -1}\n");
  EXPECT_NE(e.find("inputs.knee_pitch"), std::string::npos) << e;
  EXPECT_NE(e.find("-1"), std::string::npos) << e;

  e = error_of("version: 1\ncontact: back\ninputs: {knee_pitch: 1, head_pitch: 1}\n");
  EXPECT_NE(e.find("head_pitch"), std::string::npos) << e;
  EXPECT_NE(e.find("neck"), std::string::npos) << e;

  e = error_of("version: 1\nspeed_gain: fast\n");
  EXPECT_NE(e.find("speed_gain"), std::string::npos) << e;
  EXPECT_NE(e.find("fast"), std::string::npos) << e;

  e = error_of("version: 2\n");
  EXPECT_NE(e.find("version"), std::string::npos) << e;

  e = error_of("version: 1\nbackwards: true\n");
  EXPECT_NE(e.find("backwards"), std::string::npos) << e;

  e = error_of("version: 1\ninputs: {hip_roll: 1}\n");
  EXPECT_NE(e.find("inputs"), std::string::npos) << e;

  try {
    load_patient_profile("/nonexistent/p.yaml");
    FAIL();
  } catch (const InputError& ex) {
    EXPECT_EQ(ex.file(), "/nonexistent/p.yaml");
  }
}

TEST(IntentConfig, DefaultsAreValidAndBadValuesAreNamed) {
  IntentConfig c;
  EXPECT_EQ(check(c), "");
  c.filter.notch_hz[2] = 30.0;
  EXPECT_NE(check(c).find("intent.filter.notch_hz[2]"), std::string::npos) << check(c);
  c = IntentConfig{};
  c.thermal.limit_temperature = 50.0;
  EXPECT_NE(check(c).find("intent.thermal.limit_temperature"), std::string::npos) << check(c);
  c = IntentConfig{};
  c.joints[2].sign = 0.5;
  EXPECT_NE(check(c).find("HipRoll.sign"), std::string::npos) << check(c);
}
