#include "walkmate/safety/stop_generator.hpp"

#include <algorithm>
#include <cmath>

namespace walkmate {

Twist2 decelerate(const Twist2& from, const MotionLimits& limits, double dt) noexcept {
  if (!is_finite(from)) return {};
  if (!(std::isfinite(dt) && dt > 0.0)) return from;
  const double speed = from.speed(), dv = limits.max_accel * dt;
  // Along the direction of motion, so the path does not bend while braking.
  const double keep = speed > dv ? (speed - dv) / speed : 0.0;
  const double dw = limits.max_alpha * dt;
  const double w = from.omega > 0.0 ? std::max(0.0, from.omega - dw) : std::min(0.0, from.omega + dw);
  return {from.vx * keep, from.vy * keep, w};
}

int cycles_to_stop(const Twist2& from, const MotionLimits& limits, double dt) noexcept {
  if (!is_finite(from) || !(dt > 0.0)) return 0;
  const double n = std::max(from.speed() / (limits.max_accel * dt), std::fabs(from.omega) / (limits.max_alpha * dt));
  return static_cast<int>(std::ceil(n - 1e-9));
}

}  // namespace walkmate
