#pragma once
// Goals of the corridor planner without a route: a look-ahead point in the direction of the
// person's push, moved into free space (where the footprint's circumscribed disc keeps the
// margin, so any yaw fits there). Field: anything with distance(Vec2) and resolution(), the
// map's DistanceField or the PathPlanner (map plus live obstacles); instantiated for both.
#include "walkmate/clearance/distance_field.hpp"
#include "walkmate/core/geometry.hpp"

namespace walkmate::planning_detail {

/// The point `distance` ahead of `from` along `direction` (unit), or the nearest point to it
/// within snap_radius where field distance >= required (rings at field resolution). False when
/// none is found.
template <class Field>
bool snap_lookahead(const Field& field, double required, Vec2 from, Vec2 direction, double distance,
                    double snap_radius, Vec2& goal) noexcept;

/// The farthest point up to `distance` along the ray that is reached without leaving the
/// region where field distance >= required (march at a quarter cell). Returns the distance
/// travelled (0 when `from` itself is not clear).
template <class Field>
double ray_free_distance(const Field& field, double required, Vec2 from, Vec2 direction,
                         double distance) noexcept;

}  // namespace walkmate::planning_detail
