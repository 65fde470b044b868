#pragma once
// The blend's hard constraints restated from the specification (blender.hpp), independently of
// the implementation, for the randomized tests.
#include <algorithm>
#include <cmath>

#include "walkmate/blending/blender.hpp"

namespace walkmate::test {

/// Largest violation (m/s, rad/s) of the rules that hold for every non-safe-stop answer.
/// With check_angular false the yaw rules are skipped (the yaw-only safe stop).
inline double blend_violation(const BlendConfig& c, const BlendInput& in, const ComplianceLaw& law,
                              const Twist2& u, bool check_angular = true) {
  const double dt = in.dt, f = in.speed_factor, R = law.value(in.clearance_m);
  const Vec2 v = u.linear(), vp = in.previous.linear(), dv = v - vp;
  double worst = 0.0;
  auto over = [&](double amount) { worst = std::max(worst, amount); };
  over(norm(v) - c.limits.max_speed * f);
  if (check_angular) {
    over(std::fabs(u.omega) - c.limits.max_omega * f);
    over(std::fabs(u.omega - in.previous.omega) - c.limits.max_alpha * dt);
  }
  if (c.accel_mode == AccelMode::norm) {
    over(norm(dv) - c.limits.max_accel * dt);
  } else {
    over(std::max(std::fabs(dv.x), std::fabs(dv.y)) - c.limits.max_accel * dt);
  }
  if (!c.allow_backward) over(-v.x);
  if (!c.allow_lateral) over(std::fabs(v.y));
  const double d = in.clearance_m;
  const bool has_n = norm(in.obstacle_direction) >= 0.5;
  const Vec2 n = normalized(in.obstacle_direction);
  Vec2 g = in.clearance_gradient;
  if (norm(g) < 1e-6) g = has_n ? -n : Vec2{};
  if (std::isfinite(d)) {
    if (has_n) over(dot(n, v) - std::max(R * std::max(0.0, dot(n, in.intent.linear())), dot(n, vp) - c.limits.max_accel * dt));
    if (d >= c.stop_distance_m) {
      if (norm(g) > 0.0) over(-(d + c.horizon_s * dot(g, v) - c.stop_distance_m) / (c.horizon_s * norm(g)));
    } else if (has_n) {
      over(dot(n, v));
    } else if (norm(g) > 0.0) {
      over(-dot(normalized(g), v));
    } else {
      over(norm(v));
    }
  }
  return worst;
}

/// The safe stop: decelerating at (not beyond) the limits, never speeding up, never reversing.
inline double safe_stop_violation(const BlendConfig& c, const BlendInput& in, const Twist2& u) {
  const double dv = c.limits.max_accel * in.dt, dw = c.limits.max_alpha * in.dt;
  const Twist2& p = in.previous;
  double worst = 0.0;
  auto over = [&](double amount) { worst = std::max(worst, amount); };
  if (c.accel_mode == AccelMode::norm) {
    over(std::fabs(u.speed() - std::max(0.0, p.speed() - dv)));
    over(norm(u.linear() - p.linear()) - dv);
  } else {
    over(std::fabs(std::fabs(u.vx) - std::max(0.0, std::fabs(p.vx) - dv)));
    over(std::fabs(std::fabs(u.vy) - std::max(0.0, std::fabs(p.vy) - dv)));
  }
  over(-u.vx * p.vx);  // same sign (or zero)
  over(-u.vy * p.vy);
  over(std::fabs(u.omega) - std::fabs(p.omega));
  over(std::fabs(u.omega - p.omega) - dw);
  return worst;
}

}  // namespace walkmate::test
