#pragma once
// When the corridor planner's worker replaces its corridor (route and push modes): a pure
// function of what the worker knows this iteration, so the policy is read and tested apart from
// the thread, the planner and the clock.
//  - A new route, a reached route point or no corridor: plan.
//  - A map change across the corridor: plan (and say whether the corridor became invalid).
//  - The base strayed from it, is near its end short of the final goal, or the push turned
//    away from it (push mode): plan.
//  - Live obstacles changed across its tube: plan; a still-valid corridor is then replaced only
//    by a clearly shorter path (live_only), so flickering hits do not flip the route.
//  - After a failure, retry at most every 0.25 s unless something changed.
//  - Nobody pushes (push mode): nothing to plan for; an invalidated corridor is withdrawn.
#include <cmath>
#include <cstdint>

#include "walkmate/planning/planning_config.hpp"

namespace walkmate {

/// What the worker knows this iteration.
struct ReplanFacts {
  bool route_mode = false;       ///< a route is set (else the corridor follows the push)
  bool has_corridor = false;
  bool route_changed = false;    ///< a new route, or a route point was reached
  bool map_changed = false;      ///< a new prior map
  bool map_touches = false;      ///< ... and its change reaches the corridor
  bool live_touches = false;     ///< live obstacles changed across the corridor's tube
  bool projected = false;        ///< the base projects onto the corridor; then:
  double lateral_m = 0.0;        ///<   its distance from the centre line
  double left_m = 0.0;           ///<   the corridor's length ahead of the base
  bool at_final_goal = false;    ///< the corridor ends at the route's last point and the base has reached it
  double push_mps = 0.0;         ///< the push's speed
  double push_turn_rad = 0.0;    ///< angle between the push and the way to the carrot (0: undefined)
  bool failed_recently = false;  ///< the last plan failed less than 0.25 s ago
};

enum class ReplanAction : std::uint8_t {
  keep,      ///< the current corridor serves (or nothing to do)
  withdraw,  ///< nobody pushes and the corridor became invalid: publish none
  plan,      ///< plan a new corridor
};

struct ReplanDecision {
  ReplanAction action = ReplanAction::keep;
  bool invalid = false;        ///< the current corridor is no longer collision-free
  bool intent_turned = false;  ///< the push turned away from the corridor
  bool live_only = false;      ///< only live obstacles changed and the corridor is still valid
};

/// path_valid(): whether the current corridor's path is still collision-free; asked only when
/// a change reaches the corridor (it is the expensive part).
template <class PathValid>
ReplanDecision decide_replan(const ReplanFacts& f, const PlanningConfig& c, PathValid&& path_valid) {
  ReplanDecision d;
  bool replan = !f.has_corridor || f.route_changed;
  if (!replan && f.map_touches) {
    d.invalid = !path_valid();
    replan = true;
  }
  if (!replan && f.projected) {
    if (std::fabs(f.lateral_m) > c.max_deviation) replan = true;
    if (f.left_m < c.replan_before_end && !f.at_final_goal) replan = true;
    if (!f.route_mode && f.push_mps >= c.min_intent_speed && f.push_turn_rad > c.intent_turn_threshold) {
      d.intent_turned = replan = true;
    }
  }
  if (!replan && f.live_touches) {
    d.invalid = !path_valid();
    replan = true;
    d.live_only = !d.invalid;
  }
  if (!f.has_corridor && !f.route_changed && !f.map_changed && !f.live_touches && f.failed_recently) return d;
  if (!replan) return d;
  if (!f.route_mode && f.push_mps < c.min_intent_speed) {
    if (d.invalid) d.action = ReplanAction::withdraw;
    return d;
  }
  d.action = ReplanAction::plan;
  return d;
}

}  // namespace walkmate
