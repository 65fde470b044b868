#include "controller/blind_lead_limit.hpp"

#include "controller/approach_limit.hpp"

#include <algorithm>
#include <cmath>

namespace walkmate {

bool unseen_by_lasers(const SensorLayout& layout, double direction_rad) noexcept {
  for (const LaserSpec& l : layout.lasers) {
    if (std::fabs(wrap_angle(direction_rad - l.base_T_sensor.yaw)) <= 0.5 * l.fov_rad) return false;
  }
  return true;
}

BlindLeadResult blind_lead_limited(Twist2& proposed, const SensorLayout& layout, const SensorFrame& sensors,
                                   const Footprint& footprint, double T, double stop_distance_m,
                                   double max_accel_mps2) noexcept {
  BlindLeadResult out;
  if (!(T > 0.0) || !(max_accel_mps2 > 0.0)) return out;
  const double a = max_accel_mps2;
  const std::size_t n = std::min(layout.sonars.size(), sensors.sonars.size());
  for (std::size_t i = 0; i < n; ++i) {
    const SonarSpec& spec = layout.sonars[i];
    if (!unseen_by_lasers(layout, spec.base_T_sensor.yaw)) continue;
    const Vec2 axis{std::cos(spec.base_T_sensor.yaw), std::sin(spec.base_T_sensor.yaw)};
    const double lead = dot(proposed.linear(), axis);
    if (!(lead > 0.0)) continue;
    const Stamped<SonarReading>& echo = sensors.sonars[i];
    const double r = echo.received() && echo.value.range >= 0.0f ? std::min<double>(echo.value.range, spec.range_max_m) : 0.0;
    // The echo is measured from the sonar; the shell reaches support() beyond the base origin.
    const double beyond_shell = r - (footprint.support(axis) - dot(spec.base_T_sensor.position(), axis));
    const double room = std::max(0.0, beyond_shell - stop_distance_m);
    const double allowed = speed_for_room_mps(room, T, a);
    if (lead <= allowed) continue;
    proposed.vx -= (lead - allowed) * axis.x;
    proposed.vy -= (lead - allowed) * axis.y;
    out.limited = true;
    out.blocked = out.blocked || !(room > 0.0);
  }
  return out;
}

}  // namespace walkmate
