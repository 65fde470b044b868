// The configuration tree (controller_config.hpp): one file, one call, every section acting, the
// strict reader's errors, the documented file generated from the declarations, and no loaded
// value overwritten afterwards.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "blending/blend_fields.hpp"
#include "intent/intent_fields.hpp"
#include "loop_harness.hpp"
#include "planning/planning_fields.hpp"
#include "safety/safety_fields.hpp"
#include "walkmate/controller/controller_config.hpp"
#include "walkmate/core/error.hpp"
#include "walkmate/perception/sensor_layout_io.hpp"

using namespace walkmate;
using walkmate::testing::forward_push;
using walkmate::testing::Loop;

namespace {

const std::string kConfigDir = std::string(WALKMATE_SOURCE_DIR) + "/config";
const std::string kConfigFile = kConfigDir + "/walkmate.yaml";

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The shipped file's configuration: the defaults with the example layout and profile.
SharedControllerConfig shipped_example() {
  SharedControllerConfig c;
  c.planner.sensor_layout = "pepper_sensors.yaml";
  c.planner.patient_profile = "patients/example.yaml";
  return c;
}

// The shipped file with `from` replaced by `to` (exactly once), parsed as if it lived in config/.
SharedControllerConfig shipped_with(const std::string& from, const std::string& to) {
  std::string text = read_text(kConfigFile);
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "the shipped file has no '" << from << "'";
  if (at == std::string::npos) return {};
  EXPECT_EQ(text.find(from, at + 1), std::string::npos) << "'" << from << "' is not unique";
  text.replace(at, from.size(), to);
  return parse_controller_config(text, kConfigFile);
}

InputError error_of(const std::string& text) {
  try {
    parse_controller_config(text, "walkmate.yaml");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return InputError("", "", "", "");
}

}  // namespace

TEST(ControllerConfig, DocumentedFileIsGenerated) {
  const std::string generated = documented_controller_yaml(shipped_example());
  if (std::getenv("WALKMATE_REGENERATE_CONFIG")) {
    std::ofstream(kConfigFile, std::ios::binary) << generated;
  }
  EXPECT_EQ(read_text(kConfigFile), generated)
      << "config/walkmate.yaml differs from documented_controller_yaml(); regenerate it with "
         "WALKMATE_REGENERATE_CONFIG=1 build/tests/test_controller --gtest_filter='*DocumentedFileIsGenerated'";
}

TEST(ControllerConfig, TheShippedFileLoadsTheDefaultsTheLayoutAndTheProfile) {
  const SharedControllerConfig c = load_controller_config(kConfigFile);
  EXPECT_EQ(check(c), "");
  SharedControllerConfig relative = c;
  relative.planner.sensor_layout = "pepper_sensors.yaml";
  relative.planner.patient_profile = "patients/example.yaml";
  EXPECT_EQ(documented_controller_yaml(relative), documented_controller_yaml(shipped_example()));
  // The files it names are loaded into the tree.
  EXPECT_NE(c.planner.sensor_layout.find("config/pepper_sensors.yaml"), std::string::npos) << c.planner.sensor_layout;
  const SensorLayout layout = load_sensor_layout(kConfigDir + "/pepper_sensors.yaml");
  ASSERT_EQ(c.layout.lasers.size(), layout.lasers.size());
  EXPECT_EQ(c.layout.lasers[0].name, layout.lasers[0].name);
  EXPECT_EQ(c.layout.sonars.size(), layout.sonars.size());
  EXPECT_EQ(c.patient.name, "example");
  EXPECT_EQ(c.patient.name, intent::load_patient_profile(kConfigDir + "/patients/example.yaml").name);
}

TEST(ControllerConfig, EmptyFileMeansDefaults) {
  const SharedControllerConfig c = parse_controller_config("", "empty.yaml");
  EXPECT_EQ(check(c), "");
  const SharedControllerConfig defaults;  // named: GCC 12 warns falsely on a brace temporary here
  EXPECT_EQ(documented_controller_yaml(c), documented_controller_yaml(defaults));
}

TEST(ControllerConfig, ADocumentedConfigurationReadsBackToItself) {
  SharedControllerConfig c;
  c.mode = ControlMode::follow;
  c.planner.limits.max_speed = 0.3;
  c.footprint.vertices = {{0.2, 0.0}, {0.0, 0.2}, {-0.2, 0.0}, {0.0, -0.2}};
  c.intent.joints[1].coulomb = 0.4;
  c.blend.solver = BlendSolver::slsqp;
  c.safety.frozen_watch[2] = false;
  c.safety.thermal.status_factor[1] = 0.5;
  c.planning.seed = 42;
  c.follower.follow.crutch_side = CrutchSide::left;
  c.follower.tracker.confirm_hits = 4;
  const std::string text = documented_controller_yaml(c);
  EXPECT_EQ(documented_controller_yaml(parse_controller_config(text, "x.yaml")), text);
}

// Every section of the file, changed through the file, reaches the loaded tree and the part that
// uses it.
TEST(ControllerConfig, OneSettingOfEverySectionActs) {
  {
    const SharedControllerConfig c = shipped_with("mode: assisted", "mode: follow");
    EXPECT_EQ(c.mode, ControlMode::follow);
    EXPECT_TRUE(part_configs(c).blend.allow_backward);  // no push mapping in follow mode
  }
  {
    const SharedControllerConfig c = shipped_with("  growth: 6\n", "  growth: 3\n");
    EXPECT_EQ(c.planner.compliance.growth, 3.0);
    EXPECT_EQ(part_configs(c).compliance.growth, 3.0);
    EXPECT_EQ(part_configs(c).blend.compliance.growth, 3.0);
  }
  {
    const SharedControllerConfig c = shipped_with("  max_speed: 0.35\n", "  max_speed: 0.2\n");
    const PartConfigs p = part_configs(c);
    EXPECT_EQ(c.planner.limits.max_speed, 0.2);
    EXPECT_EQ(p.blend.limits.max_speed, 0.2);
    EXPECT_EQ(p.safety.limits.max_speed, 0.2);
    EXPECT_EQ(p.intent.limits.max_speed, 0.2);
  }
  {
    const SharedControllerConfig c = shipped_with("  rate_hz: 50\n", "  rate_hz: 25\n");
    EXPECT_DOUBLE_EQ(part_configs(c).safety.nominal_dt_s, 0.04);
    EXPECT_DOUBLE_EQ(part_configs(c).intent.sample_period, 0.04);
  }
  {
    const SharedControllerConfig c = shipped_with("  stop_distance_m: 0.1\n", "  stop_distance_m: 0.2\n");
    EXPECT_EQ(part_configs(c).blend.stop_distance_m, 0.2);
    EXPECT_EQ(part_configs(c).safety.stop_distance_m, 0.2);
  }
  {
    const SharedControllerConfig c = shipped_with("sensor_layout: pepper_sensors.yaml", "sensor_layout: \"\"");
    EXPECT_TRUE(c.planner.sensor_layout.empty());
    EXPECT_EQ(c.layout.lasers.size(), pepper_sensor_layout().lasers.size());
    EXPECT_EQ(part_configs(c).safety.sonar_count, static_cast<int>(c.layout.sonars.size()));
  }
  {
    // A profile for front-shoulder pushing: the blend drives reversed and the paths face backwards.
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "walkmate_config_test";
    std::filesystem::create_directories(dir);
    const std::string profile = (dir / "reversed.yaml").string();
    std::ofstream(profile) << "version: 1\nname: front\ncontact: front_shoulders\norientation: reversed\n";
    const SharedControllerConfig c = shipped_with("patient_profile: patients/example.yaml", "patient_profile: " + profile);
    EXPECT_EQ(c.patient.name, "front");
    EXPECT_TRUE(part_configs(c).blend.reversed);
    EXPECT_DOUBLE_EQ(part_configs(c).planning.travel_yaw_offset, kPi);
  }
  {
    const SharedControllerConfig c = shipped_with("  inflation_m: 0\n", "  inflation_m: 0.05\n");
    EXPECT_EQ(c.footprint.inflation_m, 0.05);
    EXPECT_GT(circumscribed_radius(part_configs(c).planning.footprint), circumscribed_radius(pepper_shell_polygon()) + 0.04);
  }
  {
    const SharedControllerConfig c = shipped_with("  hit_lifetime_s: 2\n", "  hit_lifetime_s: 3\n");
    EXPECT_EQ(c.clearance.hit_lifetime_s, 3.0);
  }
  {
    const SharedControllerConfig c = shipped_with("    deadband: 1\n", "    deadband: 2\n");
    EXPECT_EQ(c.intent.detection.deadband, 2.0);
    EXPECT_EQ(part_configs(c).intent.detection.deadband, 2.0);
  }
  {
    const SharedControllerConfig c = shipped_with("  smoothing_weight: 0.2\n", "  smoothing_weight: 0.5\n");
    EXPECT_EQ(part_configs(c).blend.smoothing_weight, 0.5);
  }
  {
    const SharedControllerConfig c = shipped_with("    laser_s: 0.5\n", "    laser_s: 0.3\n");
    EXPECT_EQ(part_configs(c).safety.timeouts.laser_s, 0.3);
  }
  {
    const SharedControllerConfig c = shipped_with("  carrot_distance: 0.8\n", "  carrot_distance: 1.2\n");
    EXPECT_EQ(part_configs(c).planning.carrot_distance, 1.2);
  }
  {
    const SharedControllerConfig c = shipped_with("mode: assisted", "mode: follow");
    EXPECT_DOUBLE_EQ(part_configs(c).compliance.midpoint_m, c.follower.compliance_midpoint_m);
    const SharedControllerConfig d = shipped_with("  compliance_midpoint_m: 0.6\n", "  compliance_midpoint_m: 0.8\n");
    EXPECT_EQ(d.follower.compliance_midpoint_m, 0.8);
  }
}

// The same through the controller's behaviour, where a short closed loop shows it.
TEST(ControllerConfig, TheLimitsFromTheFileBoundTheCommand) {
  const SharedControllerConfig c = shipped_with("  max_speed: 0.35\n", "  max_speed: 0.2\n");
  Loop loop(c, walkmate::testing::corridor_grid());
  double fastest = 0.0;
  for (int i = 0; i < 400; ++i) {
    loop.step(forward_push(20.0));
    fastest = std::max(fastest, loop.out.command.speed());
  }
  EXPECT_LE(fastest, 0.2 + 1e-9);
  EXPECT_GT(fastest, 0.15);
}

TEST(ControllerConfig, TheIntentSectionFromTheFileChangesThePush) {
  const auto distance_walked = [](const SharedControllerConfig& c) {
    Loop loop(c, walkmate::testing::corridor_grid());
    for (int i = 0; i < 250; ++i) loop.step(forward_push(12.0));
    return loop.pose.x;
  };
  const double normal = distance_walked(load_controller_config(kConfigFile));
  const double deadband = distance_walked(shipped_with("    deadband: 1\n", "    deadband: 6\n"));
  EXPECT_GT(normal, 0.5);
  EXPECT_LT(deadband, normal - 0.2) << "a wider deadband must leave less of the push";
}

TEST(ControllerConfig, TheComplianceFromTheFileIsTheStepsCompliance) {
  const auto compliance_at_start = [](const SharedControllerConfig& c) {
    Loop loop(c, walkmate::testing::corridor_grid());
    loop.step(body::Push{});
    return loop.out.compliance;
  };
  const double study = compliance_at_start(load_controller_config(kConfigFile));
  const double nearer = compliance_at_start(shipped_with("  midpoint_m: 1\n", "  midpoint_m: 0.5\n"));
  EXPECT_GT(nearer, study + 0.1) << "a nearer midpoint must comply more at the same clearance";
}

TEST(ControllerConfig, AWrongKeyNamesFileLineKeyAndRule) {
  const InputError e = error_of("blend:\n  smoothing_wieght: 1\n");
  EXPECT_EQ(e.file(), "walkmate.yaml");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.key(), "blend.smoothing_wieght");
  EXPECT_NE(e.reason().find("unknown key"), std::string::npos) << e.what();
  EXPECT_NE(e.reason().find("smoothing_weight"), std::string::npos) << "did-you-mean hint: " << e.what();
  const InputError top = error_of("limts:\n  max_speed: 0.3\n");
  EXPECT_EQ(top.key(), "limts");
  EXPECT_EQ(top.line(), 1);
  // control.horizon_s was never used: it is gone, and a file that still has it is told so.
  EXPECT_EQ(error_of("control:\n  horizon_s: 0.6\n").key(), "control.horizon_s");
}

