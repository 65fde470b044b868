#include "walkmate/controller/shared_controller.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "controller/approach_limit.hpp"
#include "controller/blind_lead_limit.hpp"
#include "controller/way_round.hpp"
#include "walkmate/blending/blender.hpp"
#include "walkmate/clearance/distance_field.hpp"
#include "walkmate/core/compliance.hpp"
#include "walkmate/core/error.hpp"
#include "walkmate/planning/corridor_planner.hpp"
#include "walkmate/safety/safety_monitor.hpp"

namespace walkmate {


namespace {
constexpr double kTurnHorizonS = 0.5;  // how far ahead a turn's sweep is checked (s)
}  // namespace


namespace {

// The stop zone (after Nav2's collision monitor): the lane the footprint sweeps straight
// ahead, as long as it takes to react and brake at the wanted speed (the push, not the command:
// a stopped base must not creep into a shrunken zone). The blend alone keeps only the stop
// distance and the rule toward the nearest point: it crept on toward a person who stepped into
// a narrow corridor, and the planner's corridor squeezed round them.
//  - It stops for what appears in the way: an unmapped obstacle (not in the prior map) in the
//    lane of the proposed motion, first seen less than kAppearedS ago. A chair seen from afar
//    is older by the time it is that close: the corridor leads round it.
//  - The stop holds (`holding`), whatever the corridor says, while the lane in the direction
//    the person pushes holds any unmapped obstacle; it lifts as soon as the lasers see the lane
//    clear.
// The mapped walls stay the planner's and the blend's: no false stops there. Follow mode has no
// push to hold for (the caller asks only in the assisted loop). Allocation-free.
bool stop_zone_holds(bool holding, const LocalClearanceMap& clearance, const PlannerConfig& pc, const Pose2& map_T_base,
                     const Twist2& proposed, const Twist2& u_h) noexcept {
  constexpr double kAppearedS = 1.0;
  if (pc.control.stop_zone_time_s <= 0.0) return false;
  const double v = std::min(pc.limits.max_speed, std::max(norm(proposed.linear()), norm(u_h.linear())));
  const double zone = stopping_zone_m(v, pc.control.stop_zone_time_s, pc.control.stop_distance_m, pc.limits.max_accel);
  if (holding) {
    const Vec2 along = norm(u_h.linear()) > 1e-3 ? u_h.linear() : proposed.linear();
    return norm(along) > 1e-3 && clearance.sweep_unmapped(map_T_base, along, DirectionFrame::base, zone).hit;
  }
  if (!(norm(proposed.linear()) > 1e-3)) return false;
  const SweepResult lane = clearance.sweep_unmapped(map_T_base, proposed.linear(), DirectionFrame::base, zone);
  return lane.hit && clearance.unmapped_age(lane.obstacle_point, 0.15) < kAppearedS;
}

// Follow mode's corridor suggestion. The follow law already heads for its place at the person's
// pace; the corridor (planned to that place, round live obstacles and walls) only steers when
// the straight way there is blocked, i.e. when the path is a detour (longer than the straight
// line by kDetourM): then it leads along its carrot at the law's pace before the proxemic rule
// (pace_mps: a straight way that runs into the person is cut to nothing by the rule, the detour
// goes round), with the law's turn (which keeps the person in a side laser). Otherwise the
// corridor's carrot, a point on the straight line to where the place was, would only lag the
// moving place.
Twist2 follow_suggestion(const Corridor& corridor, const Pose2& map_T_base, const Twist2& u_h, double pace) noexcept {
  constexpr double kDetourM = 0.15;
  CorridorProjection pr;
  if (!(pace > 1e-6) || !project(corridor, map_T_base.position(), pr)) return u_h;
  const double left = corridor.length - pr.s;
  if (left <= norm(corridor.goal.position() - map_T_base.position()) + kDetourM) return u_h;
  const Vec2 to_carrot = rotate(carrot(corridor, pr).position() - map_T_base.position(), -map_T_base.yaw);  // base frame
  if (!(norm(to_carrot) > 1e-6)) return u_h;
  const Vec2 dir = normalized(to_carrot);
  return Twist2{dir.x * pace, dir.y * pace, u_h.omega};
}

// Follow mode walks among people the tracker knows, also where the lasers do not see them
// (Pepper's blind rear wedge and the gaps between its three lasers, where a passer-by sliding
// round the base was touched): a tracked passer-by's predicted body, while its track is fresh,
// is the nearest obstacle when it is nearer than what the lasers show. d and n_base (unit,
// base frame, toward the obstacle) are replaced then. Allocation-free.
void nearer_tracked_passer_by(const Follower& follower, const FollowerConfig& config, double now, const Pose2& map_T_base,
                              double& d, Vec2& n_base) noexcept {
  const PersonTracker& people = follower.tracker();
  const int target_id = follower.target().track_id();
  for (int i = 0; i < people.count(); ++i) {
    const PersonTrack& t = people.track(i);
    if (!t.confirmed() || t.id == target_id || now - t.last_update_s > config.passer_by_coast_s) continue;
    const Vec2 q = t.position_at(now);
    const double dist = follower.law().footprint_distance(map_T_base, q) - config.passer_by_radius_m;
    if (dist < d && norm(q - map_T_base.position()) > 1e-6) {
      d = dist;
      n_base = rotate(normalized(q - map_T_base.position()), -map_T_base.yaw);
    }
  }
}

}  // namespace


struct SharedController::Impl {
  SharedControllerConfig config;
  PartConfigs parts;  // what the parts were configured with, built from config
  bool configured = false;
  std::shared_ptr<const OccupancyGrid> prior;
  ComplianceLaw law;
  SafetyMonitor safety;
  Footprint footprint;
  LocalClearanceMap clearance;
  intent::IntentEstimator intent;
  Follower follower;
  CorridorPlanner planner;
  Blender blender;
  Corridor corridor;  // the step's copy of the newest corridor (fixed capacity)
  double last_inline_plan = -1e300;  // inline_planning: step time of the last plan
  bool way_blocked = false;          // the stop zone holds the base (see step())
  double inline_planning_s = 0.0;    // inline_planning: this step's planning time (not the step's)
  LiveObstacles live; // the window's live obstacles for the planner (fixed capacity, no stack copy)
  StepDetails details;
};

SharedController::SharedController() : impl_(std::make_unique<Impl>()) {}
SharedController::~SharedController() {
  if (impl_) impl_->planner.stop();
}

void SharedController::configure(const SharedControllerConfig& config, std::shared_ptr<const OccupancyGrid> prior_map) {
  if (std::string e = check(config); !e.empty()) throw InputError("", "", "", e);
  Impl& m = *impl_;
  m.planner.stop();
  m.configured = false;
  m.config = config;
  m.prior = std::move(prior_map);
  m.parts = part_configs(config);
  m.law = ComplianceLaw(m.parts.compliance);
  if (std::string e = m.safety.configure(m.parts.safety); !e.empty()) throw InputError("", "", "", e);
  if (std::string e = m.blender.configure(m.parts.blend); !e.empty()) throw InputError("", "", "", e);
  m.footprint = Footprint(config.footprint);
  m.clearance.configure(config.clearance, m.footprint, config.layout, m.prior.get());
  // One distance field of the prior map, for the planner and the follow law's places.
  std::shared_ptr<DistanceField> field;
  if (m.prior && (config.use_planner || config.mode == ControlMode::follow)) {
    field = std::make_shared<DistanceField>();
    field->build(*m.prior, true, 5.0);
  }
  if (config.mode == ControlMode::follow) {
    m.follower.configure(config.layout, config.follower, config.planner.limits);
    m.follower.set_geometry(m.footprint, field);
  } else {
    m.intent.configure(m.parts.intent, config.patient);
  }
  m.corridor = Corridor{};
  if (config.use_planner && m.prior) {
    m.planner.configure(m.parts.planning);
    m.planner.set_map(m.prior, field);
    if (config.inline_planning) {
      m.planner.start_inline();
    } else {
      m.planner.start();
    }
  }
  m.details = StepDetails{};
  m.way_blocked = false;
  m.configured = true;
}

void SharedController::set_route(const std::vector<Vec2>& route) {
  std::vector<Pose2> poses;
  poses.reserve(route.size());
  for (std::size_t i = 0; i < route.size(); ++i) {
    // Heading along the course: toward the next point (the last keeps the previous heading).
    const Vec2 from = i == 0 ? route[0] : route[i - 1];
    const Vec2 to = i == 0 && route.size() > 1 ? route[1] : route[i];
    const Vec2 d = to - from;
    const double travel = squared_norm(d) > 0 ? std::atan2(d.y, d.x) : 0.0;
    poses.push_back(Pose2{route[i].x, route[i].y, wrap_angle(travel + impl_->parts.planning.travel_yaw_offset)});
  }
  impl_->planner.set_route(std::move(poses));
}

Status SharedController::step(const StepInput& in, StepOutput& out) noexcept {
  const auto t0 = std::chrono::steady_clock::now();
  Impl& m = *impl_;
  out = StepOutput{};
  if (!m.configured) {
    out.status = Status::not_configured;
    return out.status;
  }
  StepDetails& det = m.details;

  // 1. The inputs: clock, freshness and validity of every source, latches, thermal guard.
  SafetyVerdict verdict;
  const Status safety_status = m.safety.assess(in, verdict);
  det.safety_status = safety_status;
  const Pose2 map_T_base = in.map_T_base.value;
  const bool pose_ok = in.map_T_base.received() && is_finite(map_T_base);

  // 2. Clearance of the footprint against the prior map plus live returns.
  double d = 1e9;
  Vec2 n_base;
  if (pose_ok) {
    m.clearance.update(in.now, map_T_base, in.sensors);
    // The planner plans on the prior map: what the lasers see beyond it goes along (decimated there).
    if (m.config.use_planner && m.prior) {
      m.clearance.live_obstacles(m.live, m.config.planning.live_prior_gap);
      m.planner.set_live_obstacles(m.live);
    }
    const ClearanceResult c = m.clearance.clearance(map_T_base);
    if (!c.beyond_range) {
      d = c.distance;
      n_base = rotate(c.direction, -map_T_base.yaw);
    }
  }
  // Follow mode's proxemic guard gives way to people but must not run into the building: toward
  // the nearest obstacle no faster than the base can brake for before the stop distance.
  KeepOff wall;
  if (d < 1e9) {
    const double room = std::max(0.0, d - m.config.planner.control.stop_distance_m);
    wall = KeepOff{n_base, std::sqrt(2.0 * m.config.planner.limits.max_accel * room)};
  }
  if (pose_ok && m.config.mode == ControlMode::follow) {
    nearer_tracked_passer_by(m.follower, m.config.follower, in.now, map_T_base, d, n_base);
  }
  const double rc = m.law.value(d);

  // 3. What the person wants: the push (assisted modes) or the follow target.
  Twist2 u_h;
  double pace = 0.0;
  Status mode_status = Status::ok;
  bool wants_motion = true;
  if (m.config.mode == ControlMode::follow) {
    // The therapist designates the person at the start through an external observation (a
    // camera tracker or the console): the robot never picks someone on its own.
    if (m.follower.target().state() == TargetState::none && in.person.fresh(in.now, m.config.follower.person_timeout_s) &&
        !m.follower.looking_behind()) {
      // Nobody tracked where the therapist points: the person stands in Pepper's rear blind
      // wedge (131-229 deg). Turn so that a side laser sees behind, then take the person there.
      if (m.follower.designate_observed(in.person) == 0) m.follower.look_behind(map_T_base);
    }
    if (pose_ok) m.follower.set_travel(map_T_base.rotate_vector(m.safety.last_command().linear()));
    mode_status = m.follower.step(in.now, map_T_base, in.sensors, in.person, u_h);
    const FollowedPerson& target = m.follower.target();
    out.followed_person = {target.track_id(), target.state() == TargetState::tracking, target.predicted_position(in.now)};
    pace = u_h.speed();
    // Waiting and searching are normal follow states with their own motion (slowing down,
    // turning to look, looking behind at the start): only a fault holds the base still.
    wants_motion = is_ok(mode_status);
  } else {
    det.intent = m.intent.update(in.now, in.joints.value, in.sensors.contacts.value);
    const intent::IntentOutput& io = det.intent;
    // The therapist's reset gesture releases the one bumper latch, the safety layer's (from the
    // next cycle: this one's verdict is taken).
    if (io.latch_reset_asked) m.safety.reset_bumper_latch();
    u_h = io.u_h;
    pace = u_h.speed();
    out.push_force_n = io.push_magnitude;
    out.push_force = io.push_force;
    out.intent_confidence = io.confidence;
    if (!is_ok(io.status)) {
      mode_status = io.status;
      wants_motion = false;
    } else if (io.locked) {
      mode_status = Status::locked;
      wants_motion = false;
    } else if (!io.pushing && m.config.mode == ControlMode::assisted) {
      mode_status = Status::idle;  // the assisted loop: no command below the push threshold K
      wants_motion = false;
    }
  }

  // 4. The corridor: tell the worker where we are and what the person wants; take its newest.
  // Follow mode asks for a corridor to the follow law's place beside the person while it has
  // one (tracking), and steers with it only where the straight way is blocked (see
  // follow_suggestion()).
  Twist2 u_c;
  bool corridor_valid = false;
  const bool follow = m.config.mode == ControlMode::follow;
  const bool follow_place = follow && m.follower.target().state() == TargetState::tracking && is_ok(mode_status);
  if (m.config.use_planner && m.prior && pose_ok && (!follow || follow_place)) {
    PlanRequest request{map_T_base, map_T_base.rotate_vector(u_h.linear()), in.now};
    if (follow) {
      const FollowDiagnostics& fd = m.follower.law().diagnostics();
      request.has_goal = true;
      request.goal = Pose2{fd.place.x, fd.place.y, fd.heading_rad};
    }
    m.planner.request(request);
    if (m.config.inline_planning && in.now - m.last_inline_plan >= m.config.inline_planning_period_s) {
      // Simulation only (see the config): the worker's job on this thread, not timed as the step's.
      const auto p0 = std::chrono::steady_clock::now();
      m.planner.plan_now();
      m.inline_planning_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - p0).count();
      m.last_inline_plan = in.now;
    }
    corridor_valid = m.planner.latest(m.corridor);
    if (corridor_valid && follow) {
      // The detour keeps the follow law's distance to the person (only a component toward
      // them is removed, so going round them stays).
      u_c = m.follower.keep_off_person(map_T_base, follow_suggestion(m.corridor, map_T_base, u_h, m.follower.law().diagnostics().pace_mps));
    } else if (corridor_valid) {
      u_c = suggest(m.corridor, map_T_base, pace);
    }
    det.planner_status = m.planner.status();
  }
  if (!corridor_valid) {
    // No corridor: the safe version of the push is the suggestion. The study reduces only the
    // component of the motion that points at the obstacle, so the person's push with that
    // component removed (sliding along the wall) is what the robot would do on its own.
    const double toward = dot(u_h.linear(), n_base);
    u_c = toward > 0.0 ? Twist2{u_h.vx - toward * n_base.x, u_h.vy - toward * n_base.y, u_h.omega} : u_h;
  }

