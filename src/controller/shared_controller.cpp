#include "walkmate/controller/shared_controller.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "controller/approach_limit.hpp"
#include "controller/intent_source.hpp"
#include "controller/motion_guards.hpp"
#include "controller/step_status.hpp"
#include "walkmate/blending/blender.hpp"
#include "walkmate/clearance/distance_field.hpp"
#include "walkmate/core/compliance.hpp"
#include "walkmate/core/error.hpp"
#include "walkmate/planning/corridor_planner.hpp"
#include "walkmate/safety/safety_monitor.hpp"

namespace walkmate {


namespace {

// The step's memory from one cycle to the next, kept in one place and passed along.
struct StepMemory {
  Twist2 last_command;                 // what the base was sent last cycle (base frame)
  bool way_blocked = false;            // the stop zone holds the base
  double last_inline_plan_s = -1e300;  // inline_planning: step time of the last plan
};

// With no corridor, the safe version of the push is the suggestion. The study reduces only the
// component of the motion that points at the obstacle, so the push with that component removed
// (sliding along the wall) is what the robot would do on its own.
Twist2 safe_part(const Twist2& u_h, const Vec2& n_base) noexcept {
  const double toward = dot(u_h.linear(), n_base);
  return toward > 0.0 ? Twist2{u_h.vx - toward * n_base.x, u_h.vy - toward * n_base.y, u_h.omega} : u_h;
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
  StepDetails details;
  PushSource push{intent, details.intent};
  FollowSource follow{follower, config.follower};
  IntentSource* source = &push;  // the mode's (configure())
  Corridor corridor;  // the step's copy of the newest corridor (fixed capacity)
  CorridorProjection projection;  // the base's projection on it this cycle (when `projected`)
  bool projected = false;
  LiveObstacles live; // the window's live obstacles for the planner (fixed capacity, no stack copy)
  StepMemory memory;
  double inline_planning_s = 0.0;  // inline_planning: this step's planning time (not the step's)

  bool plans() const noexcept { return config.use_planner && prior != nullptr; }
  double nearest_obstacle(const StepInput& in, const Pose2& map_T_base, bool pose_ok, Vec2& n_base) noexcept;
  KeepOff wall_limit(double d, const Vec2& n_base) const noexcept;
  bool corridor_suggestion(const StepInput& in, const Pose2& map_T_base, const IntentReading& want, Twist2& u_c,
                           Vec2& carrot_map) noexcept;
  Twist2 blend(const IntentReading& want, const Twist2& u_c, double d, const Vec2& n_base, const SafetyVerdict& verdict,
               const Pose2& map_T_base, bool pose_ok, StepOutput& out, StatusVotes& votes) noexcept;
};

// The footprint's clearance d (m) to the prior map plus the live returns, and the unit direction
// toward the nearest point (base frame). 1e9 when nothing is within range or there is no pose.
double SharedController::Impl::nearest_obstacle(const StepInput& in, const Pose2& map_T_base, bool pose_ok,
                                                Vec2& n_base) noexcept {
  if (!pose_ok) return 1e9;
  clearance.update(in.now, map_T_base, in.sensors);
  // The planner plans on the prior map: what the lasers see beyond it goes along (decimated there).
  if (plans()) {
    clearance.live_obstacles(live, config.planning.live_prior_gap);
    planner.set_live_obstacles(live);
  }
  const ClearanceResult c = clearance.clearance(map_T_base);
  if (c.beyond_range) return 1e9;
  n_base = rotate(c.direction, -map_T_base.yaw);
  return c.distance;
}

// Follow mode's proxemic guard gives way to people but must not run into the building: toward
// the nearest obstacle no faster than the base can brake for before the stop distance.
KeepOff SharedController::Impl::wall_limit(double d, const Vec2& n_base) const noexcept {
  if (!(d < 1e9)) return KeepOff{};
  const double room = std::max(0.0, d - config.planner.control.stop_distance_m);
  return KeepOff{n_base, speed_for_room_mps(room, 0.0, config.planner.limits.max_accel)};
}

// Tells the planner's worker where the base is and what the person wants, and takes its newest
// corridor; true with the corridor's suggestion in u_c (base frame) when it leads this reading. The
// corridor's carrot (map frame) goes to the diagnostics whenever there is a corridor.
bool SharedController::Impl::corridor_suggestion(const StepInput& in, const Pose2& map_T_base, const IntentReading& want,
                                                 Twist2& u_c, Vec2& carrot_map) noexcept {
  PlanRequest request{map_T_base, map_T_base.rotate_vector(want.u_h.linear()), in.now};
  request.has_goal = want.has_goal;
  request.goal = want.goal;
  planner.request(request);
  if (config.inline_planning && in.now - memory.last_inline_plan_s >= config.inline_planning_period_s) {
    // Simulation only (see the config): the worker's job on this thread, not timed as the step's.
    const auto p0 = std::chrono::steady_clock::now();
    planner.plan_now();
    inline_planning_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - p0).count();
    memory.last_inline_plan_s = in.now;
  }
  details.planner_status = planner.status();
  projected = false;
  if (!planner.latest(corridor)) return false;
  projected = project(corridor, map_T_base.position(), projection);
  if (projected) carrot_map = carrot(corridor, projection).position();
  return source->suggestion(corridor, projected ? &projection : nullptr, map_T_base, want, u_c);
}

// R_c(d) |u - u_h|^2 + (1 - R_c(d)) |u - u_c|^2 + smoothing, under the hard limits and the
// clearance constraints (Blender).
Twist2 SharedController::Impl::blend(const IntentReading& want, const Twist2& u_c, double d, const Vec2& n_base,
                                     const SafetyVerdict& verdict, const Pose2& map_T_base, bool pose_ok, StepOutput& out,
                                     StatusVotes& votes) noexcept {
  BlendInput bi;
  bi.intent = want.u_h;
  bi.corridor = u_c;
  bi.corridor_valid = true;  // u_c is the corridor's carrot, or the push's safe part
  bi.previous = memory.last_command;
  bi.dt = verdict.dt_s;
  bi.clearance_m = d;
  bi.obstacle_direction = n_base;
  bi.clearance_gradient = -n_base;  // moving away from the witness point increases d fastest
  bi.speed_factor = verdict.speed_factor;
  if (pose_ok) source->keep_off(map_T_base, bi.keep_off_direction, bi.keep_off_speed_mps);
  BlendOutput bo;
  const Status bs = blender.blend(bi, bo);
  details.blend_status = bs;
  if (!is_ok(bs) || bs == Status::limited) votes.blend = bs;
  out.active_constraint = bo.active_constraint;
  out.fallback = bo.fallback;
  out.solver_evaluations = bo.evaluations;
  out.solver_slsqp_called = bo.slsqp_called;
  return bo.command;
}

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
  m.push.set_mode(config.mode);
  m.source = config.mode == ControlMode::follow ? static_cast<IntentSource*>(&m.follow) : &m.push;
  m.details = StepDetails{};
  m.memory = StepMemory{};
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
  const ControlMode mode = m.config.mode;
  StatusVotes votes;  // each stage's account; merged by priority at the end (step_status.hpp)

