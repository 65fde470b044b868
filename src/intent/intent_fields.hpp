#pragma once
// The fields of the intent estimator's configuration (see core/config_schema.hpp).
#include <cmath>
#include <string>

#include "core/config_schema.hpp"
#include "core/core_fields.hpp"
#include "walkmate/intent/intent_config.hpp"

namespace walkmate::intent {

template <class V>
void fields(V& v, JointModel& c) {
  using schema::above;
  using schema::in;
  v.number("gear_ratio", c.gear_ratio, above(0.0, 1000.0), "", "N: the URDF transmission.");
  v.number("torque_constant", c.torque_constant, above(0.0, 1.0), "N m/A", "k_t (our assumption).");
  v.number("coulomb", c.coulomb, in(0.0, 10.0), "N m", "Coulomb friction subtracted from the torque (eq. 1).");
  v.number("viscous", c.viscous, in(0.0, 100.0), "N m s/rad", "Viscous friction.");
  v.number("gravity_stiffness", c.gravity_stiffness, in(-1000.0, 1000.0), "N m/rad",
           "d tau_gravity / d q: the weight's moment grows as the joint tilts.");
  v.number("sign", c.sign, in(-1.0, 1.0), "",
           "URDF angle sign: world torque on the distal body = sign * joint torque.");
  v.rule(c.sign == 1.0 || c.sign == -1.0, "sign", c.sign, "must be 1 or -1");
}

template <class V>
void fields(V& v, FilterConfig& c) {
  using schema::in;
  v.numbers("notch_hz", c.notch_hz, in(0.5, 22.5), "Hz",
            "Three notches over the 4-6 Hz tremor band (> 25 dB rejection across it, 64 ms group delay in "
            "all); at most 0.9 times the Nyquist frequency of the control cycle.");
  v.number("notch_q", c.notch_q, in(0.3, 20.0), "", "Quality factor of each notch.");
  v.number("lowpass_hz", c.lowpass_hz, in(0.0, 22.5), "Hz",
           "Optional first-order low-pass after the notches; 0 = off (adds 1/(2 pi f) of lag).");
  v.rule(c.lowpass_hz == 0.0 || c.lowpass_hz >= 0.5, "lowpass_hz", c.lowpass_hz, "must be 0 (off) or >= 0.5 Hz");
}

template <class V>
void fields(V& v, DetectionConfig& c) {
  using schema::above;
  using schema::in;
  v.number("hysteresis", c.hysteresis, in(0.0, 0.9), "", "Pushing ends below (1 - hysteresis) K.");
  v.number("on_debounce", c.on_debounce, in(0.0, 1.0), "s", "Time above K before pushing starts.");
  v.number("off_debounce", c.off_debounce, in(0.0, 2.0), "s", "Time below the off level before pushing ends.");
  v.number("deadband", c.deadband, in(0.0, 10.0), "N", "Subtracted from each force component before the gain.");
  v.number("sign_deadzone", c.sign_deadzone, in(0.0, 0.05), "rad",
           "Inside +-this the torque's sign (from the angle error) is scaled down linearly: one encoder count.");
  v.number("velocity_cutoff_hz", c.velocity_cutoff_hz, in(0.1, 25.0), "Hz",
           "Low-pass of the joint velocity the friction model uses; at most the Nyquist frequency.");
  v.number("friction_velocity", c.friction_velocity, above(0.0, 10.0), "rad/s", "Smoothing of sign(velocity) in tau_f.");
  v.number("gravity_tilt_max", c.gravity_tilt_max, above(0.0, 0.5), "rad",
           "The weight's moment grows with the tilt up to this; beyond it a joint is driven past what its motor "
           "holds (a push at the torque limit), not tilted by its weight.");
  v.flag("separate_lean", c.separate_lean,
         "With knee and hip pitch both as inputs, solve the lean's moment from the pair (a lean on the contact "
         "loads both with the same lever) and take it off both before averaging their forces.");
  v.number("lean_time_constant", c.lean_time_constant, above(0.0, 10.0), "s",
           "Low-pass of the lean's moment: a lean changes slowly, the servos' transients and the tremor fast.");
}

template <class V>
void fields(V& v, AdaptationConfig& c) {
  using schema::above;
  using schema::in;
  v.number("reference_force", c.reference_force, in(2.0, 100.0), "N",
           "A person whose typical push is this keeps the profile's gain.");
  v.number("time_constant", c.time_constant, in(0.5, 3600.0), "s", "Pushing time over which the push level is learned.");
  v.number("noise_time_constant", c.noise_time_constant, in(0.5, 3600.0), "s",
           "Rest time over which the noise floor is learned.");
  v.number("gain_min", c.gain_min, above(0.0, 1.0), "", "Lowest gain scale (a 4x harder pusher).");
  v.number("gain_max", c.gain_max, in(1.0, 20.0), "", "Highest gain scale (a 4x softer pusher).");
  v.number("threshold_min", c.threshold_min, in(0.1, 30.0), "N", "K never goes below this.");
  v.number("threshold_max", c.threshold_max, in(0.1, 50.0), "N", "K never goes above this.");
  v.rule(c.threshold_max >= c.threshold_min, "threshold_max", c.threshold_max, "must be >= threshold_min");
  v.number("threshold_fraction", c.threshold_fraction, in(0.05, 0.9), "", "K follows this fraction of the push level.");
  v.number("noise_multiplier", c.noise_multiplier, in(1.0, 20.0), "", "K stays above this many noise floors.");
}

template <class V>
void fields(V& v, SupervisionConfig& c) {
  using schema::above;
  using schema::in;
  v.flag("start_locked", c.start_locked, "The therapist enables motion first (docs/method.md section 3).");
  v.number("lock_hold", c.lock_hold, in(0.3, 10.0), "s", "Head front + rear held together this long toggles the lock.");
  v.number("tap_min", c.tap_min, in(0.0, 0.5), "s", "A tap on the middle head sensor is at least this long.");
  v.number("tap_max", c.tap_max, above(0.0, 1.0), "s", "... and at most this long.");
  v.rule(c.tap_max > c.tap_min, "tap_max", c.tap_max, "must be > tap_min");
  v.number("triple_tap_window", c.triple_tap_window, above(0.0, 5.0), "s", "Three taps within this reset the bumper latch.");
  v.rule(c.triple_tap_window > 3.0 * c.tap_min, "triple_tap_window", c.triple_tap_window, "must be > 3 tap_min");
}

template <class V>
void fields(V& v, ThermalWatchConfig& c) {
  using schema::above;
  using schema::in;
  v.number("warn_temperature", c.warn_temperature, in(30.0, 120.0), "deg C",
           "Report \"warm\" and ask for less load (a report: the guard that slows and stops is safety.thermal).");
  v.number("limit_temperature", c.limit_temperature, in(30.0, 130.0), "deg C",
           "The temperature trend is predicted against this (below Pepper's status 2).");
  v.rule(c.limit_temperature > c.warn_temperature, "limit_temperature", c.limit_temperature, "must be > warn_temperature");
  v.number("prediction_horizon", c.prediction_horizon, in(0.0, 3600.0), "s",
           "Report early when the trend reaches limit_temperature this soon.");
  v.number("trend_time_constant", c.trend_time_constant, in(0.1, 600.0), "s", "Smoothing of the temperature trend.");
  v.number("load_warn_current", c.load_warn_current, above(0.0, 50.0), "A",
           "RMS knee current above which the person is asked to lean less.");
  v.number("load_time_constant", c.load_time_constant, in(0.1, 600.0), "s", "RMS window of the knee current.");
  v.number("recover_hysteresis", c.recover_hysteresis, in(0.0, 20.0), "K", "Below the warning by this: recovered.");
}

template <class V>
void fields(V& v, IntentSettings& c) {
  using schema::above;
  using schema::in;
  v.section("joints", "How current becomes torque per joint, and the friction subtracted (eq. 1).", [&](auto& s) {
    for (int j = 0; j < kJointCount; ++j) {
      s.section(to_string(static_cast<JointId>(j)), "", [&](auto& sj) { fields(sj, c.joints[static_cast<std::size_t>(j)]); });
    }
  });
  v.section("contacts",
            "Contact points (base frame at the zero pose, x forward, z above the floor): the levers from the "
            "joint axes turn torques into forces.",
            [&](auto& s) {
              for (int i = 0; i < kContactPointCount; ++i) {
                const auto k = static_cast<std::size_t>(i);
                // The lowest lever used is the hip roll's (0.681 m) or, for the neck, the head's (0.99 m).
                const double min_z = static_cast<ContactPoint>(i) == ContactPoint::neck ? 1.0 : 0.72;
                s.section(to_string(static_cast<ContactPoint>(i)), "", [&](auto& sc) {
                  sc.number("x", c.contact_x[k], in(-0.3, 0.3), "m", "Ahead of the base origin.");
                  sc.number("z", c.contact_z[k], above(0.72, 1.3), "m", "Above the floor: above the hip roll axis.");
                  sc.rule(c.contact_z[k] > min_z, "z", c.contact_z[k],
                          "must be > " + schema::format_number(min_z) + " m (above the joint axes it uses)");
                });
              }
              const double neck_x = c.contact_x[static_cast<std::size_t>(ContactPoint::neck)];
              s.rule(std::fabs(neck_x + 0.038) >= 0.02, "neck.x", neck_x,
                     "must be at least 2 cm from the head yaw axis (x = -0.038) to sense yaw");
            });
  v.section("filter", "The tremor filter.", [&](auto& s) { fields(s, c.filter); });
  v.section("detection", "When a push starts and ends.", [&](auto& s) { fields(s, c.detection); });
  v.section("adaptation", "Online personalisation of threshold, noise floor and gain (finding 7).",
            [&](auto& s) { fields(s, c.adaptation); });
  v.section("supervision", "The therapist's head-touch gestures.", [&](auto& s) { fields(s, c.supervision); });
  v.section("thermal", "What the estimator reports of the legs' heat and the knee's load (not a guard).", [&](auto& s) { fields(s, c.thermal); });
  v.number("calibration_duration", c.calibration_duration, in(0.1, 30.0), "s", "No-touch averaging of the holding torque.");
  v.number("calibration_max_std", c.calibration_max_std, above(0.0, 10.0), "N m",
           "A noisier knee load during calibration means someone touched the robot.");
  v.number("pose_tolerance", c.pose_tolerance, above(0.0, 0.5), "rad",
           "A commanded pose further than this from the calibrated one needs a new calibration.");
  v.rule(c.adaptation.reference_force > c.detection.deadband + 1.0, "adaptation.reference_force",
         c.adaptation.reference_force, "must exceed detection.deadband + 1 N");
}

/// The estimator's whole configuration: its settings plus what the controller shares with the
/// other parts (the motion limits and the control cycle).
template <class V>
void fields(V& v, IntentConfig& c) {
  using schema::above;
  v.section("limits", "", [&](auto& s) { fields(s, c.limits); });
  v.number("sample_period", c.sample_period, above(0.001, 0.2), "s", "The control cycle the filters are designed for.");
  fields(v, static_cast<IntentSettings&>(c));
  const double nyquist = 0.5 / c.sample_period;
  for (std::size_t i = 0; i < c.filter.notch_hz.size(); ++i) {
    v.rule(c.filter.notch_hz[i] <= 0.9 * nyquist, "filter.notch_hz[" + std::to_string(i) + "]", c.filter.notch_hz[i],
           "must be <= 0.9 Nyquist = " + schema::format_number(0.9 * nyquist) + " Hz");
  }
  v.rule(c.filter.lowpass_hz <= 0.9 * nyquist, "filter.lowpass_hz", c.filter.lowpass_hz,
         "must be <= 0.9 Nyquist = " + schema::format_number(0.9 * nyquist) + " Hz");
  v.rule(c.detection.velocity_cutoff_hz <= nyquist, "detection.velocity_cutoff_hz", c.detection.velocity_cutoff_hz,
         "must be <= Nyquist = " + schema::format_number(nyquist) + " Hz");
}

}  // namespace walkmate::intent
