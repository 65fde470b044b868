#include "controller/motion_guards.hpp"

#include <algorithm>

#include "controller/approach_limit.hpp"
#include "controller/blind_lead_limit.hpp"
#include "controller/way_round.hpp"

namespace walkmate {

namespace {

struct GuardOutcome {
  bool acted = false;
  ActiveConstraint constraint = ActiveConstraint::none;
  Status status = Status::ok;
};

struct MotionGuard {
  const char* name;
  bool in_assisted;
  bool in_follow;
  Status StatusVotes::*slot;  // where its status goes; nullptr: it has none
  GuardOutcome (*apply)(GuardScene&, Twist2& proposed) noexcept;
};

// People do not give way to the robot: it moves out of the way of everyone it tracks (see
// ProxemicGuard), before the approach limit checks the way it takes (backing off included).
GuardOutcome guard_proxemics(GuardScene& s, Twist2& proposed) noexcept {
  if (!s.pose_ok || !s.blended || s.follower == nullptr) return {};
  const ProxemicVerdict pv = s.follower->guard_people(s.now, s.map_T_base, s.last_command, s.wall, proposed);
  if (pv == ProxemicVerdict::clear) return {};
  return {true, ActiveConstraint::proxemics,
          pv == ProxemicVerdict::cornered ? Status::person_too_close : Status::giving_way};
}

// See approach_limit.hpp.
GuardOutcome guard_approach(GuardScene& s, Twist2& proposed) noexcept {
  if (!s.pose_ok || !s.blended) return {};
  const ControlLoopConfig& loop = s.config.planner.control;
  if (!approach_limited(proposed, s.config.follower.approach_time_s, s.clearance, loop.stop_distance_m,
                        s.config.planner.limits.max_accel, s.map_T_base))
    return {};
  return {true, ActiveConstraint::approach, Status::ok};
}

// Turning is not in the blend's constraints (its problem separates v and omega) and Pepper's
// shell is not round: a turn in place can swing a corner into a wall. The pose half a second
// ahead is checked; a turn that would bring the shell inside the stop distance (and closer than
// now) is dropped, and the translation, which the blend has already made safe, kept.
GuardOutcome guard_turn_sweep(GuardScene& s, Twist2& proposed) noexcept {
  constexpr double kTurnHorizonS = 0.5;
  if (!s.pose_ok || proposed.omega == 0.0) return {};
  const ClearanceResult ahead = s.clearance.clearance(integrate(s.map_T_base, proposed, kTurnHorizonS));
  if (ahead.beyond_range || !(ahead.distance < s.config.planner.control.stop_distance_m) ||
      !(ahead.distance < s.clearance_m))
    return {};
  proposed.omega = 0.0;
  return {true, ActiveConstraint::clearance, Status::ok};
}

// Inside the stop distance the blend lets the base move only away from, or along, the nearest
// point's plane; where that point is misjudged (a cylinder's curve, a person half in a laser
// gap) the base slid on into what it was beside. Checked on the whole shell: a translation
// whose pose half a second ahead is nearer than now is dropped; leaving stays allowed. Not in
// follow mode, whose proxemic and approach guards move it round people (there it cost a walk).
GuardOutcome guard_leave_only(GuardScene& s, Twist2& proposed) noexcept {
  constexpr double kLeaveHorizonS = 0.5;
  if (!s.pose_ok || !(s.clearance_m < s.config.planner.control.stop_distance_m)) return {};
  if (!(norm(proposed.linear()) > 0.0)) return {};
  const ClearanceResult ahead =
      s.clearance.clearance(integrate(s.map_T_base, Twist2{proposed.vx, proposed.vy, 0.0}, kLeaveHorizonS));
  if (ahead.beyond_range || !(ahead.distance < s.clearance_m)) return {};
  proposed.vx = proposed.vy = 0.0;
  return {true, ActiveConstraint::clearance, Status::ok};
}

// Where the base's back leads no laser sees: see blind_lead_limit.hpp.
GuardOutcome guard_blind_lead(GuardScene& s, Twist2& proposed) noexcept {
  if (!s.pose_ok || !s.blended) return {};
  const ControlLoopConfig& loop = s.config.planner.control;
  const BlindLeadResult blind = blind_lead_limited(proposed, s.config.layout, s.sensors, s.footprint, loop.blind_lead_reaction_s,
                                                   loop.stop_distance_m, s.config.planner.limits.max_accel);
  if (!blind.limited) return {};
  return {true, ActiveConstraint::blind_lead, blind.blocked ? Status::blind_way_blocked : Status::ok};
}

// The stop zone: the lane the footprint sweeps straight ahead, as long as it takes to react and
// brake at the wanted speed (the push, not the command: a stopped base must not creep into a
// shrunken zone). The blend alone keeps only the stop distance and the rule toward the nearest
// point: it crept on toward a person who stepped into a narrow corridor.
//  - It stops for what appears in the way: an unmapped obstacle (not in the prior map) in the
//    lane of the proposed motion, first seen less than kAppearedS ago. A chair seen from afar
//    is older by the time it is that close: the corridor leads round it.
//  - The stop holds, whatever the corridor says, while the lane in the direction the person
//    pushes holds any unmapped obstacle; it lifts as soon as the lasers see the lane clear.
// The mapped walls stay the planner's and the blend's: no false stops there.
bool stop_zone_holds(bool holding, const GuardScene& s, const Twist2& proposed) noexcept {
  constexpr double kAppearedS = 1.0;
  if (s.config.planner.control.stop_zone_time_s <= 0.0) return false;
  const double zone = stop_zone_lane_m(s.config.planner, std::max(norm(proposed.linear()), norm(s.u_h.linear())));
  if (holding) {
    const Vec2 along = norm(s.u_h.linear()) > 1e-3 ? s.u_h.linear() : proposed.linear();
    return norm(along) > 1e-3 && s.clearance.sweep_unmapped(s.map_T_base, along, DirectionFrame::base, zone).hit;
  }
  if (!(norm(proposed.linear()) > 1e-3)) return false;
  const SweepResult lane = s.clearance.sweep_unmapped(s.map_T_base, proposed.linear(), DirectionFrame::base, zone);
  return lane.hit && s.clearance.unmapped_age(lane.obstacle_point, kStopZoneObstacleRadiusM) < kAppearedS;
}

// How fast the base turns to look along a way round (rad/s): a slow turn, the person holding on.
constexpr double kLookYawRate = 0.3;

GuardOutcome guard_stop_zone(GuardScene& s, Twist2& proposed) noexcept {
  bool& holding = *s.way_blocked;
  // No pose, no lane. An obstacle that proved static becomes a way round where the corridor
  // leads round it (way_round.hpp).
  WayRound round;
  holding = s.pose_ok && s.wants_motion && stop_zone_holds(holding, s, proposed);
  if (holding) round = way_round(s.clearance, s.config.planner, s.map_T_base, s.clearance_m, s.u_h, s.u_c, s.corridor, s.projection);
  if (round.kind == WayRound::opens) holding = false;
  if (!holding) return {};
  // The whole command: turning in place swung the lane off the person, and the base then crept
  // round them. Only to look along a way round past a static obstacle does it turn, in place.
  proposed = Twist2{};
  if (round.kind == WayRound::unseen) {
    const Vec2 look = s.map_T_base.inverse_transform(round.look);
    proposed.omega = std::clamp(std::atan2(look.y, look.x), -kLookYawRate, kLookYawRate);
    guard_turn_sweep(s, proposed);  // the look is a turn like any other: not into the stop distance
  }
  return {true, ActiveConstraint::stop_zone, Status::way_blocked};
}

constexpr MotionGuard kMotionGuards[] = {
    {"proxemics", false, true, &StatusVotes::proxemics, guard_proxemics},
    {"approach", false, true, nullptr, guard_approach},
    {"turn sweep", true, true, nullptr, guard_turn_sweep},
    {"leave only", true, false, nullptr, guard_leave_only},
    {"blind lead", true, false, &StatusVotes::blind_lead, guard_blind_lead},
    {"stop zone", true, false, &StatusVotes::stop_zone, guard_stop_zone},
};

}  // namespace

void run_motion_guards(ControlMode mode, GuardScene& scene, Twist2& proposed, ActiveConstraint& constraint,
                       StatusVotes& votes) noexcept {
  if (mode == ControlMode::non_assisted) return;  // the non-assisted loop ignores obstacles by definition
  for (const MotionGuard& guard : kMotionGuards) {
    if (!(mode == ControlMode::follow ? guard.in_follow : guard.in_assisted)) continue;
    const GuardOutcome outcome = guard.apply(scene, proposed);
    if (!outcome.acted) continue;
    constraint = outcome.constraint;
    if (guard.slot != nullptr) votes.*guard.slot = outcome.status;
  }
}

}  // namespace walkmate
