#pragma once
// The one configuration file of the whole planner (config/walkmate.yaml is the documented
// example). It is read and validated once at start-up: an unknown key, a wrong type or an
// out-of-range value is an InputError naming the file, the key and the value.
#include <string>

#include "walkmate/core/compliance.hpp"
#include "walkmate/core/limits.hpp"

namespace walkmate {

struct ControlLoopConfig {
  double rate_hz = 50.0;            ///< Pepper's ALMotion cycle
  double stop_distance_m = 0.10;    ///< ALMotion's tangential security distance default
  double horizon_s = 0.6;           ///< clearance prediction horizon of the blend
  /// Stop zone ahead of the base (after Nav2's collision monitor): the lane the footprint sweeps
  /// along the motion, stop_distance + v * stop_zone_time_s + v^2 / (2 max_accel) long at the
  /// wanted speed v. Something the map does not hold (a person stepping in, a chair) inside it
  /// stops the base until the lane is clear. 0 switches the zone off. Default 3.5 s: about
  /// 1 m at the trial's walking speed.
  double stop_zone_time_s = 3.5;
};

struct PlannerConfig {
  ComplianceParams compliance;
  MotionLimits limits;
  ControlLoopConfig control;
  /// Path of a sensor layout file; empty: Pepper's built-in layout.
  std::string sensor_layout;
  /// Path of the patient profile (input joints and gains, reversed orientation, backward motion,
  /// rotation or lateral for east/west); empty: the default profile (backward off, rotation).
  std::string patient_profile;
};

/// Empty when valid; else "section.key = value: rule".
std::string check(const PlannerConfig& c);

/// Reads a planner configuration file. Every key is optional (defaults above); relative paths
/// inside it are resolved against the file's folder. Throws InputError.
PlannerConfig load_planner_config(const std::string& path);
PlannerConfig parse_planner_config(const std::string& yaml_text, const std::string& name);

}  // namespace walkmate