TEST(ControllerConfig, AWrongValueNamesFileLineKeyValueAndRule) {
  const InputError range = error_of("intent:\n  detection:\n    deadband: 20\n");
  EXPECT_EQ(range.line(), 3);
  EXPECT_EQ(range.key(), "intent.detection.deadband");
  EXPECT_EQ(range.value(), "20");
  EXPECT_EQ(range.reason(), "must be in [0, 10] N");
  const InputError type = error_of("control:\n  rate_hz: fifty\n");
  EXPECT_EQ(type.key(), "control.rate_hz");
  EXPECT_EQ(type.value(), "fifty");
  const InputError choice = error_of("blend: {solver: fast}\n");
  EXPECT_EQ(choice.key(), "blend.solver");
  EXPECT_NE(choice.reason().find("exact | slsqp"), std::string::npos) << choice.what();
  const InputError mode = error_of("mode: walking\n");
  EXPECT_NE(mode.reason().find("assisted | non_assisted | follow"), std::string::npos) << mode.what();
  // A rule across fields, found by check() on the whole tree, still points at the key's line.
  const InputError rule = error_of("limits:\n  max_speed: 0.3\nblend:\n  horizon_s: 0.5\n");
  EXPECT_EQ(rule.line(), 4);
  EXPECT_EQ(rule.key(), "blend.horizon_s");
  EXPECT_EQ(rule.value(), "0.5");
  EXPECT_NE(rule.reason().find("max_speed / max_accel"), std::string::npos) << rule.what();
  const InputError across = error_of("follow:\n  band_min_m: 0.4\n");
  EXPECT_EQ(across.key(), "follow.band_min_m");
  EXPECT_EQ(across.line(), 2);
  EXPECT_NE(std::string(across.what()).find("walkmate.yaml:2:"), std::string::npos) << across.what();
}

