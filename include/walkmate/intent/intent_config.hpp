#pragma once
// Configuration of the intent estimator that does not depend on the person: the joints' electrical
// and friction models, where the contact points are, the tremor filter, detection timing,
// personalisation bounds, the therapist's gestures and the heat watch. Defaults documented here.
#include <array>
#include <string>

#include "walkmate/core/limits.hpp"
#include "walkmate/core/sensor_data.hpp"
#include "walkmate/intent/patient_profile.hpp"

namespace walkmate::intent {

/// How current becomes torque for one joint, and the friction the estimator subtracts (eq. 1).
struct JointModel {
  double gear_ratio = 108.33;      ///< N (URDF transmission; docs/pepper-platform.md 5)
  double torque_constant = 0.02;   ///< k_t (N m / A): our assumption, the same as the body model's
  double coulomb = 0.0;            ///< friction model tau_f: Coulomb (N m) ...
  double viscous = 0.0;            ///< ... and viscous (N m s / rad)
  /// d tau_gravity / d q (N m / rad): the weight's moment grows as the joint tilts, so a
  /// deflection theta_err adds gravity_stiffness * theta_err to the holding torque tau_m
  /// (URDF masses: knee 52, hip pitch 21, hip roll 14, head pitch 1.6). The hip pitch's value
  /// applies to the torso's tilt (knee + hip pitch errors) and couples into the knee likewise.
  double gravity_stiffness = 0.0;
  /// URDF angle sign: world torque on the distal body = sign * joint torque. The leg joints'
  /// URDF child link is below the axis (-1): a forward push gives a negative KneePitch error.
  double sign = -1.0;
};

struct FilterConfig {
  /// Three notches spread over the 4-6 Hz tremor band (> 25 dB rejection across it). Each
  /// notch's low-frequency group delay is 1/(Q w0): 25 + 21 + 18 ms = 64 ms in all. Notches pass
  /// a step's leading edge at once, which keeps the detection latency low.
  std::array<double, 3> notch_hz{{4.2, 5.0, 5.8}};
  double notch_q = 1.5;
  double lowpass_hz = 0.0;         ///< optional first-order low-pass after the notches; 0 = off
                                   ///< (adds 1/(2 pi f) of lag; the current noise is small)
};

struct DetectionConfig {
  double hysteresis = 0.3;         ///< off below (1 - hysteresis) K
  double on_debounce = 0.02;       ///< s above K before pushing starts (2 samples in a row at 50 Hz)
  double off_debounce = 0.2;       ///< s below the off level before pushing ends
  double deadband = 1.0;           ///< N subtracted from each force component before the gain
  /// Current is unsigned; the angle error gives the torque's sign. Inside +-this (rad) the sign
  /// is scaled down linearly (a soft sign): one count of the 12-bit encoder (1.53 mrad).
  double sign_deadzone = 0.00154;
  double velocity_cutoff_hz = 5.0; ///< low-pass of the joint velocity used by the friction model
  double friction_velocity = 0.02; ///< rad/s smoothing of sign(velocity) in tau_f
  /// rad: the weight's moment is modelled as growing with the tilt (gravity_stiffness) up to this
  /// tilt. The servo holds its joint within a few hundredths of a radian (the knee saturates at
  /// about 0.05 rad); a joint driven further is a push stronger than its motor, whose current is
  /// at the torque limit: counting that deflection as weight would cancel the push.
  double gravity_tilt_max = 0.06;
  /// A person who leans on the robot loads the contact downwards as well as pushing it. Both pitch
  /// joints (knee, hip) feel the lean with the same lever (the contact's x) but the push with
  /// levers that differ by the height between their axes: with both as inputs the lean's moment
  /// is solved from the pair, low-passed, and taken off both before their forces are averaged.
  bool separate_lean = true;
  double lean_time_constant = 0.5;  ///< s: low-pass of the lean's moment (a lean changes slowly)
};

struct AdaptationConfig {
  double reference_force = 15.0;   ///< N: a person whose typical push is this keeps the profile gain
  double time_constant = 20.0;     ///< s of pushing over which the push level is learned
  double noise_time_constant = 5.0;///< s of rest over which the noise floor is learned
  double gain_min = 0.25;          ///< gain scale bounds (safe: a 4x softer or harder pusher)
  double gain_max = 4.0;
  double threshold_min = 1.5;      ///< N: K never goes below this ...
  double threshold_max = 15.0;     ///< ... nor above this
  double threshold_fraction = 0.3; ///< K follows this fraction of the person's push level ...
  double noise_multiplier = 4.0;   ///< ... but stays above this many noise floors
};

struct SupervisionConfig {
  bool start_locked = true;        ///< the therapist enables motion first (docs/method.md section 3)
  double lock_hold = 1.0;          ///< s: head front + rear held together toggles the lock
  double tap_max = 0.4;            ///< s: a tap on the middle sensor is at most this long ...
  double tap_min = 0.03;           ///< ... and at least this long (rejects a glancing brush)
  double triple_tap_window = 1.5;  ///< s: three taps within this reset the bumper latch
};

/// When the estimator reports heat and load (advice to the person and the therapist). It does
/// not slow or stop the robot: that is the safety layer's thermal guard (SafetyConfig::thermal).
struct ThermalWatchConfig {
  double warn_temperature = 58.0;  ///< deg C: report "warm" (and ask for less load)
  double limit_temperature = 66.0; ///< deg C: the trend is predicted against this; must lie
                                   ///< below Pepper's status 2 (unpublished; 68 in our body model)
  double prediction_horizon = 120.0; ///< s: report early when the trend reaches the limit this soon
  double trend_time_constant = 10.0; ///< s: smoothing of the temperature trend
  double load_warn_current = 5.0;  ///< A rms of the knee current: ask for less load above this
  double load_time_constant = 10.0;///< s: rms window of the knee current
  double recover_hysteresis = 3.0; ///< K below the warning before "recovered"
};

/// The estimator's own settings (the controller's configuration tree holds these).
struct IntentSettings {
  std::array<JointModel, kJointCount> joints{{
      // N     k_t   F_c   b     k_g   sign
      {108.33, 0.02, 0.30, 0.5, 52.0, -1.0},   // KneePitch
      {108.33, 0.02, 0.25, 0.4, 21.0, -1.0},   // HipPitch
      {108.33, 0.02, 0.15, 0.3, 14.0, -1.0},   // HipRoll
      {101.3, 0.02, 0.02, 0.02, 0.0, 1.0},     // HeadYaw
      {118.1, 0.02, 0.02, 0.02, 1.6, 1.0},     // HeadPitch
  }};
  /// Contact points (base frame at zero pose, x forward, z above floor) by ContactPoint: the
  /// levers from the joint axes (docs/pepper-platform.md 1.3) turn torques into forces.
  std::array<double, kContactPointCount> contact_x{{-0.10, 0.0, -0.11}};
  std::array<double, kContactPointCount> contact_z{{0.86, 0.91, 1.05}};
  FilterConfig filter;
  DetectionConfig detection;
  AdaptationConfig adaptation;
  SupervisionConfig supervision;
  ThermalWatchConfig thermal;
  double calibration_duration = 1.0;     ///< s of no-touch averaging for the holding torque
  double calibration_max_std = 0.25;     ///< N m: a noisier knee load means someone touched
  double pose_tolerance = 0.02;          ///< rad: a commanded pose further than this from the
                                         ///< calibrated one needs a new calibration
};

/// The estimator's whole configuration: its settings plus the quantities it shares with the rest
/// of the controller, which the shared controller fills from the one place each is set.
struct IntentConfig : IntentSettings {
  MotionLimits limits;             ///< the controller's motion limits
  double sample_period = 0.02;     ///< s: the control cycle the filters are designed for (50 Hz)
};

/// Empty when valid, else "intent.<section>.<key> = <value>: rule".
std::string check(const IntentConfig& c);

}  // namespace walkmate::intent
