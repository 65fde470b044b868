// Pieces every baseline shares: the motion limits and the robot's own clearance estimate.
#include <algorithm>
#include <cmath>
#include <limits>

#include "walkmate/control/baseline_controllers.hpp"

namespace walkmate {

Twist2 limit_command(const Twist2& wanted, const Twist2& previous, const MotionLimits& limits, double dt) noexcept {
  Twist2 w = wanted;
  if (!is_finite(w)) w = {};
  const double s = w.speed();
  if (s > limits.max_speed) {
    w.vx *= limits.max_speed / s;
    w.vy *= limits.max_speed / s;
  }
  w.omega = std::clamp(w.omega, -limits.max_omega, limits.max_omega);
  Vec2 dv = w.linear() - previous.linear();
  const double max_dv = limits.max_accel * dt;
  if (norm(dv) > max_dv) dv = normalized(dv) * max_dv;
  const double max_dw = limits.max_alpha * dt;
  const double dw = std::clamp(w.omega - previous.omega, -max_dw, max_dw);
  return {previous.vx + dv.x, previous.vy + dv.y, previous.omega + dw};
}

void ClearanceEstimate::configure(const OccupancyGrid& prior_map, const BaselineConfig& config) {
  auto field = std::make_shared<DistanceField>();  // a new one: a shared one stays as it was
  field->build(prior_map, true, 5.0);
  field_ = std::move(field);
  footprint_ = Footprint(config.footprint);
  layout_ = config.layout;
  timeout_ = config.sensor_timeout_s;
  // Points along the footprint's outline: the field is a point query, the footprint is a shape.
  outline_.clear();
  const auto& v = footprint_.vertices();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 a = v[i], b = v[(i + 1) % v.size()];
    const int n = std::max(1, static_cast<int>(std::ceil(norm(b - a) / config.outline_step_m)));
    for (int k = 0; k < n; ++k) outline_.push_back(a + (b - a) * (static_cast<double>(k) / n));
  }
}

namespace {
// Distance from a base-frame point to the convex footprint outline (0 inside).
double to_footprint(const std::vector<Vec2>& poly, Vec2 p) noexcept {
  bool inside = true;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 a = poly[i], b = poly[(i + 1) % poly.size()];
    if (cross(b - a, p - a) < 0.0) inside = false;
    const Vec2 ab = b - a;
    const double t = std::clamp(dot(p - a, ab) / std::max(squared_norm(ab), 1e-12), 0.0, 1.0);
    best = std::min(best, norm(p - (a + ab * t)));
  }
  return inside ? 0.0 : best;
}
}  // namespace

double ClearanceEstimate::estimate(double now, const Pose2& map_T_base, const SensorFrame& sensors,
                                   Vec2& direction) const noexcept {
  double d = std::numeric_limits<double>::infinity();
  Vec2 nearest_base{1.0, 0.0};
  Vec2 from_base{0.0, 0.0};
  for (const Vec2& p : outline_) {
    Vec2 g;
    const double dp = field_->distance_and_gradient(map_T_base.transform(p), g);
    if (dp < d) {
      d = dp;
      // The gradient points away from the obstacle: the obstacle lies against it.
      nearest_base = p - map_T_base.inverse().rotate_vector(g) * dp;
      from_base = p;
    }
  }
  const auto& verts = footprint_.vertices();
  for (std::size_t i = 0; i < layout_.lasers.size() && i < sensors.lasers.size(); ++i) {
    const auto& f = sensors.lasers[i];
    if (!f.fresh(now, timeout_)) continue;
    const LaserSpec& spec = layout_.lasers[i];
    for (int b = 0; b < f.value.beam_count && b < spec.beam_count; ++b) {
      const double r = static_cast<double>(f.value.ranges[static_cast<std::size_t>(b)]);
      if (!std::isfinite(r) || r >= spec.range_max_m || r < 0.0) continue;
      const double a = spec.beam_angle(b);
      const Vec2 p = spec.base_T_sensor.transform({r * std::cos(a), r * std::sin(a)});
      const double dp = to_footprint(verts, p);
      if (dp < d) {
        d = dp;
        nearest_base = p;
        from_base = {};
      }
    }
  }
  for (std::size_t i = 0; i < layout_.sonars.size() && i < sensors.sonars.size(); ++i) {
    const auto& s = sensors.sonars[i];
    if (!s.fresh(now, timeout_)) continue;
    const SonarSpec& spec = layout_.sonars[i];
    const double r = static_cast<double>(s.value.range);
    if (!std::isfinite(r) || r >= spec.range_max_m || r < 0.0) continue;
    const Vec2 p = spec.base_T_sensor.transform({r, 0.0});
    const double dp = to_footprint(verts, p);
    if (dp < d) {
      d = dp;
      nearest_base = p;
      from_base = {};
    }
  }
  if (sensors.contacts.received()) {
    for (std::size_t i = 0; i < layout_.bumpers.size() && i < sensors.contacts.value.bumpers.size(); ++i) {
      if (sensors.contacts.value.bumpers[i]) {
        d = 0.0;
        nearest_base = layout_.bumpers[i].base_T_sensor.position();
        from_base = {};
      }
    }
  }
  direction = normalized(nearest_base - from_base);
  return std::isfinite(d) ? d : 5.0;
}

double ClearanceEstimate::compliance(const ComplianceLaw& law, const StepInput& in, StepOutput& out) const noexcept {
  Vec2 dir;
  const double d = estimate(in.now, in.map_T_base.value, in.sensors, dir);
  out.clearance_m = d;
  out.obstacle_direction = dir;
  out.compliance = law.value(d);
  return out.compliance;
}

}  // namespace walkmate
