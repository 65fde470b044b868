#pragma once
// The controller-wide quantities of the configuration tree (SharedControllerConfig, read from
// config/walkmate.yaml by load_controller_config()): the compliance law, the motion limits and
// the control loop, which the blend, the safety layer, the intent estimator and the follower
// all read from here.
#include <string>

#include "walkmate/core/compliance.hpp"
#include "walkmate/core/limits.hpp"

namespace walkmate {

struct ControlLoopConfig {
  double rate_hz = 50.0;            ///< Pepper's ALMotion cycle
  double stop_distance_m = 0.10;    ///< ALMotion's tangential security distance default
  /// Stop zone ahead of the base (after Nav2's collision monitor): the lane the footprint sweeps
  /// along the motion, stop_distance + v * stop_zone_time_s + v^2 / (2 max_accel) long at the
  /// wanted speed v. Something the map does not hold (a person stepping in, a chair) inside it
  /// stops the base until the lane is clear. 0 switches the zone off. Default 3.5 s: about
  /// 1 m at the trial's walking speed.
  double stop_zone_time_s = 3.5;
  /// Driving toward a direction no laser sees (the back, reversed driving): the reaction time T
  /// of the blind-lead limit, whose stopping zone stop_distance + v T + v^2 / (2 max_accel) must
  /// fit the free range the sonar facing there reports. 0 switches the limit off. Default 0.5 s:
  /// the sonar's 10 Hz echo, the cycle and the base's response.
  double blind_lead_reaction_s = 0.5;
};

struct PlannerConfig {
  ComplianceParams compliance;
  MotionLimits limits;
  ControlLoopConfig control;
  /// The sensor layout file the tree's layout was read from; empty: Pepper's built-in layout.
  std::string sensor_layout;
  /// The patient profile file the tree's patient was read from; empty: the default profile.
  std::string patient_profile;
};

/// Empty when valid; else "section.key = value: rule".
std::string check(const PlannerConfig& c);

}  // namespace walkmate
