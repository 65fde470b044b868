#include "controller/intent_source.hpp"

namespace walkmate {

IntentReading PushSource::read(const StepInput& in, const Pose2& /*map_T_base*/, bool /*pose_ok*/,
                               const Twist2& /*last_command*/) noexcept {
  record_ = estimator_.update(in.now, in.joints.value, in.sensors.contacts.value);
  const intent::IntentOutput& io = record_;
  IntentReading r;
  r.u_h = io.u_h;
  r.walk = io.pushed_velocity;
  r.latch_reset_asked = io.latch_reset_asked;
  r.push_force_n = io.push_magnitude;
  r.push_force = io.push_force;
  r.confidence = io.confidence;
  if (!is_ok(io.status)) {
    r.status = io.status;
  } else if (io.locked) {
    r.status = Status::locked;
  } else if (!io.pushing && mode_ == ControlMode::assisted) {
    r.status = Status::idle;  // the assisted loop: no command below the push threshold K
  }
  r.wants_motion = r.status == Status::ok;
  return r;
}

bool PushSource::suggestion(const Corridor& corridor, const CorridorProjection* pr, const Pose2& map_T_base,
                            const IntentReading& reading, Twist2& u_c) const noexcept {
  u_c = pr != nullptr ? suggest(corridor, *pr, map_T_base, norm(reading.walk)) : Twist2{};
  return leads_along(u_c, Twist2{reading.walk.x, reading.walk.y, 0.0});
}

// Follow mode walks among people the tracker knows, also where the lasers do not see them
// (Pepper's blind rear wedge and the gaps between its three lasers, where a passer-by sliding
// round the base was touched): a tracked passer-by's predicted body, while its track is fresh,
// is the nearest obstacle when it is nearer than what the lasers show.
void FollowSource::nearest_obstacle(double now, const Pose2& map_T_base, double& d, Vec2& n_base) const noexcept {
  const PersonTracker& people = follower_.tracker();
  const int target_id = follower_.target().track_id();
  for (int i = 0; i < people.count(); ++i) {
    const PersonTrack& t = people.track(i);
    if (!t.confirmed() || t.id == target_id || now - t.last_update_s > config_.passer_by_coast_s) continue;
    const Vec2 q = t.position_at(now);
    const double dist = follower_.law().footprint_distance(map_T_base, q) - config_.passer_by_radius_m;
    if (dist < d && norm(q - map_T_base.position()) > 1e-6) {
      d = dist;
      n_base = rotate(normalized(q - map_T_base.position()), -map_T_base.yaw);
    }
  }
}

IntentReading FollowSource::read(const StepInput& in, const Pose2& map_T_base, bool pose_ok,
                                 const Twist2& last_command) noexcept {
  // The therapist designates the person at the start through an external observation (a camera
  // tracker or the console): the robot never picks someone on its own.
  if (follower_.target().state() == TargetState::none && in.person.fresh(in.now, config_.person_timeout_s) &&
      !follower_.looking_behind()) {
    // Nobody tracked where the therapist points: the person stands in Pepper's rear blind wedge
    // (131-229 deg). Turn so that a side laser sees behind, then take the person there.
    if (follower_.designate_observed(in.person) == 0) follower_.look_behind(map_T_base);
  }
  if (pose_ok) follower_.set_travel(map_T_base.rotate_vector(last_command.linear()));
  IntentReading r;
  r.status = follower_.step(in.now, map_T_base, in.sensors, in.person, r.u_h);
  const FollowedPerson& target = follower_.target();
  r.followed = {target.track_id(), target.state() == TargetState::tracking, target.predicted_position(in.now)};
  r.walk = r.u_h.linear();
  // Waiting and searching are normal follow states with their own motion (slowing down, turning
  // to look, looking behind at the start): only a fault holds the base still.
  r.wants_motion = is_ok(r.status);
  // A corridor to the follow law's place beside the person, while there is one (tracking).
  r.wants_corridor = target.state() == TargetState::tracking && is_ok(r.status);
  const FollowDiagnostics& fd = follower_.law().diagnostics();
  r.has_goal = true;
  r.goal = Pose2{fd.place.x, fd.place.y, fd.heading_rad};
  return r;
}

// The follow law already heads for its place at the person's pace; the corridor (planned to
// that place, round live obstacles and walls) only steers when the straight way there is
// blocked, i.e. when the path is a detour (longer than the straight line by kDetourM): then it
// leads along its carrot at the law's pace, with the law's turn (which keeps the person in a
// side laser). Otherwise the corridor's carrot, a point on the straight line to where the place
// was, would only lag the moving place. The detour keeps the law's distance to the person (only
// a component toward them is removed, so going round them stays).
bool FollowSource::suggestion(const Corridor& corridor, const CorridorProjection* pr, const Pose2& map_T_base,
                              const IntentReading& reading, Twist2& u_c) const noexcept {
  constexpr double kDetourM = 0.15;
  const Twist2& u_h = reading.u_h;
  const double pace = follower_.law().diagnostics().pace_mps;
  Twist2 along = u_h;
  if (pace > 1e-6 && pr != nullptr &&
      corridor.length - pr->s > norm(corridor.goal.position() - map_T_base.position()) + kDetourM) {
    const Vec2 to_carrot = rotate(carrot(corridor, *pr).position() - map_T_base.position(), -map_T_base.yaw);
    if (norm(to_carrot) > 1e-6) {
      const Vec2 dir = normalized(to_carrot);
      along = Twist2{dir.x * pace, dir.y * pace, u_h.omega};
    }
  }
  u_c = follower_.keep_off_person(map_T_base, along);
  return true;
}

bool FollowSource::keep_off(const Pose2& map_T_base, Vec2& toward, double& allowed) const noexcept {
  return follower_.proxemic_limit(map_T_base, toward, allowed);
}

}  // namespace walkmate
