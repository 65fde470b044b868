#include "walkmate/controller/controller_config.hpp"

#include <filesystem>
#include <fstream>
#include <iterator>

#include "controller/controller_fields.hpp"
#include "core/config_reader.hpp"
#include "walkmate/core/error.hpp"
#include "walkmate/perception/sensor_layout_io.hpp"

namespace walkmate {

const char* to_string(ControlMode m) noexcept {
  const char* name = schema::option_name(kControlModeNames, m);
  return name ? name : "?";
}

BlendSettings shared_blend_defaults() {
  BlendSettings b;
  b.lateral_correction_mps = 0.05;
  return b;
}

PartConfigs part_configs(const SharedControllerConfig& c) {
  const bool follow = c.mode == ControlMode::follow;
  PartConfigs p;
  // R_c's parameters: follow mode has its own midpoint (FollowerConfig::compliance_midpoint_m).
  p.compliance = c.planner.compliance;
  if (follow) p.compliance.midpoint_m = c.follower.compliance_midpoint_m;

  static_cast<BlendSettings&>(p.blend) = c.blend;
  p.blend.limits = c.planner.limits;
  p.blend.compliance = p.compliance;
  p.blend.stop_distance_m = c.planner.control.stop_distance_m;
  if (follow) {
    // No contact: the patient's push mapping does not apply; the follow law moves the base
    // sideways and backwards as the person's pace and place require.
    p.blend.allow_backward = true;
    p.blend.reversed = false;
    p.blend.allow_lateral = true;
    p.blend.stop_leave_angle_rad = c.follower.stop_leave_angle_rad;
  } else {
    p.blend.allow_backward = c.patient.backward;
    p.blend.reversed = c.patient.reversed;
    p.blend.allow_lateral = c.patient.east_west == intent::EastWest::lateral;
  }

  static_cast<SafetySettings&>(p.safety) = c.safety;
  p.safety.limits = c.planner.limits;
  p.safety.stop_distance_m = c.planner.control.stop_distance_m;
  p.safety.nominal_dt_s = 1.0 / c.planner.control.rate_hz;
  p.safety.sonar_count = static_cast<int>(c.layout.sonars.size());
  for (std::size_t i = 0; i < p.safety.laser_beams.size(); ++i) {
    p.safety.laser_beams[i] = i < c.layout.lasers.size() ? c.layout.lasers[i].beam_count : 0;
  }

  static_cast<PlanningSettings&>(p.planning) = c.planning;
  p.planning.footprint = Footprint(c.footprint).vertices();
  // Pushed at the front shoulders, the base drives reversed: its paths face backwards.
  p.planning.travel_yaw_offset = !follow && c.patient.reversed ? kPi : 0.0;

  static_cast<intent::IntentSettings&>(p.intent) = c.intent;
  p.intent.limits = c.planner.limits;
  p.intent.sample_period = 1.0 / c.planner.control.rate_hz;
  return p;
}

std::string check(const SharedControllerConfig& c) {
  if (std::string e = schema::check_fields(c, ""); !e.empty()) return e;
  if (std::string e = check(c.layout); !e.empty()) return e;
  if (std::string e = intent::check(c.patient); !e.empty()) return e;
  // The parts see the shared quantities too (e.g. the blend's horizon against the limits).
  const PartConfigs p = part_configs(c);
  if (std::string e = check(p.blend); !e.empty()) return e;
  if (std::string e = check(p.safety); !e.empty()) return e;
  if (std::string e = intent::check(p.intent); !e.empty()) return e;
  if (c.use_planner) {
    if (std::string e = check(p.planning); !e.empty()) return e;
  }
  return {};
}

SharedControllerConfig parse_controller_config(const std::string& yaml_text, const std::string& name) {
  const YAML::Node root = yaml::load_string(yaml_text, name);
  SharedControllerConfig c;
  if (root.IsDefined() && !root.IsNull()) {  // an empty file means "all defaults"
    const yaml::Fields f(root, name);
    schema::Reader reader(f);
    fields(reader, c);
    f.finish();
  }
  // Relative paths inside the file are relative to the file's folder.
  const auto resolve = [&](std::string& path) {
    if (!path.empty() && std::filesystem::path(path).is_relative()) {
      path = (std::filesystem::path(name).parent_path() / path).lexically_normal().string();
    }
  };
  resolve(c.planner.sensor_layout);
  resolve(c.planner.patient_profile);
  if (!c.planner.sensor_layout.empty()) c.layout = load_sensor_layout(c.planner.sensor_layout);
  if (!c.planner.patient_profile.empty()) c.patient = intent::load_patient_profile(c.planner.patient_profile);
  if (std::string e = check(c); !e.empty()) throw schema::located_error(root, name, e);
  return c;
}

SharedControllerConfig load_controller_config(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "", "cannot open the controller configuration");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_controller_config(text, path);
}

std::string documented_controller_yaml(const SharedControllerConfig& c) {
  return "# walkmate controller configuration, read by walkmate::load_controller_config(). Every key is\n"
         "# optional; the values below are the defaults. Units SI (m, s, rad), frames REP-103. Unknown keys\n"
         "# and out-of-range values are errors naming the file, line, key, value and rule.\n"
         "# Generated by walkmate::documented_controller_yaml() from the fields' declarations, which the\n"
         "# reader and check() use too (the test ControllerConfig.DocumentedFileIsGenerated checks it).\n"
         "\n" +
         schema::documented_yaml(c);
}

}  // namespace walkmate
