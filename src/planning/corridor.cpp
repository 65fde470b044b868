#include "walkmate/planning/corridor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace walkmate {

bool project(const Corridor& c, Vec2 map_p, CorridorProjection& out) noexcept {
  if (c.size == 0 || !is_finite(map_p)) return false;
  if (c.size == 1) {
    const CorridorPoint& q = c.points[0];
    out = {0, 0.0, q.pose.position(), norm(map_p - q.pose.position()), q.lateral_tolerance};
    return true;
  }
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < c.size; ++i) {
    const CorridorPoint &a = c.points[i], &b = c.points[i + 1];
    const Vec2 ab = b.pose.position() - a.pose.position();
    const double l2 = squared_norm(ab);
    const double t = l2 > 0.0 ? std::clamp(dot(map_p - a.pose.position(), ab) / l2, 0.0, 1.0) : 0.0;
    const Vec2 q = a.pose.position() + ab * t;
    const double d2 = squared_norm(map_p - q);
    if (d2 < best) {
      best = d2;
      const double side = cross(ab, map_p - a.pose.position()) >= 0.0 ? 1.0 : -1.0;
      out = {i, a.s + (b.s - a.s) * t, q, side * std::sqrt(d2),
             a.lateral_tolerance + (b.lateral_tolerance - a.lateral_tolerance) * t};
    }
  }
  return true;
}

Pose2 pose_at(const Corridor& c, double s) noexcept {
  if (c.size == 0) return {};
  if (s <= c.points[0].s) return c.points[0].pose;
  for (std::size_t i = 0; i + 1 < c.size; ++i) {
    const CorridorPoint &a = c.points[i], &b = c.points[i + 1];
    if (s <= b.s) {
      const double t = b.s > a.s ? (s - a.s) / (b.s - a.s) : 0.0;
      const Vec2 p = a.pose.position() + (b.pose.position() - a.pose.position()) * t;
      return {p.x, p.y, wrap_angle(a.pose.yaw + wrap_angle(b.pose.yaw - a.pose.yaw) * t)};
    }
  }
  return c.points[c.size - 1].pose;
}

Pose2 carrot(const Corridor& c, const CorridorProjection& pr) noexcept {
  return pose_at(c, std::min(c.points[c.size - 1].s, pr.s + c.carrot_distance));
}

Twist2 suggest(const Corridor& c, const Pose2& map_T_base, double pace) noexcept {
  CorridorProjection pr;
  if (!is_finite(map_T_base) || !project(c, map_T_base.position(), pr)) return {};
  return suggest(c, pr, map_T_base, pace);
}

Twist2 suggest(const Corridor& c, const CorridorProjection& pr, const Pose2& map_T_base, double pace) noexcept {
  if (c.size == 0 || !is_finite(map_T_base) || !std::isfinite(pace)) return {};
  const double end_s = c.points[c.size - 1].s;
  const Pose2 target = carrot(c, pr);
  const Vec2 to_carrot = target.position() - map_T_base.position();
  const double remaining = std::max(0.0, end_s - pr.s);
  // Slow to a stop over the last stretch; never overshoot the carrot in one second.
  double speed = std::max(0.0, pace);
  if (c.slow_down_distance > 0.0) speed *= std::min(1.0, remaining / c.slow_down_distance);
  speed = std::min(speed, norm(to_carrot));
  const Vec2 v_base = map_T_base.inverse_transform(map_T_base.position() + normalized(to_carrot) * speed);
  const double omega =
      std::clamp(c.yaw_gain * wrap_angle(target.yaw - map_T_base.yaw), -c.max_yaw_rate, c.max_yaw_rate);
  return {v_base.x, v_base.y, omega};
}

bool leads_along(const Twist2& u_c, const Twist2& u_h) noexcept { return dot(u_c.linear(), u_h.linear()) >= 0.0; }

}  // namespace walkmate
