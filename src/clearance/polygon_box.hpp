#pragma once
// Exact planar geometry between the (convex) footprint polygon and axis-aligned obstacle cell
// squares, in the grid frame. Allocation-free and branch-light: the broad phase's bounds, the
// oracle the FCL narrow phase is tested against, and the depth of a contact FCL's GJK found.
#include <array>
#include <cmath>

#include "walkmate/clearance/footprint.hpp"
#include "walkmate/core/geometry.hpp"

namespace walkmate::clearance_detail {

/// The footprint placed in the grid frame, with its edge normals and support distances.
struct PlacedPolygon {
  std::array<Vec2, kMaxFootprintVertices> v{};  ///< vertices, counter-clockwise
  std::array<Vec2, kMaxFootprintVertices> n{};  ///< outward unit normal of edge v[i] -> v[i+1]
  std::array<double, kMaxFootprintVertices> h{};///< dot(n[i], v[i]): the polygon is {x: n.x <= h}
  int count = 0;
  double min_x = 0, max_x = 0, min_y = 0, max_y = 0;
  Vec2 center;            ///< the base origin in the grid frame
  double radius = 0.0;    ///< circumscribed radius about center
};

struct Box {
  double x0, y0, x1, y1;
};

struct PairResult {
  double signed_distance = 0.0;
  Vec2 on_polygon, on_box, direction;  ///< direction: from the polygon toward the box (unit)
};

/// grid_T_base places the footprint's base frame in the grid frame.
void place(const Footprint& fp, const Pose2& grid_T_base, PlacedPolygon& out) noexcept;

/// Separating-axis value over the polygon's edge normals and the box axes: > 0 means disjoint
/// and is a lower bound of the distance; <= 0 means overlap and is minus the exact
/// penetration depth (for two convex polygons the minimum translation lies along one of them).
double sat_separation(const PlacedPolygon& p, const Box& b, int& axis) noexcept;

/// Exact signed distance with witness points.
void exact_pair(const PlacedPolygon& p, const Box& b, PairResult& out) noexcept;

/// Distance from a point to the polygon (>= 0; 0 inside), with the nearest point.
double point_distance(const PlacedPolygon& p, Vec2 q, Vec2& nearest) noexcept;

/// First contact of the polygon translating along unit u against the box, within [0, t_max].
/// Returns t (0 when they already overlap) or a value > t_max when there is none.
/// on_polygon is the touching point at the current placement, normal points from box to polygon.
double sweep_pair(const PlacedPolygon& p, Vec2 u, const Box& b, double t_max, Vec2& on_polygon, Vec2& on_box,
                  Vec2& normal) noexcept;

inline double box_point_distance(const Box& b, Vec2 q) noexcept {
  const double dx = std::fmax(std::fmax(b.x0 - q.x, q.x - b.x1), 0.0);
  const double dy = std::fmax(std::fmax(b.y0 - q.y, q.y - b.y1), 0.0);
  return std::sqrt(dx * dx + dy * dy);
}

}  // namespace walkmate::clearance_detail
