#include "walkmate/sim/sim_person.hpp"

#include <algorithm>
#include <cmath>

namespace walkmate::sim {

ProfileParams profile_params(UserProfile profile) {
  ProfileParams p;
  switch (profile) {
    case UserProfile::steady:
      break;
    case UserProfile::fatigue:
      p.fade = 0.5;
      p.stop_every_min = 35.0, p.stop_every_max = 60.0;
      p.stop_min = 5.0, p.stop_max = 10.0;
      p.heading_noise = 6.0 * kPi / 180.0;
      break;
    case UserProfile::tremor:
      p.speed = 0.25;
      p.tremor_amplitude = 0.30;
      p.stop_every_min = 12.0, p.stop_every_max = 25.0;
      p.stop_min = 1.0, p.stop_max = 3.0;
      p.heading_noise = 7.0 * kPi / 180.0;
      break;
    case UserProfile::hemiplegic:
      p.speed = 0.22;
      p.stiffness *= 0.6, p.damping *= 0.6, p.max_force *= 0.6;
      p.lateral_offset = 0.12;
      p.lateral_bias = 2.0;
      p.heading_noise = 8.0 * kPi / 180.0;
      break;
    case UserProfile::heavy_leaner:
      p.speed = 0.25;
      p.stiffness *= 2.5, p.damping *= 2.5, p.max_force *= 2.5;
      p.lean_load = 100.0;  // about 10 kg of the person's weight on the robot's back
      break;
    case UserProfile::crutch:
      p.speed = 0.20;
      p.stiffness = p.damping = p.max_force = 0.0;
      p.stop_every_min = 20.0, p.stop_every_max = 35.0;
      p.stop_min = 3.0, p.stop_max = 6.0;
      break;
  }
  return p;
}

Vec2 SimPerson::contact_offset(ContactPoint c) {
  // Standing at arm's reach from the shell: 0.3 m behind its back (x -0.25), or in front of its
  // front face (x 0.18) for front_shoulders.
  return c == ContactPoint::front_shoulders ? Vec2{0.48, 0.0} : Vec2{-0.55, 0.0};
}

SimPerson::SimPerson(const Scenario& s, std::optional<ReplayedTrack> track, std::uint64_t seed)
    : p_(profile_params(s.user.profile)),
      contact_(s.user.contact),
      follow_(s.mode == ControlMode::follow),
      track_(std::move(track)),
      goal_tolerance_(s.goal_tolerance),
      rng_(seed) {
  if (s.user.speed) p_.speed = *s.user.speed;
  p_.stiffness *= s.user.force_scale;
  p_.damping *= s.user.force_scale;
  p_.max_force *= s.user.force_scale;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  if (p_.tremor_amplitude > 0.0) {
    tremor_hz_ = p_.tremor_min_hz + (p_.tremor_max_hz - p_.tremor_min_hz) * u(rng_);
    tremor_phase_ = 2.0 * kPi * u(rng_);
  }
  if (p_.lateral_offset != 0.0 && u(rng_) < 0.5) {
    p_.lateral_offset = -p_.lateral_offset;  // which side is weak is drawn from the seed
    p_.lateral_bias = -p_.lateral_bias;
  }
  if (p_.stop_every_max > 0.0) next_stop_ = p_.stop_every_min + (p_.stop_every_max - p_.stop_every_min) * u(rng_);
  // The path the person walks.
  if (follow_) {
    if (track_ && !track_->empty()) {
      position_ = s.user.start ? *s.user.start : track_->positions().front();
      route_ = track_->positions();
    } else {
      position_ = s.user.start ? *s.user.start : s.start.transform({-1.0, 0.0});
      route_.push_back(position_);
      route_.insert(route_.end(), s.route.begin(), s.route.end());
    }
  } else {
    route_.push_back(s.start.position());
    route_.insert(route_.end(), s.route.begin(), s.route.end());
    want_ = s.start.position();
    position_ = s.start.transform(contact_offset(contact_));
  }
  state_.position = position_;
  state_.tremor_hz = tremor_hz_;
}

double SimPerson::activity(double t) const noexcept {
  return 1.0 - p_.fade * std::min(1.0, t / p_.fade_time);
}

bool SimPerson::stop_episode(double t, double dt) {
  (void)dt;
  if (p_.stop_every_max <= 0.0) return false;
  if (t < stop_until_) return true;
  if (t >= next_stop_) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    stop_until_ = t + p_.stop_min + (p_.stop_max - p_.stop_min) * u(rng_);
    next_stop_ = stop_until_ + p_.stop_every_min + (p_.stop_every_max - p_.stop_every_min) * u(rng_);
    return true;
  }
  return false;
}

