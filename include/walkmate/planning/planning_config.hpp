#pragma once
// Configuration of the corridor planner (issue 8). Lengths in metres, angles in radians, times in
// seconds. Defaults are Pepper's (footprint from docs/pepper-platform.md section 1.2) and the budgets
// measured by benchmarks/planning (see docs in the benchmark's header comment).
#include <string>
#include <vector>

#include "walkmate/clearance/footprint.hpp"
#include "walkmate/core/geometry.hpp"

namespace walkmate {

/// Which OMPL sampling planner runs when the grid routes find nothing (narrow passages that
/// need a particular yaw). Measured alone (walkmate-bench-planning --no-grid, 10 ms, 100 pairs
/// per map): RRTConnect + shortcutting solves 46-97 % of the pairs with paths up to 1.5x the
/// grid reference (its trees meet in whichever homotopy class comes first); Informed RRT* solves
/// fewer (38-79 %), as the clearance term leaves its informed sampler without a cost-to-go
/// heuristic. Hence grid routes first, RRTConnect behind them.
enum class PlannerKind { rrt_connect, informed_rrt_star };

/// The planner's own settings (the controller's configuration tree holds these).
struct PlanningSettings {
  /// Inside the ambiguous band (field distance between inscribed and circumscribed radius plus
  /// margin) check the footprint with the clearance module's exact FootprintClearance (default);
  /// false uses boundary samples on the field (faster to set up: no second field).
  bool exact_footprint = true;
  /// Clearance every returned path keeps between the footprint and the nearest obstacle.
  double safety_margin = 0.10;
  /// Weight of the clearance term against path length in the objective (1/m): a path segment
  /// closer than preferred_clearance costs up to (1 + clearance_weight) times its length.
  double clearance_weight = 0.5;
  /// Footprint clearance (beyond the safety margin) above which the clearance term is zero.
  double preferred_clearance = 0.30;

  PlannerKind planner = PlannerKind::rrt_connect;
  /// Hard budget of one planning call (planner + simplification), enforced through an OMPL
  /// PlannerTerminationCondition.
  double time_budget = 0.010;
  /// Simulation (inline planning): the budget is counted in footprint checks at this cost each
  /// instead of on the wall clock, so a simulated run does not depend on the machine's load.
  /// About what one check costs on a desktop core, grid searches included (the default
  /// suite's plans: 3.9 us median).
  double inline_check_cost = 4.0e-6;
  /// RRTConnect's maximum extension (m); 0 lets OMPL choose (20 % of the space's extent).
  double planner_range = 2.0;
  /// Seed of the planner's random sampler; 0 keeps OMPL's time-based seed.
  unsigned long seed = 0;
  /// Coarse warm start: route on a coarse grid (A*, cells of warm_start_cell, centres kept clear
  /// by half a coarse diagonal more so straight steps between them stay clear), string-pulled
  /// and shortened by OMPL's PathSimplifier. Faster than the full-resolution route, but it
  /// misses passages it cannot resolve and then takes longer ways round (ut_gdc_3ne: 15 % of
  /// paths more than 10 % longer than the grid reference), so it is off by default.
  bool warm_start = false;
  double warm_start_cell = 0.15;
  /// Full-resolution grid routes before the sampling planner: A* on the cells where the
  /// circumscribed disc is clear, then (for doorways narrower than that) on the cells where
  /// the inscribed disc is clear, with the yaw turned along the route where it fits.
  bool grid_routes = true;


  /// Intent mode: distance of the look-ahead goal in the direction of the person's push.
  double lookahead_distance = 4.0;
  /// Intent mode: how far the look-ahead goal may be moved to reach free space.
  double goal_snap_radius = 1.0;
  /// Push speed (m/s) below which the intent gives no direction (no replanning on noise).
  double min_intent_speed = 0.05;
  /// Replan when the push direction differs from the corridor's direction by more than this.
  double intent_turn_threshold = 0.9;
  /// Route mode: a route point counts as reached within this distance.
  double route_reached_radius = 0.5;
  /// Route mode: how many of the next route points one corridor passes through.
  int route_points_ahead = 2;
  /// Replan when the base is farther than this from the corridor's centre line.
  double max_deviation = 1.0;
  /// Replan when the base is within this distance of the corridor's end and the goal lies further.
  double replan_before_end = 1.5;
  /// Goal mode (a PlanRequest with a goal: follow mode's place beside the person): replan when
  /// the goal moved this far from the one the corridor was planned to (m).
  double goal_replan_distance = 0.3;

  /// Spacing of the corridor's poses (m); longer corridors are resampled coarser to fit.
  double corridor_spacing = 0.20;
  /// Carrot distance ahead of the base's projection on the path for suggest().
  double carrot_distance = 0.8;
  /// Yaw gain of suggest() towards the path heading at the carrot (1/s).
  double yaw_gain = 1.5;
  /// Maximum yaw rate suggest() asks for (rad/s).
  double max_yaw_rate = 1.0;
  /// Distance before the corridor's end over which suggest() slows down to a stop.
  double slow_down_distance = 1.0;
  /// Worker thread's wake-up period when no request arrives (s).
  double worker_period = 0.02;
  /// Live obstacles (laser hits the map lacks) reach the worker at most this often (s): each new
  /// snapshot rebuilds the live overlay and may replan, and hits change every laser frame. A
  /// first sighting (none sent before) goes at once.
  double live_period = 0.25;
  /// Live hits within this distance of a map obstacle are taken for the map's own walls seen off
  /// by localisation error or drawn thinner (m); a chair or a person is rarely that close to one.
  double live_prior_gap = 0.15;
  /// A live change replaces a corridor that is still valid only by a path at least this much
  /// shorter than what is left of it (m): laser hits flicker, the route should not.
  double live_replan_gain = 0.5;
};

/// The planner's whole configuration: its settings plus the quantities it shares with the rest of
/// the controller (the footprint, the patient's orientation), which the shared controller fills
/// from the one place each is set.
struct PlanningConfig : PlanningSettings {
  /// Footprint of the base in base_footprint coordinates (convex, counter-clockwise). Default:
  /// the clearance module's Pepper shell (pepper_shell_polygon(), circumscribed 0.257 m).
  std::vector<Vec2> footprint = pepper_shell_polygon();
  /// The base's yaw relative to its direction of travel along a path (rad): 0 when the person
  /// walks behind and pushes the back; pi when they push the front shoulders and the base
  /// drives reversed (method finding 3). Path poses face travel + this offset; the callers'
  /// goals (route headings, the push direction) carry it too. Must be 0 or pi.
  double travel_yaw_offset = 0.0;
};

/// Empty when valid; else "planning.<key> = <value>: <rule>".
std::string check(const PlanningConfig& c);

/// Largest distance from the base origin to the footprint (circumscribed radius).
double circumscribed_radius(const std::vector<Vec2>& footprint);
/// Smallest distance from the base origin to a footprint edge (inscribed radius; 0 when the
/// origin is outside the polygon).
double inscribed_radius(const std::vector<Vec2>& footprint);

}  // namespace walkmate
