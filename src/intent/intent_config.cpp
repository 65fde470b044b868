#include "walkmate/intent/intent_config.hpp"

#include <cmath>
#include <sstream>

namespace walkmate::intent {

namespace {

struct Rule {
  const char* key;
  double value, lo, hi;
  bool open_lo;  // true: value must be > lo, else >= lo
};

std::string first_violation(const char* section, std::initializer_list<Rule> rules) {
  for (const Rule& r : rules) {
    const bool ok = std::isfinite(r.value) && (r.open_lo ? r.value > r.lo : r.value >= r.lo) && r.value <= r.hi;
    if (!ok) {
      std::ostringstream s;
      s << "intent." << section << "." << r.key << " = " << r.value << ": must be in " << (r.open_lo ? "(" : "[")
        << r.lo << ", " << r.hi << "]";
      return s.str();
    }
  }
  return {};
}

}  // namespace

std::string check(const IntentConfig& c) {
  std::string m = check(c.limits);
  if (!m.empty()) return "intent." + m;
  m = first_violation("", {{"sample_period", c.sample_period, 0.001, 0.2, true},
                           {"calibration_duration", c.calibration_duration, 0.1, 30.0, false},
                           {"calibration_max_std", c.calibration_max_std, 0.0, 10.0, true},
                           {"pose_tolerance", c.pose_tolerance, 0.0, 0.5, true}});
  if (!m.empty()) return m;
  for (int j = 0; j < kJointCount; ++j) {
    const JointModel& jm = c.joints[static_cast<std::size_t>(j)];
    const std::string section = std::string("joints.") + to_string(static_cast<JointId>(j));
    m = first_violation(section.c_str(), {{"gear_ratio", jm.gear_ratio, 0.0, 1000.0, true},
                                          {"torque_constant", jm.torque_constant, 0.0, 1.0, true},
                                          {"coulomb", jm.coulomb, 0.0, 10.0, false},
                                          {"viscous", jm.viscous, 0.0, 100.0, false},
                                          {"gravity_stiffness", jm.gravity_stiffness, -1000.0, 1000.0, false}});
    if (!m.empty()) return m;
    if (jm.sign != 1.0 && jm.sign != -1.0) {
      std::ostringstream s;
      s << "intent." << section << ".sign = " << jm.sign << ": must be 1 or -1";
      return s.str();
    }
  }
  for (int i = 0; i < kContactPointCount; ++i) {
    const std::string section = std::string("contacts.") + to_string(static_cast<ContactPoint>(i));
    // The lowest lever used is the hip roll's (0.681 m) or, for the neck, the head's (0.99 m).
    const double min_z = static_cast<ContactPoint>(i) == ContactPoint::neck ? 1.0 : 0.72;
    m = first_violation(section.c_str(), {{"z", c.contact_z[static_cast<std::size_t>(i)], min_z, 1.3, true},
                                          {"x", c.contact_x[static_cast<std::size_t>(i)], -0.3, 0.3, false}});
    if (!m.empty()) return m;
  }
  if (std::fabs(c.contact_x[static_cast<std::size_t>(ContactPoint::neck)] + 0.038) < 0.02)
    return "intent.contacts.neck.x: must be at least 2 cm from the head yaw axis (x = -0.038) to sense yaw";
  const double nyquist = 0.5 / c.sample_period;
  const FilterConfig& f = c.filter;
  m = first_violation("filter", {{"notch_hz[0]", f.notch_hz[0], 0.5, nyquist * 0.9, false},
                                 {"notch_hz[1]", f.notch_hz[1], 0.5, nyquist * 0.9, false},
                                 {"notch_hz[2]", f.notch_hz[2], 0.5, nyquist * 0.9, false},
                                 {"notch_q", f.notch_q, 0.3, 20.0, false}});
  if (!m.empty()) return m;
  if (f.lowpass_hz != 0.0) {
    m = first_violation("filter", {{"lowpass_hz", f.lowpass_hz, 0.5, nyquist * 0.9, false}});
    if (!m.empty()) return m;
  }
  const DetectionConfig& d = c.detection;
  m = first_violation("detection", {{"hysteresis", d.hysteresis, 0.0, 0.9, false},
                                    {"on_debounce", d.on_debounce, 0.0, 1.0, false},
                                    {"off_debounce", d.off_debounce, 0.0, 2.0, false},
                                    {"deadband", d.deadband, 0.0, 10.0, false},
                                    {"sign_deadzone", d.sign_deadzone, 0.0, 0.05, false},
                                    {"velocity_cutoff_hz", d.velocity_cutoff_hz, 0.1, nyquist, false},
                                    {"friction_velocity", d.friction_velocity, 0.0, 10.0, true}});
  if (!m.empty()) return m;
  const AdaptationConfig& a = c.adaptation;
  m = first_violation("adaptation", {{"reference_force", a.reference_force, 2.0, 100.0, false},
                                     {"time_constant", a.time_constant, 0.5, 3600.0, false},
                                     {"noise_time_constant", a.noise_time_constant, 0.5, 3600.0, false},
                                     {"gain_min", a.gain_min, 0.0, 1.0, true},
                                     {"gain_max", a.gain_max, 1.0, 20.0, false},
                                     {"threshold_min", a.threshold_min, 0.1, 30.0, false},
                                     {"threshold_max", a.threshold_max, a.threshold_min, 50.0, false},
                                     {"threshold_fraction", a.threshold_fraction, 0.05, 0.9, false},
                                     {"noise_multiplier", a.noise_multiplier, 1.0, 20.0, false}});
  if (!m.empty()) return m;
  if (a.reference_force <= d.deadband + 1.0) return "intent.adaptation.reference_force: must exceed detection.deadband + 1 N";
  const SupervisionConfig& s = c.supervision;
  m = first_violation("supervision", {{"lock_hold", s.lock_hold, 0.3, 10.0, false},
                                      {"tap_min", s.tap_min, 0.0, 0.5, false},
                                      {"tap_max", s.tap_max, s.tap_min, 1.0, true},
                                      {"triple_tap_window", s.triple_tap_window, 3.0 * s.tap_min, 5.0, true}});
  if (!m.empty()) return m;
  const ThermalWatchConfig& t = c.thermal;
  return first_violation("thermal", {{"warn_temperature", t.warn_temperature, 30.0, 120.0, false},
                                     {"limit_temperature", t.limit_temperature, t.warn_temperature, 130.0, true},
                                     {"min_speed_factor", t.min_speed_factor, 0.0, 1.0, false},
                                     {"prediction_horizon", t.prediction_horizon, 0.0, 3600.0, false},
                                     {"trend_time_constant", t.trend_time_constant, 0.1, 600.0, false},
                                     {"load_warn_current", t.load_warn_current, 0.0, 50.0, true},
                                     {"load_time_constant", t.load_time_constant, 0.1, 600.0, false},
                                     {"recover_hysteresis", t.recover_hysteresis, 0.0, 20.0, false}});
}

}  // namespace walkmate::intent
