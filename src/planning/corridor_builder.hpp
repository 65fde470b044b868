#pragma once
// Turns a planned path into the fixed-capacity Corridor: the path's vertices plus samples at the
// configured spacing in between (coarser when it would not fit; cut at the capacity, the worker
// replans before the end anyway), and the tube's free radius from the field at each point.
#include <vector>

#include "walkmate/clearance/distance_field.hpp"
#include "walkmate/planning/corridor.hpp"
#include "walkmate/planning/planning_config.hpp"

namespace walkmate::planning_detail {

/// Field: the map's DistanceField or the PathPlanner (map plus live obstacles).
template <class Field>
void build_corridor(const std::vector<Pose2>& path, const Field& field, double circumscribed,
                    const PlanningConfig& config, Corridor& out);

/// Whether the map-frame box [lo, hi] reaches into the corridor's tube (points' free radius
/// plus the footprint: where a change can alter the corridor's validity or optimality).
bool box_touches_corridor(const Corridor& c, Vec2 lo, Vec2 hi, double circumscribed) noexcept;

}  // namespace walkmate::planning_detail
