#include "walkmate/planning/planning_config.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace walkmate {
namespace {

std::string fail(const char* key, double value, const char* rule) {
  std::ostringstream s;
  s << "planning." << key << " = " << value << ": " << rule;
  return s.str();
}

}  // namespace

double circumscribed_radius(const std::vector<Vec2>& footprint) {
  double r = 0.0;
  for (const Vec2& p : footprint) r = std::max(r, norm(p));
  return r;
}

double inscribed_radius(const std::vector<Vec2>& footprint) {
  if (footprint.size() < 3) return 0.0;
  double r = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < footprint.size(); ++i) {
    const Vec2 a = footprint[i], b = footprint[(i + 1) % footprint.size()];
    const double len = norm(b - a);
    if (len <= 0.0) continue;
    // Signed distance of the origin to the edge's line; positive inside a CCW polygon.
    const double d = cross(b - a, Vec2{} - a) / len;
    if (d <= 0.0) return 0.0;
    r = std::min(r, d);
  }
  return std::isfinite(r) ? r : 0.0;
}

std::string check(const PlanningConfig& c) {
  if (!(c.travel_yaw_offset == 0.0 || std::fabs(c.travel_yaw_offset - kPi) < 1e-9))
    return fail("travel_yaw_offset", c.travel_yaw_offset, "must be 0 or pi");
  if (c.footprint.size() < 3) return fail("footprint.size", static_cast<double>(c.footprint.size()), "needs >= 3 vertices");
  for (const Vec2& p : c.footprint)
    if (!is_finite(p)) return fail("footprint", p.x, "vertices must be finite");
  for (std::size_t i = 0; i < c.footprint.size(); ++i) {
    const Vec2 a = c.footprint[i], b = c.footprint[(i + 1) % c.footprint.size()],
               d = c.footprint[(i + 2) % c.footprint.size()];
    if (cross(b - a, d - b) <= 0.0)
      return fail("footprint", static_cast<double>(i), "must be convex and counter-clockwise");
  }
  if (inscribed_radius(c.footprint) <= 0.0) return fail("footprint", 0.0, "must contain the base origin");
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  const auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (!positive(c.safety_margin)) return fail("safety_margin", c.safety_margin, "must be > 0");
  if (!non_negative(c.clearance_weight)) return fail("clearance_weight", c.clearance_weight, "must be >= 0");
  if (!positive(c.preferred_clearance)) return fail("preferred_clearance", c.preferred_clearance, "must be > 0");
  if (!positive(c.time_budget) || c.time_budget > 10.0) return fail("time_budget", c.time_budget, "must be in (0, 10] s");
  if (!positive(c.warm_start_cell) || c.warm_start_cell > 1.0)
    return fail("warm_start_cell", c.warm_start_cell, "must be in (0, 1] m");
  if (!non_negative(c.planner_range)) return fail("planner_range", c.planner_range, "must be >= 0");
  if (!positive(c.lookahead_distance)) return fail("lookahead_distance", c.lookahead_distance, "must be > 0");
  if (!non_negative(c.goal_snap_radius)) return fail("goal_snap_radius", c.goal_snap_radius, "must be >= 0");
  if (!non_negative(c.min_intent_speed)) return fail("min_intent_speed", c.min_intent_speed, "must be >= 0");
  if (!positive(c.intent_turn_threshold) || c.intent_turn_threshold > kPi)
    return fail("intent_turn_threshold", c.intent_turn_threshold, "must be in (0, pi]");
  if (!positive(c.route_reached_radius)) return fail("route_reached_radius", c.route_reached_radius, "must be > 0");
  if (c.route_points_ahead < 1 || c.route_points_ahead > 8)
    return fail("route_points_ahead", c.route_points_ahead, "must be in [1, 8]");
  if (!positive(c.max_deviation)) return fail("max_deviation", c.max_deviation, "must be > 0");
  if (!positive(c.goal_replan_distance)) return fail("goal_replan_distance", c.goal_replan_distance, "must be > 0");
  if (!non_negative(c.replan_before_end)) return fail("replan_before_end", c.replan_before_end, "must be >= 0");
  if (!positive(c.corridor_spacing) || c.corridor_spacing > 5.0)
    return fail("corridor_spacing", c.corridor_spacing, "must be in (0, 5] m");
  if (!positive(c.carrot_distance)) return fail("carrot_distance", c.carrot_distance, "must be > 0");
  if (!non_negative(c.yaw_gain)) return fail("yaw_gain", c.yaw_gain, "must be >= 0");
  if (!non_negative(c.max_yaw_rate)) return fail("max_yaw_rate", c.max_yaw_rate, "must be >= 0");
  if (!non_negative(c.slow_down_distance)) return fail("slow_down_distance", c.slow_down_distance, "must be >= 0");
  if (!positive(c.worker_period) || c.worker_period > 1.0) return fail("worker_period", c.worker_period, "must be in (0, 1] s");
  if (!(c.live_period >= 0.0) || c.live_period > 5.0) return fail("live_period", c.live_period, "must be in [0, 5] s");
  if (!(c.live_prior_gap >= 0.0) || c.live_prior_gap > 1.0) return fail("live_prior_gap", c.live_prior_gap, "must be in [0, 1] m");
  if (!(c.live_replan_gain >= 0.0) || c.live_replan_gain > 100.0) return fail("live_replan_gain", c.live_replan_gain, "must be in [0, 100] m");
  return {};
}

}  // namespace walkmate
