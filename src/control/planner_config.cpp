#include "walkmate/control/planner_config.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/yaml_fields.hpp"
#include "walkmate/core/error.hpp"

namespace walkmate {

std::string check(const PlannerConfig& c) {
  if (std::string e = check(c.compliance); !e.empty()) return e;
  if (std::string e = check(c.limits); !e.empty()) return e;
  std::ostringstream s;
  if (!(c.control.rate_hz >= 1.0 && c.control.rate_hz <= 1000.0)) {
    s << "control.rate_hz = " << c.control.rate_hz << ": must be in [1, 1000]";
  } else if (!(c.control.stop_zone_time_s >= 0.0 && c.control.stop_zone_time_s <= 10.0)) {
    s << "control.stop_zone_time_s = " << c.control.stop_zone_time_s << ": must be in [0, 10] s";
  } else if (!(c.control.stop_distance_m >= 0.0 && c.control.stop_distance_m <= 1.0)) {
    s << "control.stop_distance_m = " << c.control.stop_distance_m << ": must be in [0, 1] m";
  } else if (!(c.control.horizon_s > 0.0 && c.control.horizon_s <= 5.0)) {
    s << "control.horizon_s = " << c.control.horizon_s << ": must be in (0, 5] s";
  }
  return s.str();
}

PlannerConfig parse_planner_config(const std::string& yaml_text, const std::string& name) {
  const YAML::Node root = yaml::load_string(yaml_text, name);
  PlannerConfig c;
  if (!root.IsDefined() || root.IsNull()) return c;  // an empty file means "all defaults"
  const yaml::Fields f(root, name);
  if (auto s = f.optional_map("compliance")) {
    ComplianceParams& p = c.compliance;
    p.lower = s->number("lower", p.lower);
    p.upper = s->number("upper", p.upper);
    p.c = s->number("c", p.c);
    p.v = s->number("v", p.v);
    p.midpoint_m = s->number("midpoint_m", p.midpoint_m);
    p.growth = s->number("growth", p.growth);
    s->finish();
    if (std::string e = check(p); !e.empty()) {
      // check() says "compliance.<field> = <value>: <rule>"; re-throw it at the field's line.
      const std::string field = e.substr(e.find('.') + 1, e.find(' ') - e.find('.') - 1);
      s->fail(field, yaml::describe(s->node()[field]), e.substr(e.find(": ") + 2));
    }
  }
  if (auto s = f.optional_map("limits")) {
    MotionLimits& l = c.limits;
    l.max_speed = s->number_in("max_speed", l.max_speed, 0.01, 0.55);  // ALMotion's cap
    l.max_accel = s->number_in("max_accel", l.max_accel, 0.01, 0.55);
    l.max_omega = s->number_in("max_omega", l.max_omega, 0.01, 2.0);
    l.max_alpha = s->number_in("max_alpha", l.max_alpha, 0.01, 3.0);
    s->finish();
  }
  if (auto s = f.optional_map("control")) {
    c.control.rate_hz = s->number_in("rate_hz", c.control.rate_hz, 1.0, 1000.0);
    c.control.stop_distance_m = s->number_in("stop_distance_m", c.control.stop_distance_m, 0.0, 1.0);
    c.control.horizon_s = s->number_in("horizon_s", c.control.horizon_s, 0.02, 5.0);
    c.control.stop_zone_time_s = s->number_in("stop_zone_time_s", c.control.stop_zone_time_s, 0.0, 10.0);
    s->finish();
  }
  // Relative paths inside the file are relative to the file's folder.
  const auto resolve = [&](const std::string& key) {
    std::string v = f.text(key, "");
    if (!v.empty() && std::filesystem::path(v).is_relative()) {
      v = (std::filesystem::path(name).parent_path() / v).lexically_normal().string();
    }
    return v;
  };
  c.sensor_layout = resolve("sensor_layout");
  c.patient_profile = resolve("patient_profile");
  f.finish();
  if (std::string e = check(c); !e.empty()) throw InputError(name, "", "", e);
  return c;
}

PlannerConfig load_planner_config(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "", "cannot open the planner configuration");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_planner_config(text, path);
}

}  // namespace walkmate