  // 1. The inputs: clock, freshness and validity of every source, latches, thermal guard.
  SafetyVerdict verdict;
  votes.safety = m.details.safety_status = m.safety.assess(in, verdict);
  m.details.speed_factor = verdict.speed_factor;
  const Pose2 map_T_base = in.map_T_base.value;
  const bool pose_ok = in.map_T_base.received() && is_finite(map_T_base);

  // 2. Perception: the nearest obstacle to the footprint (the source may know nearer people).
  Vec2 n_base;
  double d = m.nearest_obstacle(in, map_T_base, pose_ok, n_base);
  const KeepOff wall = m.wall_limit(d, n_base);
  if (pose_ok) m.source->nearest_obstacle(in.now, map_T_base, d, n_base);
  const double rc = m.law.value(d);

  // 3. What the person wants: the push, or the follow target.
  const IntentReading want = m.source->read(in, map_T_base, pose_ok, m.memory.last_command);
  votes.source = want.status;
  // The therapist's reset gesture releases the one bumper latch, the safety layer's (from the
  // next cycle: this one's verdict is taken).
  if (want.latch_reset_asked) m.safety.reset_bumper_latch();

  // 4. The corridor's suggestion u_c; without a corridor that leads, the push's safe part.
  Twist2 u_c;
  Vec2 carrot_map;
  const bool corridor_valid =
      m.plans() && pose_ok && want.wants_corridor && m.corridor_suggestion(in, map_T_base, want, u_c, carrot_map);
  if (!corridor_valid) {
    u_c = safe_part(want.u_h, n_base);
    if (m.plans() && stage_of(m.details.planner_status) == 4) votes.corridor = Status::no_corridor;
  }

  // 5. The command: non-assisted follows the push and nothing else; the other loops blend.
  Twist2 proposed;  // zero: decelerates to a stop within the limits (safety.apply)
  const bool moves = !verdict.stop && want.wants_motion;
  if (moves && mode == ControlMode::non_assisted) {
    proposed = want.u_h;
    d = 1e9;  // the non-assisted loop ignores obstacles by definition
  } else if (moves) {
    proposed = m.blend(want, u_c, d, n_base, verdict, map_T_base, pose_ok, out, votes);
  }

  // 6. The guards on the blend's command, in order (motion_guards.hpp).
  GuardScene scene{m.config,
                   m.clearance,
                   m.footprint,
                   in.sensors,
                   mode == ControlMode::follow ? &m.follower : nullptr,
                   in.now,
                   pose_ok,
                   map_T_base,
                   want.u_h,
                   u_c,
                   corridor_valid,
                   corridor_valid && m.projected ? &m.corridor : nullptr,
                   m.projection,
                   m.memory.last_command,
                   d,
                   wall,
                   moves && mode != ControlMode::non_assisted,
                   want.wants_motion,
                   &m.memory.way_blocked};
  run_motion_guards(mode, scene, proposed, out.active_constraint, votes);

  // 7. The safety layer has the last word: stop distance, decelerating stops, limits.
  Twist2 command;
  const Status applied = m.safety.apply(verdict, proposed, d, n_base, command);
  if (!is_ok(applied)) votes.applied = applied;
  m.memory.last_command = command;
  if (mode != ControlMode::follow && m.details.planner_status == Status::finished) votes.route = Status::finished;

  out.command = command;
  out.status = merge_status(votes);
  out.compliance = rc;
  out.clearance_m = d;
  out.obstacle_direction = n_base;
  out.intent = want.u_h;
  out.intent_confidence = want.confidence;
  out.push_force_n = want.push_force_n;
  out.push_force = want.push_force;
  out.followed_person = want.followed;
  out.corridor_suggestion = u_c;
  out.corridor_valid = corridor_valid;
  out.corridor_carrot = carrot_map;
  if (command.is_zero() && !proposed.is_zero() && out.active_constraint == ActiveConstraint::none) {
    out.active_constraint = ActiveConstraint::stop;
  }
  out.step_duration_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() - m.inline_planning_s;
  m.inline_planning_s = 0.0;
  return out.status;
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
