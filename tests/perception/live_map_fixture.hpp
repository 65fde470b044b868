#pragma once
// Shared helpers for the LiveMap tests: a Pepper-configured map and ray-cast laser frames
// against simple shapes (circles for people, lines for walls).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "walkmate/perception/live_map.hpp"

namespace walkmate::test {

struct Circle {
  Vec2 centre;
  double radius;
};
/// An infinite wall y = a (horizontal) or x = a (vertical).
struct Wall {
  bool horizontal;
  double at;
};

/// Distance along the ray from o in direction d (unit) to the nearest shape, +inf if none.
inline double cast(Vec2 o, Vec2 d, const std::vector<Circle>& circles, const std::vector<Wall>& walls) {
  double best = std::numeric_limits<double>::infinity();
  for (const Circle& c : circles) {
    const Vec2 oc = o - c.centre;
    const double b = dot(oc, d), q = squared_norm(oc) - c.radius * c.radius, disc = b * b - q;
    if (disc < 0.0) continue;
    const double t = -b - std::sqrt(disc);
    if (t > 0.0) best = std::min(best, t);
  }
  for (const Wall& w : walls) {
    const double od = w.horizontal ? o.y : o.x, dd = w.horizontal ? d.y : d.x;
    if (std::fabs(dd) < 1e-12) continue;
    const double t = (w.at - od) / dd;
    if (t > 0.0) best = std::min(best, t);
  }
  return best;
}

/// The frame laser `index` of `layout` would report at map_T_base (no noise).
inline LaserFrame laser_frame(const SensorLayout& layout, int index, const Pose2& map_T_base,
                              const std::vector<Circle>& circles, const std::vector<Wall>& walls) {
  const LaserSpec& s = layout.lasers[static_cast<std::size_t>(index)];
  const Pose2 m = map_T_base * s.base_T_sensor;
  LaserFrame f;
  f.beam_count = s.beam_count;
  for (int i = 0; i < s.beam_count; ++i) {
    const double a = m.yaw + s.beam_angle(i);
    const double r = cast(m.position(), Vec2{std::cos(a), std::sin(a)}, circles, walls);
    f.ranges[static_cast<std::size_t>(i)] = r >= s.range_max_m ? std::numeric_limits<float>::infinity() : static_cast<float>(r);
  }
  return f;
}

/// A LiveMap with Pepper's layout; decay and rolling bounds as given (0 disables).
inline LiveMap pepper_map(double decay_time_s = 0.0, double rolling_half_extent_m = 0.0) {
  PerceptionConfig cfg;
  cfg.decay_time_s = decay_time_s;
  cfg.rolling_half_extent_m = rolling_half_extent_m;
  LiveMap m;
  m.configure(cfg, pepper_sensor_layout());
  return m;
}

inline constexpr double kLaserZ = 0.034;

}  // namespace walkmate::test
