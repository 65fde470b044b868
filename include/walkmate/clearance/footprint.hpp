#pragma once
// Pepper's base shell as a convex polygon in the base frame (base_footprint: on the floor under
// the knee axis, REP-103) extruded over the shell's height band. The default polygon is a
// rounded triangle fitted to docs/pepper-platform.md section 1.2 (see pepper_shell_polygon()).
#include <string>
#include <vector>

#include "walkmate/core/geometry.hpp"

namespace walkmate {

/// The real-time queries transform the polygon into fixed-size arrays of this capacity.
inline constexpr int kMaxFootprintVertices = 32;

/// Pepper's shell (docs/pepper-platform.md 1.2, hull of the Tibia collision mesh without wheels):
/// 11 vertices, counter-clockwise from the front right, extents x in [-0.250, +0.180] m and
/// y in [-0.237, +0.237] m. The flat front face is x = 0.18 (|y| <= 0.09); the "corners" at
/// +-60 deg have support distance 0.255 m (doc: about 0.26), the rear corner is the vertex
/// (-0.25, 0) (support 0.25 m at 180 deg), the rear-side faces have support 0.205 m at 120 deg
/// and 0.216 m at 135 deg (doc: about 0.20). Plan area 0.150 m^2 (doc: about 0.153),
/// circumscribed radius 0.257 m.
std::vector<Vec2> pepper_shell_polygon();

struct FootprintConfig {
  /// Convex polygon in the base frame, counter-clockwise, metres; 3..kMaxFootprintVertices
  /// vertices, the base origin strictly inside. Default: pepper_shell_polygon().
  std::vector<Vec2> vertices = pepper_shell_polygon();
  /// Height band of the shell above the floor (m). Default 0.027 (ground clearance) to 0.385.
  double z_min_m = 0.027;
  double z_max_m = 0.385;
  /// Safety margin (m) added all around the polygon, default 0. Each edge is moved outward by
  /// it and neighbouring edges are intersected (mitred offset): the result contains the exact
  /// rounded offset, so the margin is never smaller than asked. At most 0.3 m.
  double inflation_m = 0.0;
};

/// Empty when usable; else "footprint.<key> = value: rule".
std::string check(const FootprintConfig& config);

class Footprint {
 public:
  /// Pepper's default shell.
  Footprint();
  /// Throws InputError when check(config) fails.
  explicit Footprint(const FootprintConfig& config);

  const FootprintConfig& config() const noexcept { return config_; }
  /// The polygon actually used (inflated), base frame, counter-clockwise.
  const std::vector<Vec2>& vertices() const noexcept { return vertices_; }
  int size() const noexcept { return static_cast<int>(vertices_.size()); }
  /// Largest distance from the base origin to the polygon (m).
  double circumscribed_radius() const noexcept { return radius_; }
  double z_min() const noexcept { return config_.z_min_m; }
  double z_max() const noexcept { return config_.z_max_m; }
  double area() const noexcept;
  /// True when the base-frame point is inside or on the polygon.
  bool contains(Vec2 base_point) const noexcept;
  /// Distance (m) from a base-frame point to the polygon: 0 inside or on it.
  double distance(Vec2 base_point) const noexcept;
  /// Support distance: max over the polygon of dot(v, direction) for a unit direction.
  double support(Vec2 direction) const noexcept;

 private:
  FootprintConfig config_;
  std::vector<Vec2> vertices_;
  double radius_ = 0.0;
};

}  // namespace walkmate
