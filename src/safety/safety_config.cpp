#include "walkmate/safety/safety_config.hpp"

#include <cmath>
#include <sstream>

namespace walkmate {

namespace {
template <class T>
std::string bad(const std::string& key, T value, const char* rule) {
  std::ostringstream s;
  s << "safety." << key << " = " << value << ": " << rule;
  return s.str();
}
bool in(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }
std::string indexed(const char* key, std::size_t i) { return std::string(key) + "[" + std::to_string(i) + "]"; }
}  // namespace

std::string check(const SafetyConfig& c) {
  if (std::string m = check(c.limits); !m.empty()) return "safety." + m;
  const struct {
    const char* key;
    double value;
  } timeouts[] = {{"timeouts.odometry_s", c.timeouts.odometry_s}, {"timeouts.laser_s", c.timeouts.laser_s},
                  {"timeouts.sonar_s", c.timeouts.sonar_s},       {"timeouts.joints_s", c.timeouts.joints_s},
                  {"timeouts.touch_s", c.timeouts.touch_s},       {"timeouts.person_s", c.timeouts.person_s}};
  for (const auto& t : timeouts) {
    if (!in(t.value, 1e-3, 10.0)) return bad(t.key, t.value, "must be in [0.001, 10] s");
  }
  for (std::size_t i = 0; i < c.laser_beams.size(); ++i) {
    if (c.laser_beams[i] < 0 || c.laser_beams[i] > kMaxBeamsPerLaser) {
      return bad(indexed("laser_beams", i), c.laser_beams[i], "must be in [0, kMaxBeamsPerLaser = 64]");
    }
  }
  if (c.sonar_count < 0 || c.sonar_count > kMaxSonars) return bad("sonar_count", c.sonar_count, "must be in [0, 4]");
  if (!in(c.max_plausible_speed, 0.1, 10.0)) return bad("max_plausible_speed", c.max_plausible_speed, "must be in [0.1, 10] m/s");
  if (!in(c.max_plausible_omega, 0.1, 20.0)) return bad("max_plausible_omega", c.max_plausible_omega, "must be in [0.1, 20] rad/s");
  for (std::size_t i = 0; i < c.joint_angles.size(); ++i) {
    const JointRange& r = c.joint_angles[i];
    if (!in(r.lower, -7.0, 7.0) || !in(r.upper, -7.0, 7.0) || r.lower >= r.upper) {
      return bad(indexed("joint_angles", i) + ".lower", r.lower, "must be finite, in [-7, 7] rad and < upper");
    }
  }
  if (!in(c.angle_margin_rad, 0.0, 1.0)) return bad("angle_margin_rad", c.angle_margin_rad, "must be in [0, 1] rad");
  if (!in(c.max_current_a, 0.1, 100.0)) return bad("max_current_a", c.max_current_a, "must be in [0.1, 100] A");
  if (!in(c.temperature_c.lower, -100.0, 300.0) || !in(c.temperature_c.upper, -100.0, 300.0) ||
      c.temperature_c.lower >= c.temperature_c.upper) {
    return bad("temperature_c.lower", c.temperature_c.lower, "must be finite and < temperature_c.upper");
  }
  if (!in(c.frozen_after_s, 0.05, 60.0)) return bad("frozen_after_s", c.frozen_after_s, "must be in [0.05, 60] s");
  if (!in(c.stop_distance_m, 0.0, 2.0)) return bad("stop_distance_m", c.stop_distance_m, "must be in [0, 2] m");
  const ThermalConfig& t = c.thermal;
  if (!in(t.warn_c, 0.0, 200.0)) return bad("thermal.warn_c", t.warn_c, "must be in [0, 200] deg C");
  if (!in(t.stop_c, 0.0, 200.0) || t.stop_c <= t.warn_c) return bad("thermal.stop_c", t.stop_c, "must be in [0, 200] deg C and > warn_c");
  if (!in(t.hysteresis_c, 0.0, t.stop_c - t.warn_c)) {
    return bad("thermal.hysteresis_c", t.hysteresis_c, "must be in [0, stop_c - warn_c]");
  }
  if (!in(t.min_factor, 0.0, 1.0)) return bad("thermal.min_factor", t.min_factor, "must be in [0, 1]");
  for (std::size_t i = 0; i < t.status_factor.size(); ++i) {
    if (!in(t.status_factor[i], 0.0, 1.0)) return bad(indexed("thermal.status_factor", i), t.status_factor[i], "must be in [0, 1]");
  }
  if (!in(c.max_dt_s, 1e-3, 1.0)) return bad("max_dt_s", c.max_dt_s, "must be in [0.001, 1] s");
  if (!in(c.nominal_dt_s, 1e-3, c.max_dt_s)) return bad("nominal_dt_s", c.nominal_dt_s, "must be in [0.001, max_dt_s] s");
  return {};
}

}  // namespace walkmate
