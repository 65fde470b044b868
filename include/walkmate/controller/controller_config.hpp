#pragma once
// The shared controller's configuration: one tree holding every setting of the controller, each
// physical quantity in one place (the motion limits, the stop distance, the compliance law, the
// footprint, the sensor layout, the patient). It is read from one YAML file by one call,
// load_controller_config(); config/walkmate.yaml is the documented file with every key and its
// default (generated from the same declaration the reader and check() use, so they agree).
//
// The parts (blend, safety, planner, intent estimator, follower) receive configurations built
// from the tree by part_configs(): each shared quantity is read from its one place; nothing in
// the tree is overwritten.
#include <string>

#include "walkmate/blending/blend_config.hpp"
#include "walkmate/clearance/footprint.hpp"
#include "walkmate/clearance/local_clearance_map.hpp"
#include "walkmate/core/modes.hpp"
#include "walkmate/control/planner_config.hpp"
#include "walkmate/core/sensor_layout.hpp"
#include "walkmate/follow/follower.hpp"
#include "walkmate/intent/intent_config.hpp"
#include "walkmate/intent/patient_profile.hpp"
#include "walkmate/planning/planning_config.hpp"
#include "walkmate/safety/safety_config.hpp"

namespace walkmate {

/// The blend's settings in the shared controller: lateral_correction_mps = 0.05 m/s.
BlendSettings shared_blend_defaults();

struct SharedControllerConfig {
  ControlMode mode = ControlMode::assisted;
  /// The compliance law, the motion limits, the control loop, and the files the sensor layout
  /// and the patient profile were read from.
  PlannerConfig planner;
  intent::IntentSettings intent;
  /// Input joints and gains, reversed orientation, backward motion, rotation or lateral for
  /// east/west (backward off and rotation by default). The blend and the planner follow it.
  intent::PatientProfile patient;
  SensorLayout layout = pepper_sensor_layout();
  FootprintConfig footprint;             ///< Pepper's shell; the planner plans with it too
  LocalClearanceConfig clearance;        ///< the live window around the base
  /// With east/west mapped to turning the robot may still slide 5 cm/s on its own to keep clear
  /// of a wall it passes (the person's sideways push never translates it).
  BlendSettings blend = shared_blend_defaults();
  SafetySettings safety;
  bool use_planner = true;               ///< false: the corridor suggests "stand still"
  /// Simulation only: plan on the step's thread every inline_planning_period_s of step time
  /// instead of on the worker thread, so that a simulated run (faster than real time) is
  /// deterministic and sees the planner at a fixed rate. The planning time is left out of
  /// StepOutput::step_duration_s. Never on the robot: there the step must not block.
  bool inline_planning = false;
  double inline_planning_period_s = 0.2;
  PlanningSettings planning;
  FollowerConfig follower;
};

/// Empty when valid; else "key = value: rule" with the key as the configuration file spells it.
std::string check(const SharedControllerConfig& c);

/// What each part of the controller is configured with, built from the tree: every shared
/// quantity (limits, stop distance, compliance, control cycle, footprint, sensor layout, the
/// patient's options) read from its one place, with the mode's choices (follow mode: its own
/// compliance midpoint and stop-leave angle, no push mapping).
struct PartConfigs {
  ComplianceParams compliance;
  BlendConfig blend;
  SafetyConfig safety;
  PlanningConfig planning;
  intent::IntentConfig intent;
};
PartConfigs part_configs(const SharedControllerConfig& c);

/// The one entry point: reads a controller configuration file (config/walkmate.yaml documents
/// every key; every key is optional). The sensor layout and the patient profile it names
/// (relative to the file's folder) are loaded into the tree. Throws InputError naming the file,
/// line, key, value and rule.
SharedControllerConfig load_controller_config(const std::string& path);
/// The same from text; `name` stands for the file in messages and relative paths.
SharedControllerConfig parse_controller_config(const std::string& yaml_text, const std::string& name);
/// The documented YAML text of a configuration (config/walkmate.yaml is that of the defaults,
/// with the example sensor layout and patient profile): every key with its value, unit, range
/// and documentation. parse_controller_config() reads it back to the same configuration.
std::string documented_controller_yaml(const SharedControllerConfig& c);

}  // namespace walkmate
