#include "walkmate/follow/followed_person.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "walkmate/core/error.hpp"
#include "follow/follow_fields.hpp"

namespace walkmate {

const char* to_string(TargetState s) noexcept {
  switch (s) {
    case TargetState::none: return "none";
    case TargetState::tracking: return "tracking";
    case TargetState::lost: return "lost";
  }
  return "unknown";
}

std::string check(const FollowedPersonConfig& c) { return schema::check_fields(c, "follow.target"); }

void FollowedPerson::configure(const FollowedPersonConfig& config) {
  if (const std::string e = check(config); !e.empty()) throw InputError("<config>", "follow.target", "", e);
  config_ = config;
  release();
  reacquisitions_ = 0;
}

void FollowedPerson::take(const PersonTrack& t, double now) noexcept {
  estimate_.position = t.position_at(now);
  estimate_.velocity = t.velocity;
  estimate_.time_s = t.last_update_s;
}

bool FollowedPerson::designate(const PersonTracker& tracker, int track_id, double now) noexcept {
  const PersonTrack* t = tracker.find(track_id);
  if (t == nullptr) return false;
  id_ = track_id;
  state_ = TargetState::tracking;
  take(*t, now);
  return true;
}

int FollowedPerson::designate_nearest_behind(const PersonTracker& tracker, const Pose2& map_T_base, double now) noexcept {
  int best = 0;
  double best_d = config_.designate_max_distance_m;
  for (int i = 0; i < tracker.count(); ++i) {
    const PersonTrack& t = tracker.track(i);
    if (!t.confirmed()) continue;
    const Vec2 p = map_T_base.inverse_transform(t.position_at(now));
    const double d = norm(p);
    if (p.x < 0.0 && d <= best_d) { best_d = d; best = t.id; }
  }
  if (best != 0) designate(tracker, best, now);
  return best;
}

Vec2 FollowedPerson::predicted_position(double now) const noexcept {
  const double dt = std::clamp(now - estimate_.time_s, 0.0, config_.predict_horizon_s);
  return estimate_.position + estimate_.velocity * dt;
}

bool FollowedPerson::in_reacquire_gate(Vec2 p, double now) const noexcept {
  if (state_ != TargetState::lost) return false;
  // (An external tracker's observation may still use the gate when ambiguous_: it tells people
  // apart by appearance, which is what the lasers cannot.)
  const double dt = now - estimate_.time_s;
  if (dt > config_.reacquire_timeout_s + config_.lost_after_s) return false;
  const double r = std::min(config_.reacquire_radius_m + config_.reacquire_growth_mps * std::max(0.0, dt),
                            config_.reacquire_radius_max_m);
  return norm(p - predicted_position(now)) <= r;
}

void FollowedPerson::rebind(int track_id) noexcept {
  id_ = track_id;
  state_ = TargetState::tracking;
  ++reacquisitions_;
}

TargetState FollowedPerson::update(const PersonTracker& tracker, double now) noexcept {
  if (state_ == TargetState::none) return state_;
  const PersonTrack* t = tracker.find(id_);
  const bool fresh = t != nullptr && now - t->last_update_s <= config_.lost_after_s;
  if (state_ == TargetState::tracking) {
    if (fresh) {
      take(*t, now);
      return state_;
    }
    // Lost: keep the estimate as of the last measurement (no extrapolation of a coasting track).
    state_ = TargetState::lost;
    lost_since_ = now;
    if (t != nullptr) {
      estimate_.position = t->position_at(t->last_update_s);
      estimate_.velocity = t->velocity;
      estimate_.time_s = t->last_update_s;
    }
    ambiguous_ = false;
    for (int i = 0; i < tracker.count() && !ambiguous_; ++i) {
      const PersonTrack& o = tracker.track(i);
      ambiguous_ = o.id != id_ && o.confirmed() && norm(o.position_at(estimate_.time_s) - estimate_.position) < config_.ambiguity_radius_m;
    }
    return state_;
  }
  // Lost. The same track measured again: its own gate re-found it, the identity is kept.
  if (fresh && t->last_update_s > estimate_.time_s) {
    state_ = TargetState::tracking;
    ++reacquisitions_;
    take(*t, now);
    return state_;
  }
  if (now - lost_since_ > config_.reacquire_timeout_s) {
    release();
    return state_;
  }
  if (ambiguous_) return state_;
  // A new track (born after the target's last measurement, so not a stranger we were already
  // watching), confirmed, alone in the gate. Two candidates: ambiguous, keep waiting.
  int found = 0, candidates = 0;
  for (int i = 0; i < tracker.count(); ++i) {
    const PersonTrack& c = tracker.track(i);
    if (c.id == id_ || !c.confirmed() || c.born_s <= estimate_.time_s) continue;
    if (now - c.last_update_s > config_.lost_after_s) continue;
    if (!in_reacquire_gate(c.position_at(now), now)) continue;
    found = c.id;
    ++candidates;
  }
  if (candidates == 1) {
    rebind(found);
    take(*tracker.find(found), now);
  }
  return state_;
}

}  // namespace walkmate
