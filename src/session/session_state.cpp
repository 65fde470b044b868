#include "session/session_state.hpp"

#include <algorithm>
#include <cmath>

namespace walkmate::session {

std::size_t status_slot(Status s) noexcept {
  const int code = static_cast<int>(s);
  const int i = code - kStatusCodeMin;
  if (i < 0 || i >= static_cast<int>(kStatusSlots) - 1) return kStatusSlots - 1;
  return static_cast<std::size_t>(i);
}

int slot_code(std::size_t slot, bool& unknown) noexcept {
  unknown = slot >= kStatusSlots - 1;
  return unknown ? 0 : static_cast<int>(slot) + kStatusCodeMin;
}

void SessionState::configure(const SessionConfig& c) {
  config = c;
  path_buf.assign(c.path_capacity, PathPoint{});
  stop_buf.assign(c.episode_capacity, StopEpisode{});
  takeover_buf.assign(c.episode_capacity, TakeoverEpisode{});
  status_buf.assign(c.episode_capacity, StatusEpisode{});
  obstacle_buf.assign(c.obstacle_capacity, Vec2{});
  footprint = c.footprint.empty() ? default_footprint() : c.footprint;
  reset();
}

void SessionState::reset() noexcept {
  // Everything but the configuration and the buffers' storage.
  std::vector<PathPoint> p = std::move(path_buf);
  std::vector<StopEpisode> s = std::move(stop_buf);
  std::vector<TakeoverEpisode> t = std::move(takeover_buf);
  std::vector<StatusEpisode> f = std::move(status_buf);
  std::vector<Vec2> o = std::move(obstacle_buf);
  std::vector<Vec2> shape = std::move(footprint);
  SessionConfig c = std::move(config);  // moved: a copy would allocate
  *this = SessionState{};
  config = std::move(c);
  path_buf = std::move(p);
  stop_buf = std::move(s);
  takeover_buf = std::move(t);
  status_buf = std::move(f);
  obstacle_buf = std::move(o);
  footprint = std::move(shape);
  spacing = config.path_spacing_m;
  period = config.path_period_s;
  push.set_gap(config.merge_gap_s);
  takeover.set_gap(config.merge_gap_s);
  warning.set_gap(config.merge_gap_s);
}

void SessionState::add_path_point(double t, Vec2 p) noexcept {
  if (path_buf.empty()) return;
  if (path_n == path_buf.size()) {
    // Full: keep every second point (the first and the newest stay) and halve the density from
    // now on, so a session longer than planned still fits in the same memory.
    std::size_t k = 0;
    for (std::size_t i = 0; i < path_n; i += 2) path_buf[k++] = path_buf[i];
    if (path_buf[k - 1].t != path_buf[path_n - 1].t) path_buf[k++] = path_buf[path_n - 1];
    path_n = k;
    spacing *= 2.0;
    period *= 2.0;
    if (path_n == path_buf.size()) return;  // capacity too small to thin (cannot happen: >= 16)
  }
  path_buf[path_n++] = PathPoint{t, p, pending_compliance, pending_steering, person_known, person};
  pending_compliance = 1.0;
  pending_steering = 0.0;
}

void SessionState::add_obstacle_point(Vec2 p) noexcept {
  if (obstacle_buf.empty()) return;
  if (obstacle_n == obstacle_buf.size()) {
    // Full: every second point, as the path does; the places stay, only denser than needed.
    std::size_t k = 0;
    for (std::size_t i = 0; i < obstacle_n; i += 2) obstacle_buf[k++] = obstacle_buf[i];
    obstacle_n = k;
  }
  obstacle_buf[obstacle_n++] = p;
}

// Beyond the clearance queries' range a reported clearance means "nothing near" (the
// non-assisted loop reports 1e9 m: no obstacle at all).
constexpr double kNothingNearM = 4.0;

void SessionState::sight_obstacle(const StepOutput& out) noexcept {
  sighting = ObstacleSighting{};
  // Input and setup faults carry no measurement.
  const int stage = stage_of(out.status);
  const double d = out.clearance_m;
  const double n = norm(out.obstacle_direction);
  if (!have_pose || stage == 1 || stage == 6 || !std::isfinite(d) || d > kNothingNearM || !(n > 0.5)) return;
  const Vec2 dir = out.obstacle_direction * (1.0 / n);
  // The footprint's point facing the obstacle: its support vertex along the direction (the
  // middle of an edge when the direction is that edge's normal).
  double reach = -1e9;
  for (const Vec2& v : footprint) reach = std::max(reach, dot(v, dir));
  Vec2 edge{};
  int count = 0;
  for (const Vec2& v : footprint) {
    if (dot(v, dir) >= reach - 0.01) {
      edge = edge + v;
      ++count;
    }
  }
  edge = edge * (1.0 / count);
  const Vec2 in_base = edge + dir * std::max(0.0, d);
  sighting.known = true;
  sighting.position = pose_full.transform(in_base);
  sighting.clearance_m = std::max(0.0, d);
}

void SessionState::record_status(const StepOutput& out, double t0, double t1) noexcept {
  const std::size_t slot = status_slot(out.status);
  status_s[slot] += t1 - t0;
  // A status that flickers (a stop that releases for a cycle or two) is one episode, not dozens:
  // an entry counts when the status was away for at least merge_gap_s.
  const bool entry =
      slot != last_slot && (status_entries[slot] == 0 || t0 - status_last_end[slot] >= config.merge_gap_s);
  if (entry) ++status_entries[slot];
  status_last_end[slot] = t1;
  last_slot = slot;
  if (is_ok(out.status)) return;
  // Fault and safety stops keep when, how long, where and (for safety) what was nearest.
  if (entry) {
    if (status_ep_n < status_buf.size()) {
      status_buf[status_ep_n++] = StatusEpisode{out.status, t0, 0.0, pose, sighting};
      status_ep_of[slot] = status_ep_n;
    } else {
      status_ep_of[slot] = 0;
      ++dropped;
    }
  }
  if (status_ep_of[slot] == 0) return;
  StatusEpisode& e = status_buf[status_ep_of[slot] - 1];
  e.duration_s = t1 - e.start_s;
  if (sighting.known && (!e.obstacle.known || sighting.clearance_m < e.obstacle.clearance_m)) e.obstacle = sighting;
}

void SessionState::end_stop(double end) noexcept {
  const double d = end - still_since;
  if (!(has_moved && d >= config.min_stop_s)) return;
  ++stops;
  stopped_time += d;
  longest_stop = std::max(longest_stop, d);
  if (stop_n < stop_buf.size()) {
    stop_buf[stop_n++] = StopEpisode{still_since, d, still_position};
  } else {
    ++dropped;
  }
}

namespace {
// The trial's limits and the therapist's settings (backward off, turning for east/west) are not
// the robot taking over: only obstacle-driven shaping (or none: the blend's own choice) is.
bool obstacle_shaped(ActiveConstraint c) noexcept {
  return c == ActiveConstraint::none || c == ActiveConstraint::obstacle_direction || c == ActiveConstraint::clearance ||
         c == ActiveConstraint::stop || c == ActiveConstraint::approach || c == ActiveConstraint::blind_lead;
}

double speed_of(const StepInput& in, Vec2 pose, Vec2 prev_pose, bool have_prev, double dt) noexcept {
  if (in.base_velocity.received() && is_finite(in.base_velocity.value)) return in.base_velocity.value.speed();
  if (have_prev && dt > 0.0) return norm(pose - prev_pose) / dt;  // no odometry: localisation
  return 0.0;
}
}  // namespace

void SessionState::record(const StepInput& in, const StepOutput& out, const intent::IntentOutput* intent) noexcept {
  if (!std::isfinite(in.now)) return;
  if (started && in.now <= t_prev) return;  // time must increase
  double dt = 0.0;
  if (!started) {
    started = true;
    t_first = in.now;
  } else {
    dt = in.now - t_prev;
    if (dt > config.max_gap_s) {
      ++pauses;  // the recording paused: not session time
      dt = 0.0;
    }
  }
  t_prev = in.now;
  ++cycles;
  // Session-relative times of this cycle's interval (t0, t1].
  const double t1 = session_time + dt;
  const double t0 = session_time;
  session_time = t1;
  t_last_rel = t1;

  const bool had_pose = have_pose;
  if (in.map_T_base.received() && is_finite(in.map_T_base.value)) {
    prev_pose = pose;
    pose_full = in.map_T_base.value;
    pose = pose_full.position();
    have_pose = true;
  }

  // --- walking, stops -------------------------------------------------------------------------
  const double speed = speed_of(in, pose, prev_pose, had_pose && have_pose, dt);
  const bool moving = speed > config.moving_speed_mps;
  max_speed = std::max(max_speed, speed);
  if (moving) {
    // Only while walking: odometry jitter of a robot standing still would add up over an hour.
    distance += speed * dt;
    walking_time += dt;
  }
  if (moving && still) {
    end_stop(t0);
    still = false;
    has_moved = true;
  } else if (!moving && !still) {
    still = true;
    still_since = t0;
    still_position = pose;
  }

  // --- pushes ---------------------------------------------------------------------------------
  const bool pushing = out.intent_confidence >= config.push_confidence || out.push_force_n >= config.push_force_n;
  switch (push.update(pushing, t0, t1)) {
    case Episode::Edge::started:
      ++pushes;
      break;
    case Episode::Edge::ended:
      pushing_time_episodes += push.duration();
      break;
    case Episode::Edge::none:
      break;
  }
  if (pushing && dt > 0.0 && std::isfinite(out.push_force_n)) {
    const double f = std::max(0.0, out.push_force_n);
    w_sum += dt;
    const double delta = f - f_mean;
    f_mean += dt / w_sum * delta;
    f_m2 += dt * delta * (f - f_mean);
    f_max = std::max(f_max, f);
    f_hist[std::min<std::size_t>(kPushBins - 1, static_cast<std::size_t>(f))] += dt;
  }

  sight_obstacle(out);
  person_known = out.followed_person.tracking && is_finite(out.followed_person.position);
  person = person_known ? out.followed_person.position : Vec2{};
  if (person_known) person_tracked += dt;

  // --- takeovers ------------------------------------------------------------------------------
  const double rc = std::isfinite(out.compliance) ? std::clamp(out.compliance, 0.0, 1.0) : 0.0;
  compliance_time += rc * dt;
  pending_compliance = std::min(pending_compliance, rc);
  const bool safety = stage_of(out.status) == 2;
  const bool low =
      rc < config.takeover_compliance && dot(out.intent.linear(), out.obstacle_direction) > config.takeover_toward_mps;
  const Twist2 diff{out.command.vx - out.intent.vx, out.command.vy - out.intent.vy,
                    out.command.omega - out.intent.omega};
  // Only while the person asks for something: the robot slowing down after a push ends is not
  // taking over.
  const bool deviates =
      pushing && obstacle_shaped(out.active_constraint) &&
      (diff.speed() > config.takeover_deviation_mps || std::fabs(diff.omega) > config.takeover_deviation_radps);
  const bool taken = safety || low || deviates;
  if (taken) {
    const double changed = std::min(1.0, diff.speed() / std::max(out.intent.speed(), config.takeover_deviation_mps));
    const double share = safety ? 1.0 : std::max(low ? 1.0 - rc : 0.0, deviates ? changed : 0.0);
    pending_steering = std::max(pending_steering, share);
  }
  switch (takeover.update(taken, t0, t1)) {
    case Episode::Edge::started:
      ++takeovers;
      takeover_kept = takeover_n < takeover_buf.size();
      if (takeover_kept) {
        const TakeoverReason why = safety ? TakeoverReason::safety_status
                                   : low  ? TakeoverReason::low_compliance
                                          : TakeoverReason::deviation;
        takeover_buf[takeover_n++] = TakeoverEpisode{t0, 0.0, pose, rc, why, sighting};
      } else {
        ++dropped;
      }
      break;
    case Episode::Edge::ended:
      takeover_time += takeover.duration();
      if (takeover_kept) takeover_buf[takeover_n - 1].duration_s = takeover.duration();
      takeover_kept = false;
      break;
    case Episode::Edge::none:
      break;
  }
  if (taken && takeover_kept) {
    TakeoverEpisode& e = takeover_buf[takeover_n - 1];
    // The obstacle it steered round: where it was when the robot steered hardest.
    if (sighting.known && (rc < e.min_compliance || !e.obstacle.known)) e.obstacle = sighting;
    e.min_compliance = std::min(e.min_compliance, rc);
  }
  if (taken) min_takeover_rc = std::min(min_takeover_rc, rc);
  if (low) strong_steering_time += dt;

  // --- statuses -------------------------------------------------------------------------------
  record_status(out, t0, t1);

  // --- heat -----------------------------------------------------------------------------------
  auto heat = [&](double c) {
    if (!std::isfinite(c)) return;
    if (!knee_known || c > knee_max) {
      knee_known = true;
      knee_max = c;
      knee_t = t1;
    }
  };
  if (in.joints.received()) {
    // The leg joints carry the person's weight (docs/method.md finding 6): the hottest of them.
    heat(in.joints.value[JointId::knee_pitch].temperature);
    heat(in.joints.value[JointId::hip_pitch].temperature);
    heat(in.joints.value[JointId::hip_roll].temperature);
  }
  if (intent) {
    heat(intent->knee_temperature);
    switch (warning.update(intent->thermal != intent::ThermalState::normal, t0, t1)) {
      case Episode::Edge::started:
        ++warnings;
        break;
      case Episode::Edge::ended:
        warning_time += warning.duration();
        break;
      case Episode::Edge::none:
        break;
    }
    if (intent->ask_less_load) less_load_time += dt;
  }

  // --- clearance: only from cycles that measured it (not input or setup faults) --------------
  const int stage = stage_of(out.status);
  if (stage != 1 && stage != 6 && std::isfinite(out.clearance_m) && out.clearance_m >= 0.0 &&
      (!clearance_known || out.clearance_m < clearance_min)) {
    clearance_known = true;
    clearance_min = out.clearance_m;
    clearance_t = t1;
    clearance_pos = pose;
  }

  // --- path -----------------------------------------------------------------------------------
  if (have_pose) {
    if (path_n == 0) {
      add_path_point(t1, pose);
    } else {
      const PathPoint& last = path_buf[path_n - 1];
      if (norm(pose - last.position) >= spacing || t1 - last.t >= period) {
        add_path_point(t1, pose);
        if (sighting.known && sighting.clearance_m <= config.obstacle_near_m) add_obstacle_point(sighting.position);
      }
    }
  }
}

void SessionState::finish() noexcept {
  if (!started) return;
  const double end = t_last_rel;
  if (still) end_stop(end);
  still = true;
  has_moved = false;
  if (push.close()) pushing_time_episodes += push.duration();
  if (takeover.close()) {
    takeover_time += takeover.duration();
    if (takeover_kept) takeover_buf[takeover_n - 1].duration_s = takeover.duration();
    takeover_kept = false;
  }
  if (warning.close()) warning_time += warning.duration();
  if (have_pose && path_n > 0 && path_buf[path_n - 1].t < end) add_path_point(end, pose);
}

}  // namespace walkmate::session