  // 5. The command: non-assisted follows the push and nothing else; the other loops blend.
  const double speed_factor = verdict.speed_factor;  // the one thermal guard's (safety)
  det.speed_factor = speed_factor;
  Twist2 proposed;
  Status status = mode_status;
  Status proxemic_status = Status::ok;  // follow mode: the proxemic guard's account
  if (verdict.stop) {
    status = safety_status;
  } else if (!wants_motion) {
    proposed = Twist2{};  // decelerates to a stop within the limits (safety.apply)
  } else if (m.config.mode == ControlMode::non_assisted) {
    proposed = u_h;
    d = 1e9;  // the non-assisted loop ignores obstacles by definition
  } else {
    BlendInput bi;
    bi.intent = u_h;
    bi.corridor = u_c;
    bi.corridor_valid = true;  // u_c is the corridor's carrot, or the push's safe component
    bi.previous = m.safety.last_command();
    bi.dt = m.safety.dt();
    bi.clearance_m = d;
    bi.obstacle_direction = n_base;
    bi.clearance_gradient = -n_base;  // moving away from the witness point increases d fastest
    bi.speed_factor = speed_factor;
    if (follow && pose_ok) m.follower.proxemic_limit(map_T_base, bi.keep_off_direction, bi.keep_off_speed_mps);
    BlendOutput bo;
    const Status bs = m.blender.blend(bi, bo);
    det.blend_status = bs;
    proposed = bo.command;
    out.active_constraint = bo.active_constraint;
    // People do not give way to the robot: it moves out of the way of everyone it tracks (see
    // ProxemicGuard), before the approach limit checks the way it takes (backing off included).
    if (follow && pose_ok) {
      const ProxemicVerdict pv = m.follower.guard_people(in.now, map_T_base, m.safety.last_command(), wall, proposed);
      if (pv != ProxemicVerdict::clear) {
        out.active_constraint = ActiveConstraint::proxemics;
        proxemic_status = pv == ProxemicVerdict::cornered ? Status::person_too_close : Status::giving_way;
      }
    }
    if (follow && pose_ok &&
        approach_limited(proposed, m.config.follower.approach_time_s, m.clearance, m.config.planner.control.stop_distance_m,
                         m.config.planner.limits.max_accel, map_T_base)) {
      out.active_constraint = ActiveConstraint::approach;
    }
    out.fallback = bo.fallback;
    out.solver_evaluations = bo.evaluations;
    if (!is_ok(bs) || bs == Status::limited) status = bs;
    if (proxemic_status == Status::person_too_close || (proxemic_status == Status::giving_way && is_ok(status))) {
      status = proxemic_status;
    }
  }
  if (status == Status::ok && is_ok(safety_status) && safety_status != Status::ok) status = safety_status;

