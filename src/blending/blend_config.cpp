#include "walkmate/blending/blend_config.hpp"

#include <cmath>
#include <sstream>

namespace walkmate {

namespace {
template <class T>
std::string bad(const char* key, T value, const std::string& rule) {
  std::ostringstream s;
  s << "blend." << key << " = " << value << ": " << rule;
  return s.str();
}
bool in(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }
}  // namespace

std::string check(const BlendConfig& c) {
  if (std::string m = check(c.limits); !m.empty()) return "blend." + m;
  if (std::string m = check(c.compliance); !m.empty()) return "blend." + m;
  if (!in(c.smoothing_weight, 0.0, 100.0)) return bad("smoothing_weight", c.smoothing_weight, "must be in [0, 100]");
  if (!in(c.lateral_correction_mps, 0.0, 0.2)) {
    return bad("lateral_correction_mps", c.lateral_correction_mps, "must be in [0, 0.2] m/s");
  }
  if (!in(c.angular_radius_m, 1e-3, 2.0) ) return bad("angular_radius_m", c.angular_radius_m, "must be in [0.001, 2] m");
  if (!in(c.horizon_s, 1e-3, 10.0)) return bad("horizon_s", c.horizon_s, "must be in [0.001, 10] s");
  // While the clearance rule is active its bound (d - d_stop) / T falls at v / T per second;
  // the deceleration limit can follow it only if max_speed / T <= max_accel.
  const double needed = c.limits.max_speed / c.limits.max_accel;
  if (c.horizon_s < needed) {
    return bad("horizon_s", c.horizon_s, "must be >= max_speed / max_accel = " + std::to_string(needed) +
                                             " s so that the clearance rule stays reachable when braking");
  }
  if (!in(c.stop_distance_m, 0.0, 2.0)) return bad("stop_distance_m", c.stop_distance_m, "must be in [0, 2] m");
  if (!in(c.stop_leave_angle_rad, 0.0, 1.5)) return bad("stop_leave_angle_rad", c.stop_leave_angle_rad, "must be in [0, 1.5] rad");
  if (c.max_evaluations < 1 || c.max_evaluations > 100000) {
    return bad("max_evaluations", c.max_evaluations, "must be in [1, 100000]");
  }
  if (!in(c.max_time_s, 1e-6, 1.0) ) return bad("max_time_s", c.max_time_s, "must be in [1e-6, 1] s");
  if (!in(c.tolerance, 1e-15, 1e-3)) return bad("tolerance", c.tolerance, "must be in [1e-15, 1e-3] m/s");
  if (c.accel_mode != AccelMode::norm && c.accel_mode != AccelMode::per_axis) {
    return bad("accel_mode", static_cast<int>(c.accel_mode), "must be norm or per_axis");
  }
  if (c.solver != BlendSolver::exact && c.solver != BlendSolver::slsqp) {
    return bad("solver", static_cast<int>(c.solver), "must be exact or slsqp");
  }
  return {};
}

}  // namespace walkmate
