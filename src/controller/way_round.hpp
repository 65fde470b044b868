#pragma once
// When the stop zone's hold becomes a way round (issue #22, class 2). The stop zone holds the
// base for an unmapped obstacle that appeared in the lane ahead, for as long as the person
// pushes toward it. A chair or box does not go away, so the hold lifts once the obstacle in the
// pushed lane has proved static (its hits held kStaticObstacleS, LocalClearanceMap::
// unmapped_held_s) and the corridor leads round it: the footprint's lane along the corridor's
// path, as far as the obstacle and a stopping lane past it, holds no unmapped obstacle, and that
// stretch past the obstacle lies in a laser's view. The planner knows only what was seen; round
// the end of something that fills the way it would lead through a laser gap. Where the stretch
// lies out of view the base turns in place to look. From inside the stop distance there is no
// way round (the blend's rules for leaving move the base), and where the corridor offers no lane
// the hold stays: `way_blocked`, for the therapist. Something that moves again (a person
// walking on) is seen afresh and stops the base again.
#include <algorithm>

#include "controller/approach_limit.hpp"
#include "walkmate/clearance/local_clearance_map.hpp"
#include "walkmate/control/planner_config.hpp"
#include "walkmate/core/geometry.hpp"
#include "walkmate/planning/corridor.hpp"

namespace walkmate {

/// How long (s) the hits of an unmapped obstacle in the way must have been held before it counts
/// as static: longer than a person who steps into the way stands there (the stop must hold for
/// them, tests/reliability/test_stop_behaviour.cpp), well below the minutes a held base stood.
inline constexpr double kStaticObstacleS = 10.0;

/// The hits round a lane's first contact point that count as the obstacle met there (m).
inline constexpr double kStopZoneObstacleRadiusM = 0.15;

/// The stop zone's lane (m) for a motion at speed v (capped at max_speed): stopping_zone_m()
/// with the loop's stop_zone_time_s. The stop zone and the way round measure the same lane.
inline double stop_zone_lane_m(const PlannerConfig& pc, double v) noexcept {
  return stopping_zone_m(std::min(pc.limits.max_speed, v), pc.control.stop_zone_time_s, pc.control.stop_distance_m,
                         pc.limits.max_accel);
}

/// What the way round is for a hold: none (the hold stays), opens (it lifts), or unseen: the
/// corridor's way past the obstacle is clear of what was seen but lies outside the lasers' view;
/// the base then turns in place toward `look` (map frame) so that the front laser sees it.
struct WayRound {
  enum Kind { none, opens, unseen };
  Kind kind = none;
  Vec2 look;
};

/// The way round for the hold of the stop zone (pushed along u_h, base frame) offered by the
/// corridor (nullptr: there is none that leads) whose suggestion is u_c (base frame), the base
/// projecting at pr on it, its footprint clearance_m from the nearest obstacle. noexcept and
/// allocation-free.
WayRound way_round(const LocalClearanceMap& clearance, const PlannerConfig& pc, const Pose2& map_T_base,
                   double clearance_m, const Twist2& u_h, const Twist2& u_c, const Corridor* corridor,
                   const CorridorProjection& pr) noexcept;

}  // namespace walkmate
