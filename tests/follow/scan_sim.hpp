#pragma once
// Test support: ray casting of planar lasers against circles (legs, bodies, pillars) and wall
// segments, the same geometry a real scanner measures, with the nearest hit winning (so people
// occlude each other). Not a mock of the detector: it produces raw ranges only.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "walkmate/core/geometry.hpp"
#include "walkmate/core/sensor_data.hpp"
#include "walkmate/core/sensor_layout.hpp"

namespace walkmate::test {

struct Circle {
  Vec2 centre;
  double radius = 0.06;
};
struct Wall {
  Vec2 a, b;
};

struct Scene {
  std::vector<Circle> circles;
  std::vector<Wall> walls;
};

/// Distance along the unit ray (o, d) to the nearest hit, or +inf.
inline double cast_ray(const Scene& s, Vec2 o, Vec2 d) {
  double best = std::numeric_limits<double>::infinity();
  for (const Circle& c : s.circles) {
    const Vec2 f = o - c.centre;
    const double b = dot(f, d), cc = squared_norm(f) - c.radius * c.radius;
    const double disc = b * b - cc;
    if (disc < 0.0) continue;
    const double sq = std::sqrt(disc);
    double t = -b - sq;
    if (t <= 1e-9) t = -b + sq;  // the ray starts inside the circle
    if (t > 1e-9 && t < best) best = t;
  }
  for (const Wall& w : s.walls) {
    const Vec2 e = w.b - w.a;
    const double den = cross(d, e);
    if (std::fabs(den) < 1e-12) continue;
    const Vec2 ao = w.a - o;
    const double t = cross(ao, e) / den, u = cross(ao, d) / den;
    if (t > 1e-9 && u >= 0.0 && u <= 1.0 && t < best) best = t;
  }
  return best;
}

/// One laser's ranges; no return (beyond range_max) is reported as +inf. noise_std adds
/// Gaussian range noise from rng when rng is given.
inline std::vector<float> cast_scan(const LaserSpec& spec, const Pose2& map_T_base, const Scene& scene,
                                    std::mt19937* rng = nullptr, double noise_std = 0.0) {
  const Pose2 map_T_sensor = map_T_base * spec.base_T_sensor;
  std::vector<float> out(static_cast<std::size_t>(spec.beam_count));
  std::normal_distribution<double> noise(0.0, noise_std > 0.0 ? noise_std : 1.0);
  for (int i = 0; i < spec.beam_count; ++i) {
    const double a = map_T_sensor.yaw + spec.beam_angle(i);
    double r = cast_ray(scene, map_T_sensor.position(), Vec2{std::cos(a), std::sin(a)});
    if (std::isfinite(r) && rng != nullptr && noise_std > 0.0) r = std::max(0.0, r + noise(*rng));
    out[static_cast<std::size_t>(i)] = r < spec.range_max_m ? static_cast<float>(r) : std::numeric_limits<float>::infinity();
  }
  return out;
}

/// Fills the lasers of a SensorFrame (layout with <= 64 beams per laser) stamped at t.
inline void fill_frame(SensorFrame& frame, const SensorLayout& layout, const Pose2& map_T_base, const Scene& scene, double t,
                       std::mt19937* rng = nullptr, double noise_std = 0.0) {
  for (std::size_t i = 0; i < layout.lasers.size(); ++i) {
    const std::vector<float> r = cast_scan(layout.lasers[i], map_T_base, scene, rng, noise_std);
    LaserFrame& f = frame.lasers[i].value;
    f.beam_count = static_cast<int>(r.size());
    for (std::size_t k = 0; k < r.size(); ++k) f.ranges[k] = r[k];
    frame.lasers[i].stamp = t;
  }
}

/// A walking person's two legs: 0.2 m apart across the walking direction, swinging along it
/// with an amplitude that grows with speed (a stride of about 0.7 m at 1.2 m/s).
inline void add_legs(Scene& s, Vec2 centre, Vec2 velocity, double t, double leg_radius = 0.06) {
  const double speed = norm(velocity);
  const Vec2 h = speed > 0.05 ? velocity / speed : Vec2{1.0, 0.0};
  const Vec2 side{-h.y, h.x};
  const double swing = 0.18 * std::min(speed / 1.2, 1.0) * std::sin(2.0 * kPi * 0.9 * t);
  s.circles.push_back({centre + side * 0.1 + h * swing, leg_radius});
  s.circles.push_back({centre - side * 0.1 - h * swing, leg_radius});
}

/// A single 360-degree laser with the given beam count at the base origin.
inline SensorLayout ring_layout(int beams, double range_max = 10.0) {
  SensorLayout l;
  LaserSpec s;
  s.name = "ring";
  s.base_T_sensor = Pose2{};
  s.beam_count = beams;
  s.fov_rad = 2.0 * kPi;
  s.range_min_m = 0.05;
  s.range_max_m = range_max;
  s.rate_hz = 10.0;
  l.lasers.push_back(s);
  return l;
}

/// A base that follows the commanded twist within the trial's acceleration limits (docs/method.md
/// section 4: 0.3 m/s^2; ALMotion's 0.75 rad/s^2), integrated exactly per step.
struct Base {
  Pose2 pose;
  Twist2 v;
  void step(const Twist2& cmd, double dt) {
    const double dv = 0.3 * dt, dw = 0.75 * dt;
    Vec2 lin = cmd.linear() - v.linear();
    if (norm(lin) > dv) lin = lin * (dv / norm(lin));
    v = Twist2{v.vx + lin.x, v.vy + lin.y, v.omega + std::clamp(cmd.omega - v.omega, -dw, dw)};
    pose = integrate(pose, v, dt);
  }
};

}  // namespace walkmate::test
