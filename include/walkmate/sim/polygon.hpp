#pragma once
// Exact planar distances between the simulator's truth shapes: convex polygons (the robot's
// footprint, box obstacles, map cells), circles (cylinders, moving obstacles, the person) and
// rays. These are the ground truth the benchmark judges collisions and clearance with, so they
// are exact (no sampling, no distance-field approximation).
#include <vector>

#include "walkmate/core/geometry.hpp"

namespace walkmate::sim {

/// A convex polygon, vertices counter-clockwise.
using Polygon = std::vector<Vec2>;

/// Pepper's base shell in the base frame (base_footprint), counter-clockwise: the clearance
/// module's pepper_shell_polygon() (docs/pepper-platform.md 1.2), so truth and robot agree on shape.
Polygon pepper_shell_footprint();

/// The polygon's vertices mapped by map_T_local (into out, which is resized).
void transform_polygon(const Polygon& local, const Pose2& map_T_local, Polygon& out);

/// Distance from point p to segment [a, b].
double point_segment_distance(Vec2 p, Vec2 a, Vec2 b) noexcept;
/// True when p lies inside (or on) the convex counter-clockwise polygon.
bool contains(const Polygon& poly, Vec2 p) noexcept;
/// Distance from p to the convex polygon; 0 inside. closest (optional) receives the nearest
/// point of the polygon (p itself when inside).
double point_polygon_distance(const Polygon& poly, Vec2 p, Vec2* closest = nullptr) noexcept;
/// Distance between two convex polygons; 0 when they touch or overlap. on_b (optional)
/// receives a nearest point on b.
double polygon_distance(const Polygon& a, const Polygon& b, Vec2* on_b = nullptr) noexcept;
/// polygon_distance() for polygons known to be disjoint (neither touching nor overlapping), below
/// a bound: the same distance and on_b when it is below `bound`, else `bound` with on_b untouched.
double disjoint_polygon_distance(const Polygon& a, const Polygon& b, double bound, Vec2* on_b = nullptr) noexcept;
/// Distance along the ray origin + s * dir (dir unit) to the first hit of the convex polygon,
/// or a negative value when the ray misses it within max_s. An origin inside hits at 0.
double ray_polygon(Vec2 origin, Vec2 dir, const Polygon& poly, double max_s) noexcept;
/// Same for a circle.
double ray_circle(Vec2 origin, Vec2 dir, Vec2 centre, double radius, double max_s) noexcept;

/// The radius of the smallest origin-centred circle that holds the polygon (local frame).
double bounding_radius(const Polygon& local) noexcept;

}  // namespace walkmate::sim