  // Turning is not in the blend's constraints (its problem separates v and omega) and Pepper's
  // shell is not round: a turn in place can swing a corner into a wall. Predict the pose half a
  // second ahead; if the turn would bring the shell inside the stop distance (and closer than
  // now), drop the turn and keep the translation, which the blend has already made safe.
  if (pose_ok && proposed.omega != 0.0 && m.config.mode != ControlMode::non_assisted) {
    const ClearanceResult ahead = m.clearance.clearance(integrate(map_T_base, proposed, kTurnHorizonS));
    if (!ahead.beyond_range && ahead.distance < m.config.planner.control.stop_distance_m && ahead.distance < d) {
      proposed.omega = 0.0;
      out.active_constraint = ActiveConstraint::clearance;
    }
  }

  // Where the base's back leads no laser sees: the motion that way is held to what the back
  // sonar can stop for (see blind_lead_limit.hpp). The pushed walks only: follow mode turns to
  // look behind, non-assisted ignores obstacles by definition.
  if (pose_ok && m.config.mode == ControlMode::assisted && wants_motion && !verdict.stop) {
    const ControlLoopConfig& loop = m.config.planner.control;
    const BlindLeadResult blind = blind_lead_limited(proposed, m.config.layout, in.sensors, m.footprint,
                                                     loop.blind_lead_reaction_s, loop.stop_distance_m,
                                                     m.config.planner.limits.max_accel);
    if (blind.limited) out.active_constraint = ActiveConstraint::blind_lead;
    if (blind.blocked && is_ok(status)) status = Status::blind_way_blocked;
  }

