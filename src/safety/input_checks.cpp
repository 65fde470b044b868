#include "safety/input_checks.hpp"

#include <cmath>

namespace walkmate::safety {

bool odometry_valid(const SafetyConfig& c, const Pose2& pose, const Twist2& velocity) noexcept {
  return is_finite(pose) && is_finite(velocity) && velocity.speed() <= c.max_plausible_speed &&
         std::fabs(velocity.omega) <= c.max_plausible_omega;
}

bool laser_valid(const LaserFrame& f, int expected_beams) noexcept {
  if (f.beam_count != expected_beams) return false;
  for (int i = 0; i < f.beam_count; ++i) {
    if (!(f.ranges[static_cast<std::size_t>(i)] >= 0.0F)) return false;  // NaN, negative, -inf
  }
  return true;
}

bool sonar_valid(const SonarReading& s) noexcept { return s.range >= 0.0F; }

bool joints_valid(const SafetyConfig& c, const JointSignals& j) noexcept {
  for (std::size_t i = 0; i < j.joints.size(); ++i) {
    const JointState& s = j.joints[i];
    const JointRange& r = c.joint_angles[i];
    const double lo = r.lower - c.angle_margin_rad, hi = r.upper + c.angle_margin_rad;
    if (!(s.sensed >= lo && s.sensed <= hi && s.commanded >= lo && s.commanded <= hi)) return false;
    if (!(s.current >= 0.0 && s.current <= c.max_current_a)) return false;
    if (!(s.temperature >= c.temperature_c.lower && s.temperature <= c.temperature_c.upper)) return false;
    if (s.temperature_status < 0 || s.temperature_status > 3) return false;
  }
  return true;
}

}  // namespace walkmate::safety