// One place per quantity: after configure() the tree is what was loaded, and every part was
// configured with the tree's values (its own settings and the shared quantities).
TEST(ControllerConfig, NoLoadedFieldIsOverwritten) {
  std::string text = read_text(kConfigFile);
  const auto change = [&](const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  change("  max_speed: 0.35\n", "  max_speed: 0.3\n");
  change("  midpoint_m: 1\n", "  midpoint_m: 0.9\n");
  change("  stop_distance_m: 0.1\n", "  stop_distance_m: 0.12\n");
  change("  rate_hz: 50\n", "  rate_hz: 40\n");
  change("  inflation_m: 0\n", "  inflation_m: 0.02\n");
  change("    deadband: 1\n", "    deadband: 1.5\n");
  change("  smoothing_weight: 0.2\n", "  smoothing_weight: 0.3\n");
  change("    laser_s: 0.5\n", "    laser_s: 0.4\n");
  change("  carrot_distance: 0.8\n", "  carrot_distance: 0.9\n");
  change("  approach_time_s: 1\n", "  approach_time_s: 1.2\n");
  const SharedControllerConfig loaded = parse_controller_config(text, kConfigFile);
  SharedController controller;
  controller.configure(loaded, walkmate::testing::corridor_grid());
  EXPECT_EQ(documented_controller_yaml(controller.config()), documented_controller_yaml(loaded));

  const PartConfigs& p = controller.parts();
  const auto same = [](const auto& a, const auto& b) { return schema::documented_yaml(a) == schema::documented_yaml(b); };
  // Each part's own settings are the tree's.
  EXPECT_TRUE(same(static_cast<const BlendSettings&>(p.blend), loaded.blend));
  EXPECT_TRUE(same(static_cast<const SafetySettings&>(p.safety), loaded.safety));
  EXPECT_TRUE(same(static_cast<const PlanningSettings&>(p.planning), loaded.planning));
  EXPECT_TRUE(same(static_cast<const intent::IntentSettings&>(p.intent), loaded.intent));
  // The shared quantities come from their one place.
  for (const MotionLimits* l : {&p.blend.limits, &p.safety.limits, &p.intent.limits}) {
    EXPECT_TRUE(same(*l, loaded.planner.limits));
  }
  EXPECT_TRUE(same(p.compliance, loaded.planner.compliance));
  EXPECT_TRUE(same(p.blend.compliance, loaded.planner.compliance));
  EXPECT_EQ(p.blend.stop_distance_m, loaded.planner.control.stop_distance_m);
  EXPECT_EQ(p.safety.stop_distance_m, loaded.planner.control.stop_distance_m);
  EXPECT_DOUBLE_EQ(p.safety.nominal_dt_s, 1.0 / loaded.planner.control.rate_hz);
  EXPECT_DOUBLE_EQ(p.intent.sample_period, 1.0 / loaded.planner.control.rate_hz);
  EXPECT_EQ(p.safety.sonar_count, static_cast<int>(loaded.layout.sonars.size()));
  EXPECT_EQ(p.planning.footprint.size(), Footprint(loaded.footprint).vertices().size());
  EXPECT_EQ(p.blend.allow_backward, loaded.patient.backward);
  EXPECT_EQ(p.blend.reversed, loaded.patient.reversed);
  // And part_configs() is what the controller configured its parts with.
  const PartConfigs again = part_configs(loaded);
  EXPECT_TRUE(same(p.blend, again.blend));
  EXPECT_TRUE(same(p.safety, again.safety));
  EXPECT_TRUE(same(p.planning, again.planning));
  EXPECT_TRUE(same(p.intent, again.intent));
}
