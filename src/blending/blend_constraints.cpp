#include "blending/blend_constraints.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace walkmate::blending {

namespace {
// A direction shorter than this is "unknown" (callers pass (0,0) for none).
constexpr double kMinDirection = 0.5;
constexpr double kMinGradient = 1e-6;

double toward_zero(double value, double step) {
  return value > 0.0 ? std::max(0.0, value - step) : std::min(0.0, value + step);
}
}  // namespace

bool valid_input(const BlendInput& in) noexcept {
  return is_finite(in.intent) && is_finite(in.previous) && (!in.corridor_valid || is_finite(in.corridor)) &&
         std::isfinite(in.dt) && in.dt > 0.0 && in.dt <= 1.0 && !std::isnan(in.clearance_m) &&
         in.clearance_m > -std::numeric_limits<double>::infinity() && is_finite(in.obstacle_direction) && is_finite(in.clearance_gradient) &&
         std::isfinite(in.speed_factor) && in.speed_factor >= 0.0 && in.speed_factor <= 1.0 &&
         is_finite(in.keep_off_direction) && std::isfinite(in.keep_off_speed_mps);
}

namespace {
// The rotation-aware rule (pose_clearance.hpp) against the plane at distance d along n; only
// SLSQP reads it, and only when it was asked for and has a footprint.
void set_pose_rule(const BlendConfig& c, Vec2 n, double d, PoseRule& rule) noexcept {
  const int count = static_cast<int>(c.footprint.size());
  if (c.solver != BlendSolver::slsqp || !c.rotation_clearance || count == 0 || count > kMaxPoseVertices) return;
  rule.active = true;
  rule.n = n;
  rule.vertices = c.footprint.data();
  rule.count = count;
  rule.plane = support(rule.vertices, count, n) + d;
  rule.margin = c.stop_distance_m;
  rule.horizon = c.horizon_s;
  rule.radius = c.angular_radius_m;
}
}  // namespace

void build_problem(const BlendConfig& c, const BlendInput& in, double R, bool with_obstacle_rules,
                   BlendProblem& p) noexcept {
  const double r = c.angular_radius_m, f = in.speed_factor, dt = in.dt;
  const MotionLimits& lim = c.limits;
  const Twist2 uc = in.corridor_valid ? in.corridor : Twist2{};
  p.compliance = R;
  p.smoothing = c.smoothing_weight;
  p.xh[0] = in.intent.vx, p.xh[1] = in.intent.vy, p.xh[2] = r * in.intent.omega;
  p.xc[0] = uc.vx, p.xc[1] = uc.vy, p.xc[2] = r * uc.omega;
  p.xp[0] = in.previous.vx, p.xp[1] = in.previous.vy, p.xp[2] = r * in.previous.omega;

  PlanarSet& s = p.planar;
  s = PlanarSet{};
  p.pose = PoseRule{};
  s.add_disc({0.0, 0.0}, lim.max_speed * f, ActiveConstraint::speed);
  const Vec2 vp = in.previous.linear();
  const double dv = lim.max_accel * dt;
  if (c.accel_mode == AccelMode::norm) {
    s.add_disc(vp, dv, ActiveConstraint::acceleration);
  } else {
    s.add_plane({1.0, 0.0}, vp.x + dv, ActiveConstraint::acceleration);
    s.add_plane({-1.0, 0.0}, -vp.x + dv, ActiveConstraint::acceleration);
    s.add_plane({0.0, 1.0}, vp.y + dv, ActiveConstraint::acceleration);
    s.add_plane({0.0, -1.0}, -vp.y + dv, ActiveConstraint::acceleration);
  }
  if (!c.allow_backward) s.add_plane({c.reversed ? 1.0 : -1.0, 0.0}, 0.0, ActiveConstraint::backward);
  if (!c.allow_lateral) {
    s.add_plane({0.0, 1.0}, c.lateral_correction_mps, ActiveConstraint::lateral);
    s.add_plane({0.0, -1.0}, c.lateral_correction_mps, ActiveConstraint::lateral);
  }

  const double d = in.clearance_m;
  if (with_obstacle_rules && std::isfinite(d)) {
    const bool has_n = norm(in.obstacle_direction) >= kMinDirection;
    const Vec2 n = normalized(in.obstacle_direction);
    Vec2 g = in.clearance_gradient;
    if (norm(g) < kMinGradient) g = has_n ? -n : Vec2{};
    const bool has_g = norm(g) >= kMinGradient;
    if (d >= c.stop_distance_m) {
      // d + T (g . v) >= d_stop  <=>  -g . v <= (d - d_stop) / T
      if (has_g) s.add_plane(-g, (d - c.stop_distance_m) / c.horizon_s, ActiveConstraint::clearance);
      if (has_n) set_pose_rule(c, n, d, p.pose);
    } else if (has_n) {
      s.add_plane(n, 0.0, ActiveConstraint::clearance);
      if (c.stop_leave_angle_rad > 0.0) {
        // Away from the obstacle within 90 deg - angle of its normal: two half-planes through
        // the origin (n turned both ways by the angle). As the directional rule below, reached
        // as fast as the deceleration limit allows, so a base sliding along it slows instead
        // of making the problem infeasible.
        for (const double a : {c.stop_leave_angle_rad, -c.stop_leave_angle_rad}) {
          const Vec2 m = rotate(n, a);
          s.add_plane(m, std::max(0.0, dot(m, vp) - dv), ActiveConstraint::clearance);
        }
      }
    } else if (has_g) {
      s.add_plane(-g, 0.0, ActiveConstraint::clearance);
    } else {
      // Inside the stop distance with no idea where the obstacle is: no linear motion.
      s.add_disc({0.0, 0.0}, 0.0, ActiveConstraint::clearance);
    }
    if (has_n) {
      // The study's reduction, reached as fast as the deceleration limit allows: when the
      // person lets go near an obstacle the toward component falls by max_accel dt per cycle
      // instead of making the problem infeasible.
      const double reduced = R * std::max(0.0, dot(n, in.intent.linear()));
      s.add_plane(n, std::max(reduced, dot(n, vp) - dv), ActiveConstraint::obstacle_direction);
    }
  }

  if (with_obstacle_rules && norm(in.keep_off_direction) >= kMinDirection) {
    // As the study's reduction above: reached as fast as the deceleration limit allows, so the
    // problem stays feasible when the person walks up to the base.
    const Vec2 k = normalized(in.keep_off_direction);
    s.add_plane(k, std::max(in.keep_off_speed_mps, dot(k, vp) - dv), ActiveConstraint::proxemics);
  }

  const double w0 = r * lim.max_omega * f, wp = r * in.previous.omega, dw = r * lim.max_alpha * dt;
  p.x2_lo = std::max(-w0, wp - dw);
  p.x2_hi = std::min(w0, wp + dw);
}