Vec2 SimPerson::route_direction(Vec2 from, double lookahead) {
  if (route_.size() < 2) return {};
  // Advance along the polyline while the point has passed the current segment's end, or has
  // come round a corner: within kCornerRadius of it, as the planner counts a route point
  // reached (PlanningConfig::route_reached_radius). A person steering a walker round a corridor
  // corner starts the turn before the corner; with a 0.25 m radius the simulated walker pulled
  // the base back to the corner point after the base had begun the turn.
  constexpr double kCornerRadius = 0.5;
  while (route_.size() >= 2 && segment_ + 2 < route_.size()) {
    const Vec2 a = route_[segment_], b = route_[segment_ + 1];
    const Vec2 ab = b - a;
    const double l2 = squared_norm(ab);
    const double s = l2 > 0.0 ? dot(from - a, ab) / l2 : 1.0;
    if (s < 1.0 && norm(from - b) > kCornerRadius) break;
    ++segment_;
  }
  if (route_.size() < 2) return {};
  const Vec2 a = route_[segment_], b = route_[segment_ + 1];
  const Vec2 ab = b - a;
  const double len = norm(ab);
  const double l2 = len * len;
  const double s = l2 > 0.0 ? std::clamp(dot(from - a, ab) / l2, 0.0, 1.0) : 1.0;
  // A carrot lookahead metres further along the route, spilling onto the next segment.
  double along = s * len + lookahead;
  Vec2 carrot;
  if (along <= len || segment_ + 2 >= route_.size()) {
    carrot = a + ab * (len > 0.0 ? std::min(along, len) / len : 1.0);
  } else {
    along -= len;
    const Vec2 c = route_[segment_ + 2];
    const double len2 = norm(c - b);
    carrot = b + (c - b) * (len2 > 0.0 ? std::min(along, len2) / len2 : 1.0);
  }
  return carrot - from;
}

void SimPerson::update_assisted(double t, double dt, const Pose2& robot, Vec2 robot_velocity_map, double speed,
                                bool stopped) {
  (void)t;
  const Vec2 x = robot.position();
  const Vec2 to_goal = goal() - x;
  Vec2 v_want{};
  if (!stopped && norm(to_goal) > 0.1 * goal_tolerance_) {
    const Vec2 dir = rotate(normalized(route_direction(x, 0.6)), heading_noise_);
    // Slow down over the last metre so the person stops at the goal instead of overshooting.
    v_want = dir * std::min(speed, 0.1 + 0.5 * norm(to_goal));
  }
  // The hands: x_want advances with the wanted velocity but stays within the leash of the robot.
  want_ += v_want * dt;
  Vec2 gap = want_ - x;
  if (norm(gap) > p_.leash) {
    gap = normalized(gap) * p_.leash;
    want_ = x + gap;
  }
  if (stopped) {
    // Resting or frozen: the person no longer pushes on; the hands relax toward the robot.
    want_ = x + gap * std::exp(-dt / 0.3);
    gap = want_ - x;
  }
  Vec2 f = gap * p_.stiffness + (v_want - robot_velocity_map) * p_.damping;
  const double act = activity(t);
  f *= act;
  const double fmax = p_.max_force * act;
  if (norm(f) > fmax) f = normalized(f) * fmax;
  if (tremor_hz_ > 0.0) f *= 1.0 + p_.tremor_amplitude * std::sin(2.0 * kPi * tremor_hz_ * t + tremor_phase_);
  Vec2 f_base = rotate(f, -robot.yaw);
  const bool pushing = norm(f_base) > 1e-6;
  if (pushing || !stopped) f_base.y += p_.lateral_bias * act;
  state_.in_contact = true;
  state_.push.contact = contact_;
  state_.push.force = f_base;
  state_.push.lean_load = p_.lean_load;
  state_.push.lateral_offset = p_.lateral_offset;
  state_.wanted_velocity = v_want;
  state_.position = robot.transform(contact_offset(contact_));
  state_.finished = norm(to_goal) <= goal_tolerance_;
}

void SimPerson::update_follow(double t, double dt, const Polygon& footprint_map, double speed, bool stopped) {
  // (stopped: the profile's rest; a replayed track has its own.)
  (void)t;
  state_.in_contact = false;
  state_.push = {};
  Vec2 next = position_;
  bool done = false;
  if (track_ && !track_->empty()) {
    const double tt = track_time_ + dt;
    next = track_->position_at(tt);
    done = tt >= track_->end_time();
    // The recorded walk keeps its own pace and stops; only the robot in the way holds it up.
    if (point_polygon_distance(footprint_map, next) > 0.25 + 0.02) {
      track_time_ = tt;
    } else {
      next = position_;  // waiting: the recorded walk pauses
    }
  } else {
    const Vec2 to_goal = goal() - position_;
    done = norm(to_goal) <= 0.05;
    if (!stopped && !done) {
      const Vec2 dir = rotate(normalized(route_direction(position_, 0.5)), heading_noise_);
      next = position_ + dir * std::min(speed, norm(to_goal) / dt) * dt;
      if (point_polygon_distance(footprint_map, next) <= 0.25 + 0.02) next = position_;  // the robot is in the way
    }
  }
  if (track_ && !track_->empty()) stopped = false;
  state_.wanted_velocity = stopped ? Vec2{} : (next - position_) / dt;
  state_.stopped = stopped || next == position_;
  position_ = next;
  state_.position = position_;
  state_.finished = done;
}

const PersonState& SimPerson::update(double t, double dt, const Pose2& robot, Vec2 robot_velocity_map,
                                     const Polygon& footprint_map) {
  // Heading wander: an Ornstein-Uhlenbeck process with a 2 s time constant.
  const double tau = 2.0;
  heading_noise_ += -heading_noise_ / tau * dt + p_.heading_noise * std::sqrt(2.0 * dt / tau) * normal_(rng_);
  const bool stopped = stop_episode(t, dt);
  const double speed = p_.speed * activity(t);
  state_.stopped = stopped;
  if (follow_) {
    update_follow(t, dt, footprint_map, speed, stopped);
  } else {
    update_assisted(t, dt, robot, robot_velocity_map, speed, stopped);
  }
  return state_;
}

}  // namespace walkmate::sim
