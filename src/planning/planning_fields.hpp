#pragma once
// The fields of the corridor planner's configuration (see core/config_schema.hpp).
#include <cmath>

#include "core/config_schema.hpp"
#include "walkmate/planning/planning_config.hpp"

namespace walkmate {

inline constexpr schema::Option<PlannerKind> kPlannerKindNames[] = {
    {"rrt_connect", PlannerKind::rrt_connect}, {"informed_rrt_star", PlannerKind::informed_rrt_star}};

template <class V>
void fields(V& v, PlanningSettings& c) {
  using schema::above;
  using schema::in;
  v.flag("exact_footprint", c.exact_footprint,
         "In the ambiguous band check the footprint exactly (false: boundary samples on the field).");
  v.number("safety_margin", c.safety_margin, above(0.0), "m", "Clearance every returned path keeps.");
  v.number("clearance_weight", c.clearance_weight, in(0.0, schema::kInf), "1/m",
           "A segment closer than preferred_clearance costs up to (1 + this) times its length.");
  v.number("preferred_clearance", c.preferred_clearance, above(0.0), "m",
           "Clearance beyond the safety margin above which the clearance term is zero.");
  v.choice("planner", c.planner, kPlannerKindNames, "The sampling planner behind the grid routes.");
  v.number("time_budget", c.time_budget, above(0.0, 10.0), "s", "Hard budget of one planning call.");
  v.number("inline_check_cost", c.inline_check_cost, above(0.0, 1.0), "s",
           "Simulation: the budget is counted in footprint checks of this cost, not wall time.");
  v.number("planner_range", c.planner_range, in(0.0, schema::kInf), "m",
           "RRTConnect's maximum extension; 0 lets OMPL choose.");
  v.integer("seed", c.seed, 0, 4294967295LL, "Seed of the sampler; 0 keeps OMPL's time-based seed.");
  v.flag("warm_start", c.warm_start, "Route on a coarse grid first (faster, but misses narrow passages).");
  v.number("warm_start_cell", c.warm_start_cell, above(0.0, 1.0), "m", "Cell of the coarse warm-start grid.");
  v.flag("grid_routes", c.grid_routes, "Full-resolution grid routes before the sampling planner.");
  v.number("lookahead_distance", c.lookahead_distance, above(0.0), "m",
           "Intent mode: distance of the look-ahead goal in the direction of the push.");
  v.number("goal_snap_radius", c.goal_snap_radius, in(0.0, schema::kInf), "m",
           "Intent mode: how far the look-ahead goal may move to reach free space.");
  v.number("min_intent_speed", c.min_intent_speed, in(0.0, schema::kInf), "m/s",
           "Push speed below which the intent gives no direction (no replanning on noise).");
  v.number("intent_turn_threshold", c.intent_turn_threshold, above(0.0, kPi), "rad",
           "Replan when the push direction differs from the corridor's by more than this.");
  v.number("route_reached_radius", c.route_reached_radius, above(0.0), "m", "Route mode: a point counts as reached.");
  v.integer("route_points_ahead", c.route_points_ahead, 1, 8, "Route mode: route points one corridor passes through.");
  v.number("max_deviation", c.max_deviation, above(0.0), "m", "Replan when farther than this from the corridor.");
  v.number("replan_before_end", c.replan_before_end, in(0.0, schema::kInf), "m",
           "Replan this close to the corridor's end when the goal lies further.");
  v.number("goal_replan_distance", c.goal_replan_distance, above(0.0), "m",
           "Goal mode (follow): replan when the goal moved this far.");
  v.number("corridor_spacing", c.corridor_spacing, above(0.0, 5.0), "m", "Spacing of the corridor's poses.");
  v.number("carrot_distance", c.carrot_distance, above(0.0), "m", "Carrot ahead of the base's projection on the path.");
  v.number("yaw_gain", c.yaw_gain, in(0.0, schema::kInf), "1/s", "Yaw gain toward the path heading at the carrot.");
  v.number("max_yaw_rate", c.max_yaw_rate, in(0.0, schema::kInf), "rad/s", "Largest yaw rate the corridor asks for.");
  v.number("slow_down_distance", c.slow_down_distance, in(0.0, schema::kInf), "m",
           "Distance before the corridor's end over which the suggestion slows to a stop.");
  v.number("worker_period", c.worker_period, above(0.0, 1.0), "s", "The worker's wake-up period without requests.");
  v.number("live_period", c.live_period, in(0.0, 5.0), "s", "Live obstacles reach the worker at most this often.");
  v.number("live_prior_gap", c.live_prior_gap, in(0.0, 1.0), "m",
           "Live hits this close to a map obstacle are taken for the map's own walls.");
  v.number("live_replan_gain", c.live_replan_gain, in(0.0, 100.0), "m",
           "A live change replaces a valid corridor only by a path at least this much shorter.");
}

/// The planner's whole configuration (standalone use and check()).
template <class V>
void fields(V& v, PlanningConfig& c) {
  v.rule(c.travel_yaw_offset == 0.0 || std::fabs(c.travel_yaw_offset - kPi) < 1e-9, "travel_yaw_offset",
         c.travel_yaw_offset, "must be 0 or pi");
  v.points("footprint", c.footprint, "m", "The base's footprint (convex, counter-clockwise).");
  const std::size_t n = c.footprint.size();
  v.rule(n >= 3, "footprint.size", static_cast<double>(n), "needs >= 3 vertices");
  for (std::size_t i = 0; i < n && n >= 3; ++i) {
    const Vec2 a = c.footprint[i], b = c.footprint[(i + 1) % n], d = c.footprint[(i + 2) % n];
    v.rule(cross(b - a, d - b) > 0.0, "footprint", static_cast<double>(i), "must be convex and counter-clockwise");
  }
  v.rule(n < 3 || inscribed_radius(c.footprint) > 0.0, "footprint", 0.0, "must contain the base origin");
  fields(v, static_cast<PlanningSettings&>(c));
}

}  // namespace walkmate
