#include "walkmate/follow/follower.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "walkmate/core/error.hpp"
#include "follow/follow_fields.hpp"

namespace walkmate {

std::string check(const FollowerConfig& c) { return schema::check_fields(c, "follow"); }

void Follower::configure(const SensorLayout& layout, const FollowerConfig& config, const MotionLimits& limits) {
  configured_ = false;
  if (const std::string e = check(config); !e.empty()) throw InputError("<config>", "follow", "", e);
  detector_.configure(layout, config.detector);
  tracker_.configure(config.tracker);
  target_.configure(config.target);
  law_.configure(config.follow, limits);
  guard_.configure(ProxemicGuardSettings{config.follow.proxemic_min_m, config.follow.proxemic_margin_m,
                                         config.follow.proxemic_horizon_s, limits.max_speed});
  config_ = config;
  laser_count_ = static_cast<int>(layout.lasers.size());
  used_stamp_.fill(-1e300);
  used_person_stamp_ = -1e300;
  last_now_ = -1e300;
  looking_behind_ = false;
  candidates_.clear();
  dropped_mapped_ = 0;
  configured_ = true;
}

void Follower::set_geometry(const Footprint& footprint, std::shared_ptr<const DistanceField> prior) {
  law_.set_geometry(footprint, prior);
  prior_ = std::move(prior);
}

void Follower::drop_mapped_candidates() noexcept {
  if (!prior_ || prior_->empty() || config_.map_gap_m <= 0.0) return;
  int kept = 0;
  for (int i = 0; i < candidates_.count; ++i) {
    const PersonCandidate& c = candidates_[i];
    if (prior_->distance(c.position) < config_.map_gap_m) {
      ++dropped_mapped_;
      continue;
    }
    candidates_.items[static_cast<std::size_t>(kept++)] = c;
  }
  candidates_.count = kept;
}

bool Follower::designate(int track_id, double now) noexcept { return target_.designate(tracker_, track_id, now); }

int Follower::designate_nearest_behind(const Pose2& map_T_base, double now) noexcept {
  return target_.designate_nearest_behind(tracker_, map_T_base, now);
}

void Follower::look_behind(const Pose2& map_T_base) noexcept {
  if (!is_finite(map_T_base)) return;
  behind_of_ = map_T_base;
  looking_behind_ = true;
  target_.release();
}

namespace {
PersonCandidate external_candidate(const PersonObservation& o) {
  PersonCandidate z;
  z.position = o.position;
  z.kind = CandidateKind::external;
  z.confidence = o.confidence;
  return z;
}
}  // namespace

int Follower::designate_observed(const Stamped<PersonObservation>& person) noexcept {
  if (!configured_ || !person.received() || !is_finite(person.value.position)) return 0;
  const int id = tracker_.add_confirmed(person.stamp, external_candidate(person.value));
  if (id != 0) target_.designate(tracker_, id, person.stamp);
  used_person_stamp_ = person.stamp;
  return id;
}

void Follower::use_external(double now, const Stamped<PersonObservation>& person) noexcept {
  if (!person.fresh(now, config_.person_timeout_s) || !(person.stamp > used_person_stamp_)) return;
  if (!is_finite(person.value.position) || !(person.value.confidence > 0.0)) return;
  used_person_stamp_ = person.stamp;
  const PersonCandidate z = external_candidate(person.value);
  // The external tracker reports the followed person, but it too can be wrong: it only counts
  // where it agrees with our own estimate (the track's gate, or the re-acquisition gate).
  if (target_.state() == TargetState::tracking) {
    tracker_.update_track(target_.track_id(), person.stamp, z);
  } else if (target_.state() == TargetState::lost && target_.in_reacquire_gate(z.position, now)) {
    const int id = tracker_.add_confirmed(person.stamp, z);
    if (id != 0) target_.rebind(id);
  }
}

bool Follower::passer_by_near(double now, const Pose2& map_T_base) const noexcept {
  const FollowConfig& f = config_.follow;
  for (int i = 0; i < tracker_.count(); ++i) {
    const PersonTrack& t = tracker_.track(i);
    if (t.id == target_.track_id() || now - t.last_update_s > config_.passer_by_coast_s) continue;
    const double gap = law_.footprint_distance(map_T_base, t.position_at(now)) - f.proxemic_min_m - f.proxemic_margin_m;
    if (could_meet_within_horizon(gap, norm(t.velocity), guard_.settings())) return true;
  }
  return false;
}

ProxemicVerdict Follower::guard_people(double now, const Pose2& map_T_base, const Twist2& now_velocity, const KeepOff& wall,
                                       Twist2& command) const noexcept {
  if (!configured_ || !is_finite(map_T_base) || !is_finite(command) || !is_finite(now_velocity)) return ProxemicVerdict::clear;
  std::array<GuardedPerson, ProxemicGuard::kMaxPeople> people{};
  int n = 0;
  const Vec2 base = map_T_base.position();
  for (int i = 0; i < tracker_.count() && n < ProxemicGuard::kMaxPeople; ++i) {
    const PersonTrack& t = tracker_.track(i);
    if (!t.confirmed() || now - t.last_update_s > config_.passer_by_coast_s) continue;
    const Vec2 q = t.position_at(now);
    const double reach = norm(q - base) - law_.footprint_distance(map_T_base, q);
    // The followed person is kept at the band's inner edge; passers-by at the proxemic minimum,
    // and only those who walk at the robot briskly (see FollowConfig::passer_by_yield_speed_mps).
    const FollowConfig& f = config_.follow;
    people[static_cast<std::size_t>(n++)] = t.id == target_.track_id()
                                                ? GuardedPerson{q, t.velocity, reach, f.band_min_m, 0.0}
                                                : GuardedPerson{q, t.velocity, reach, f.proxemic_min_m, f.passer_by_yield_speed_mps};
  }
  Vec2 guarded;
  const ProxemicVerdict v = guard_.guard(base, map_T_base.rotate_vector(now_velocity.linear()),
                                         map_T_base.rotate_vector(command.linear()), people.data(), n,
                                         KeepOff{map_T_base.rotate_vector(wall.toward), wall.allowed_mps}, guarded);
  const Vec2 vb = rotate(guarded, -map_T_base.yaw);
  command = Twist2{vb.x, vb.y, command.omega};
  return v;
}

Status Follower::step(double now, const Pose2& map_T_base, const SensorFrame& sensors, const Stamped<PersonObservation>& person,
                      Twist2& u_h) noexcept {
  u_h = Twist2{};
  if (!configured_) return Status::not_configured;
  if (!std::isfinite(now) || now < last_now_) return Status::input_invalid_time;
  if (!is_finite(map_T_base)) return Status::input_invalid_odometry;
  last_now_ = now;
  // Lasers whose frame is new since the last step (they run at 6.66 Hz, the step at 50 Hz).
  std::array<ScanView, kMaxLasers> views{};
  double stamp = -1e300;
  bool any = false;
  for (int i = 0; i < laser_count_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Stamped<LaserFrame>& l = sensors.lasers[k];
    if (!l.fresh(now, config_.laser_timeout_s) || !(l.stamp > used_stamp_[k])) continue;
    views[k] = ScanView{l.value.ranges.data(), l.value.beam_count};
    stamp = std::max(stamp, l.stamp);
    any = true;
  }
  if (any) {
    // The robot pose of this step stands in for the pose at the scan (a laser period at walking
    // speed is about 5 cm; localisation does not offer poses in the past).
    // Tell the detector where tracked people should be, so that it does not pair the legs of
    // two people walking side by side, nor see two people brushing past as one. (Tentative
    // tracks are left out: as hints they made swaps more frequent, 4 against 2 in 160 runs.)
    std::array<Vec2, kMaxPersonTracks> hints{};
    int hint_count = 0;
    for (int i = 0; i < tracker_.count(); ++i) {
      const PersonTrack& t = tracker_.track(i);
      if (t.confirmed()) hints[static_cast<std::size_t>(hint_count++)] = t.position_at(stamp);
    }
    detector_.set_hints(hints.data(), hint_count);
    const Status s = detector_.detect(map_T_base, views.data(), laser_count_, candidates_);
    if (!is_ok(s)) return s;
    drop_mapped_candidates();
    for (int i = 0; i < laser_count_; ++i) {
      const auto k = static_cast<std::size_t>(i);
      if (views[k].count > 0) used_stamp_[k] = sensors.lasers[k].stamp;
    }
    tracker_.set_steady_track(target_.state() == TargetState::none ? 0 : target_.track_id());
    const Status t = tracker_.update(std::max(stamp, tracker_.last_time()), candidates_);
    if (!is_ok(t)) return t;
  }
  use_external(now, person);
  if (looking_behind_) {
    if (target_.designate_nearest_behind(tracker_, behind_of_, now) == 0 && target_.state() == TargetState::none) {
      // Turn in place to bring the space behind into a side laser: to the right (clockwise)
      // when the crutch is in the right hand, so the person ends up on the robot's right.
      const FollowConfig& f = config_.follow;
      const double side = f.crutch_side == CrutchSide::right ? -1.0 : 1.0;
      const double err = wrap_angle(behind_of_.yaw + side * config_.look_behind_turn_rad - map_T_base.yaw);
      u_h = Twist2{0.0, 0.0, std::clamp(f.yaw_gain * err, -law_.limits().max_omega, law_.limits().max_omega)};
      return Status::searching_person;
    }
    // Found (or designated meanwhile): they face the way the robot faced when asked.
    looking_behind_ = false;
    law_.reset(behind_of_);
  }
  target_.update(tracker_, now);
  law_.set_passers_by_near(passer_by_near(now, map_T_base));
  return law_.compute(now, map_T_base, target_, u_h);
}

}  // namespace walkmate