  // The stop zone (see stop_zone_holds()); for an obstacle that proved static, way_round_opens()
  // lifts the hold where the corridor leads round it.
  m.way_blocked = pose_ok && m.config.mode == ControlMode::assisted && wants_motion &&
                  stop_zone_holds(m.way_blocked, m.clearance, m.config.planner, map_T_base, proposed, u_h) &&
                  !way_round_opens(m.clearance, m.config.planner, map_T_base, u_h, u_c, corridor_valid);
  if (m.way_blocked) {
    // The whole command: turning in place swung the lane off the person, and the base then
    // crept round them.
    proposed = Twist2{};
    out.active_constraint = ActiveConstraint::stop_zone;
    if (is_ok(status)) status = Status::way_blocked;
  }

  // 6. The safety layer has the last word: stop distance, decelerating stops, limits.
  Twist2 command;
  const Status applied = m.safety.apply(verdict, proposed, d, n_base, command);
  if (!is_ok(applied) && is_ok(status)) status = applied;
  if (m.config.mode != ControlMode::follow && status == Status::ok && det.planner_status == Status::finished) {
    status = Status::finished;
  }

  out.command = command;
  out.status = status;
  out.compliance = rc;
  out.clearance_m = d;
  out.obstacle_direction = n_base;
  out.intent = u_h;
  out.corridor_suggestion = u_c;
  out.corridor_valid = corridor_valid;
  if (command.is_zero() && !proposed.is_zero() && out.active_constraint == ActiveConstraint::none) {
    out.active_constraint = ActiveConstraint::stop;
  }
  out.step_duration_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() - m.inline_planning_s;
  m.inline_planning_s = 0.0;
  return status;
}

void SharedController::set_locked(bool locked) noexcept { impl_->intent.set_locked(locked); }

bool SharedController::reset_bumper_latch() noexcept { return impl_->safety.reset_bumper_latch(); }

bool SharedController::designate_person(int track_id, double now) noexcept {
  return impl_->follower.designate(track_id, now);
}

int SharedController::designate_nearest_person_behind(const Pose2& map_T_base, double now) noexcept {
  return impl_->follower.designate_nearest_behind(map_T_base, now);
}

const SharedControllerConfig& SharedController::config() const noexcept { return impl_->config; }
const PartConfigs& SharedController::parts() const noexcept { return impl_->parts; }
intent::IntentEstimator& SharedController::intent() noexcept { return impl_->intent; }
const Corridor& SharedController::corridor() const noexcept { return impl_->corridor; }
const StepDetails& SharedController::details() const noexcept { return impl_->details; }

}  // namespace walkmate
