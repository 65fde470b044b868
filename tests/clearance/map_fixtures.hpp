#pragma once
// Shared helpers for the clearance tests: the real maps and brute-force references.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "walkmate/core/sensor_data.hpp"
#include "walkmate/core/sensor_layout.hpp"
#include "walkmate/map/occupancy_grid.hpp"

namespace walkmate::test {

// Ranges a laser of `layout` would measure at map_T_base in `world` (march in 5 mm steps).
inline SensorFrame simulate(const OccupancyGrid& world, const SensorLayout& layout, const Pose2& map_T_base, double stamp) {
  SensorFrame f;
  for (std::size_t i = 0; i < layout.lasers.size(); ++i) {
    const LaserSpec& s = layout.lasers[i];
    const Pose2 m = map_T_base * s.base_T_sensor;
    f.lasers[i].stamp = stamp;
    f.lasers[i].value.beam_count = s.beam_count;
    for (int b = 0; b < s.beam_count; ++b) {
      const double a = m.yaw + s.beam_angle(b);
      double r = s.range_min_m;
      while (r < s.range_max_m && world.at_world(m.position() + Vec2{std::cos(a), std::sin(a)} * r) != Cell::occupied) r += 0.005;
      f.lasers[i].value.ranges[static_cast<std::size_t>(b)] = static_cast<float>(std::min(r, s.range_max_m));
    }
  }
  return f;
}


inline OccupancyGrid load_map(const std::string& name) {
  return load_map_server(std::string(WALKMATE_MAPS_DIR) + "/" + name + ".yaml");
}

inline bool is_obstacle(Cell c, bool unknown_is_obstacle = true) {
  return c == Cell::occupied || (c == Cell::unknown && unknown_is_obstacle);
}

/// Brute-force distance (m) from map point p to the nearest obstacle square or the outside of
/// the grid, searching all cells within `radius` of p; returns `radius` when nothing is closer.
inline double brute_force_distance(const OccupancyGrid& g, Vec2 p, double radius, bool unknown_is_obstacle = true) {
  const Vec2 q = g.map_T_grid().inverse_transform(p);
  const double res = g.resolution();
  const double W = g.width() * res, H = g.height() * res;
  if (q.x < 0 || q.y < 0 || q.x > W || q.y > H) return 0.0;
  double best = std::min({radius, q.x, q.y, W - q.x, H - q.y});
  const int c0 = std::max(0, static_cast<int>(std::floor((q.x - radius) / res)));
  const int c1 = std::min(g.width() - 1, static_cast<int>(std::floor((q.x + radius) / res)));
  const int r0 = std::max(0, static_cast<int>(std::floor((q.y - radius) / res)));
  const int r1 = std::min(g.height() - 1, static_cast<int>(std::floor((q.y + radius) / res)));
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      if (!is_obstacle(g.at(c, r), unknown_is_obstacle)) continue;
      const double dx = std::max({c * res - q.x, q.x - (c + 1) * res, 0.0});
      const double dy = std::max({r * res - q.y, q.y - (r + 1) * res, 0.0});
      best = std::min(best, std::hypot(dx, dy));
    }
  }
  return best;
}

}  // namespace walkmate::test

namespace walkmate::test {

/// A sub-grid of g: cols [c0, c0 + w), rows [r0, r0 + h), placed where it was in the map.
inline OccupancyGrid crop(const OccupancyGrid& g, int c0, int r0, int w, int h) {
  const Vec2 corner = g.map_T_grid().transform({c0 * g.resolution(), r0 * g.resolution()});
  OccupancyGrid out(w, h, g.resolution(), Pose2{corner.x, corner.y, g.map_T_grid().yaw}, Cell::unknown);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) out.set(c, r, g.at(c0 + c, r0 + r));
  return out;
}

}  // namespace walkmate::test
