#pragma once
// Configuration of the safety layer (after Nav2's collision monitor): per-source freshness,
// validity ranges, frozen-sensor detection, the stop distance, the bumper latch, the thermal
// guard, and the limits the stop command decelerates within.
#include <array>
#include <string>

#include "walkmate/core/limits.hpp"
#include "walkmate/core/sensor_data.hpp"

namespace walkmate {

/// Freshness timeouts (s): a source older than this (or never received, or stamped in the
/// future) is stale and the robot stops. Defaults allow about three missed updates at the
/// rates in docs/pepper-platform.md (lasers 6.66 Hz, sonars ~10 Hz, joints/odometry 50 Hz).
struct SourceTimeouts {
  double odometry_s = 0.1;
  double laser_s = 0.5;
  double sonar_s = 0.5;
  double joints_s = 0.1;
  double touch_s = 0.2;
  double person_s = 0.5;  ///< only when SafetyConfig::require_person
};

/// Physical range of one joint signal (angles in rad, current in A, temperature in deg C).
struct JointRange {
  double lower = -3.2;
  double upper = 3.2;
};

/// The thermal guard on the leg joints (finding 6: the knee overheated under the patients'
/// weight). Pepper's motor temperature thresholds are not in the stored sources (UNCONFIRMED):
/// these defaults are assumptions meant to act before NAOqi's own protection.
struct ThermalConfig {
  std::array<bool, kJointCount> guarded{true, true, false, false, false};  ///< knee, hip pitch
  double warn_c = 60.0;      ///< the speed factor starts falling above this temperature
  double stop_c = 70.0;      ///< thermal_stop at or above this temperature
  double hysteresis_c = 3.0; ///< the stop holds until every guarded joint is below stop_c - this
  /// Speed factor just below stop_c (linear from 1 at warn_c). 1 by default: the knee's heat is
  /// the person's push, and a base held slower than the person walks is pushed harder, so a
  /// warm knee is answered by a lighter push (the estimator's gain) and the request to lean
  /// less, not by slowing; lower it to slow the base as well.
  double min_factor = 1.0;
  /// Speed factor per ALMemory temperature status 0..3; 0 means thermal_stop (status 2, Pepper's
  /// "body safe resting", is the real limit).
  std::array<double, 4> status_factor{1.0, 1.0, 0.0, 0.0};
};

/// The safety layer's own settings (the controller's configuration tree holds these).
struct SafetySettings {
  SourceTimeouts timeouts{};
  bool require_person = false;    ///< follow mode: the external person pose must be fresh
  double max_plausible_speed = 1.5;  ///< |odometry velocity| above this (m/s) is invalid
  double max_plausible_omega = 4.0;  ///< |odometry yaw rate| above this (rad/s) is invalid
  /// Joint angle ranges: Pepper's URDF limits (docs/pepper-platform.md section 5) plus margin_rad.
  std::array<JointRange, kJointCount> joint_angles{
      JointRange{-0.514872, 0.514872}, JointRange{-1.03847, 1.03847}, JointRange{-0.514872, 0.514872},
      JointRange{-2.08567, 2.08567}, JointRange{-0.706858, 0.637045}};
  double angle_margin_rad = 0.05;    ///< encoder overshoot allowed beyond the URDF limits
  /// |current| above this is invalid. A motor held at its torque limit is a strong push, not a
  /// broken sensor: the knee saturates at 27.7 N m / (0.02 N m/A x 108.33) = 12.8 A (URDF effort
  /// and gear ratio, docs/pepper-platform.md 5), so the bound lies above every leg joint's
  /// saturation current with room for the shunt's noise.
  double max_current_a = 16.0;
  JointRange temperature_c{-20.0, 150.0};  ///< plausible motor temperatures
  /// A joint whose sensed angle and current both repeat bit for bit for this long is frozen
  /// (a shunt current always has noise). Only the joints in frozen_watch are watched: the
  /// legs are held stiff while walking; an unstiffened head may legitimately read 0 A.
  double frozen_after_s = 2.0;
  std::array<bool, kJointCount> frozen_watch{true, true, true, false, false};
  ThermalConfig thermal{};
  double max_dt_s = 0.1;          ///< the stop decelerates over at most this per step (s)
};

/// The safety layer's whole configuration: its settings plus the quantities it shares with the
/// rest of the controller (limits, stop distance, the control cycle, the sensor layout), which
/// the shared controller fills from the one place each is set.
struct SafetyConfig : SafetySettings {
  MotionLimits limits{};          ///< the stop command decelerates within these
  /// Beams per laser in use (0: no laser in that slot). Pepper: three lasers of 15 segments.
  std::array<int, kMaxLasers> laser_beams{15, 15, 15, 0};
  int sonar_count = 2;            ///< sonars in use (Pepper: front, back)
  double stop_distance_m = 0.10;  ///< closer than this, motion toward the obstacle stops
  double nominal_dt_s = 0.02;     ///< used when the clock cannot be trusted (50 Hz cycle)
};

/// Empty when valid; else "safety.<key> = value: rule".
std::string check(const SafetyConfig& c);

}  // namespace walkmate