void yield_keep_off(PlanarSet& s, Vec2 target, double tol) noexcept {
  int i = -1;
  for (int k = 0; k < s.plane_count; ++k) {
    if (s.planes[static_cast<std::size_t>(k)].kind == ActiveConstraint::proxemics) i = k;
  }
  Projection probe;
  if (i < 0 || project(s, target, tol, probe)) return;
  HalfPlane& h = s.planes[static_cast<std::size_t>(i)];
  double lo = h.b;
  h.b = std::numeric_limits<double>::max();
  if (!project(s, target, tol, probe)) return;  // infeasible without it too: the blend stops
  double hi = dot(h.a, probe.point);  // feasible: the best point without the plane
  for (int k = 0; k < 8; ++k) {
    const double mid = 0.5 * (lo + hi);
    h.b = mid;
    if (project(s, target, tol, probe)) {
      hi = mid;
    } else {
      lo = mid;
    }
  }
  h.b = hi;
}

void blend_target(const BlendProblem& p, double x[3]) noexcept {
  const double R = p.compliance, w = p.smoothing;
  for (int i = 0; i < 3; ++i) x[i] = (R * p.xh[i] + (1.0 - R) * p.xc[i] + w * p.xp[i]) / (1.0 + w);
}

Twist2 safe_stop(const BlendConfig& c, const Twist2& previous, double dt) noexcept {
  const double dv = c.limits.max_accel * dt;
  Twist2 out;
  if (c.accel_mode == AccelMode::norm) {
    const double speed = previous.speed();
    const double keep = speed > dv ? (speed - dv) / speed : 0.0;
    out.vx = previous.vx * keep;
    out.vy = previous.vy * keep;
  } else {
    out.vx = toward_zero(previous.vx, dv);
    out.vy = toward_zero(previous.vy, dv);
  }
  out.omega = toward_zero(previous.omega, c.limits.max_alpha * dt);
  return out;
}

}  // namespace walkmate::blending
