#include "walkmate/follow/follow_target.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "walkmate/core/error.hpp"
#include "core/braking.hpp"
#include "follow/follow_fields.hpp"

namespace walkmate {

namespace {

// How far to turn off the person-centred yaw so that the base's travel (`travel`: its angle
// off the nose at that yaw) is seen: within travel_view of the nose if the slack allows,
// else within travel_view of the person's side laser (the laser's centre is `side_centre` off
// the nose) if that fits, else as near the front view as the slack allows. Scaled by the
// speed ramp.
double travel_turn(const FollowConfig& c, double travel, double side_centre, double speed) noexcept {
  const auto least_turn = [&c](double off) {  // off: the travel's angle off a laser's centre
    return std::clamp(std::clamp(0.0, off - c.travel_view_rad, off + c.travel_view_rad), -c.person_bearing_slack_rad,
                      c.person_bearing_slack_rad);
  };
  double turn = least_turn(travel);
  if (std::fabs(travel - turn) > c.travel_view_rad + 1e-9) {
    // Too close to the person's bearing for the front and the side laser to see one each
    // (the base closing in on the person's path): keep the travel in the person's side laser.
    const double off_side = wrap_angle(travel - side_centre);
    const double turn_side = least_turn(off_side);
    if (std::fabs(off_side - turn_side) <= c.travel_view_rad + 1e-9) turn = turn_side;
  }
  const double ramp = (speed - c.travel_view_min_speed_mps) / (c.travel_view_full_speed_mps - c.travel_view_min_speed_mps);
  return turn * std::clamp(ramp, 0.0, 1.0);
}

Vec2 clamp_norm(Vec2 v, double max) {
  const double n = norm(v);
  return n > max ? v * (max / n) : v;
}
}  // namespace

std::string check(const FollowConfig& c) { return schema::check_fields(c, "follow"); }

const char* to_string(FollowPlace p) noexcept {
  switch (p) {
    case FollowPlace::beside: return "beside";
    case FollowPlace::narrowed: return "narrowed";
    case FollowPlace::leading: return "leading";
    case FollowPlace::held: return "held";
  }
  return "unknown";
}

void FollowTarget::set_geometry(const Footprint& footprint, std::shared_ptr<const DistanceField> prior) {
  footprint_ = footprint;
  prior_ = std::move(prior);
}

double FollowTarget::footprint_distance(const Pose2& map_T_base, Vec2 p) const noexcept {
  return footprint_.distance(rotate(p - map_T_base.position(), -map_T_base.yaw));
}

bool FollowTarget::place_usable(Vec2 person, Vec2 place) const noexcept {
  if (!prior_ || prior_->empty()) return true;
  if (prior_->distance(place) < config_.place_clearance_m) return false;
  // In sight of the person: no wall between them (a place round a corner, or through a wall,
  // would lead the robot away from the person).
  const double length = norm(place - person);
  const int samples = static_cast<int>(std::ceil(length / 0.1));
  for (int i = 1; i < samples; ++i) {
    if (prior_->distance(person + (place - person) * (static_cast<double>(i) / samples)) < 0.1) return false;
  }
  return true;
}

Vec2 FollowTarget::choose_place(Vec2 person, double side) noexcept {
  // The configured place first, then narrower ones at the same distance from the person, then
  // straight ahead of them: the first usable one (an allocation-free handful of field lookups).
  const FollowConfig& c = config_;
  const double reach = std::hypot(c.ahead_m, c.lateral_m);
  constexpr int kSteps = 4;
  auto take = [&](Vec2 place, FollowPlace kind) {
    diag_.place_kind = kind;
    held_place_ = place;
    have_place_ = true;
    return place;
  };
  for (int k = 0; k <= kSteps; ++k) {
    const double lateral = c.lateral_m + (c.min_lateral_m - c.lateral_m) * k / kSteps;
    const double ahead = std::sqrt(std::max(0.0, reach * reach - lateral * lateral));
    const Vec2 place = person + rotate(Vec2{ahead, side * lateral}, heading_);
    if (place_usable(person, place)) return take(place, k == 0 ? FollowPlace::beside : FollowPlace::narrowed);
  }
  const Vec2 leading = person + rotate(Vec2{reach, 0.0}, heading_);
  if (place_usable(person, leading)) return take(leading, FollowPlace::leading);
  diag_.place_kind = FollowPlace::held;
  return have_place_ ? held_place_ : person + rotate(Vec2{c.ahead_m, side * c.lateral_m}, heading_);
}

void FollowTarget::configure(const FollowConfig& config, const MotionLimits& limits) {
  if (const std::string e = check(config); !e.empty()) throw InputError("<config>", "follow", "", e);
  if (const std::string e = check(limits); !e.empty()) throw InputError("<config>", "limits", "", e);
  config_ = config;
  limits_ = limits;
  reset(Pose2{});
}

void FollowTarget::reset(const Pose2& map_T_base) noexcept {
  // Until the person walks, assume they face the way the robot does (they stand behind it).
  heading_ = map_T_base.yaw;
  heading_known_ = false;
  walking_ = false;
  last_ = Twist2{};
  have_time_ = false;
  have_place_ = false;
  have_travel_ = false;
  diag_ = FollowDiagnostics{};
}

double FollowTarget::yaw_rate_toward(double yaw_error) const noexcept {
  return std::clamp(config_.yaw_gain * wrap_angle(yaw_error), -limits_.max_omega, limits_.max_omega);
}

Status FollowTarget::compute(double now, const Pose2& map_T_base, const FollowedPerson& target, Twist2& u_h) noexcept {
  u_h = Twist2{};
  if (!std::isfinite(now) || (have_time_ && now < last_time_)) return Status::input_invalid_time;
  if (!is_finite(map_T_base)) return Status::input_invalid_odometry;
  const double dt = have_time_ ? now - last_time_ : 0.0;
  last_time_ = now;
  have_time_ = true;
  Status status = Status::ok;
  switch (target.state()) {
    case TargetState::tracking:
      u_h = follow(map_T_base, target.estimate(), status);
      break;
    case TargetState::lost:
      // Look where the person should be by now (their last pace, for a short horizon), which
      // is also where the re-acquisition gate is: the last estimate lags a walking person.
      u_h = search(dt, map_T_base, target.predicted_position(now), true);
      status = Status::searching_person;
      break;
    case TargetState::none:
      u_h = search(dt, map_T_base, Vec2{}, false);
      status = Status::searching_person;
      break;
  }
  last_ = u_h;
  return status;
}

double FollowTarget::allowed_toward(double d) const noexcept {
  // Toward the person (d: footprint to their centre) no faster than the base can brake from
  // before the edge, none inside it. Alone with the person the edge is the band's: a walk that
  // ends while the base catches up on its place ahead, slid toward the person off a wall,
  // would otherwise end with it cut in beside them. With passers-by near, the blend needs the
  // room down to the proxemic minimum to slide aside for them.
  const double edge = passers_by_near_ ? config_.proxemic_min_m : config_.band_min_m;
  return std::min(limits_.max_speed, speed_for_room_mps(std::max(0.0, d - edge), 0.0, limits_.max_accel));
}

bool FollowTarget::proxemic_limit(const Pose2& map_T_base, const FollowedPerson& target, Vec2& toward_map, double& allowed) const noexcept {
  if (target.state() == TargetState::none) return false;
  const Vec2 to_person = target.estimate().position - map_T_base.position();
  if (!(norm(to_person) > 1e-9)) return false;
  toward_map = normalized(to_person);
  allowed = allowed_toward(footprint_distance(map_T_base, target.estimate().position));
  return true;
}

Vec2 FollowTarget::keep_off(Vec2 v, Vec2 to_person, double d) const noexcept {
  if (!(norm(to_person) > 1e-9)) return v;
  const Vec2 n = normalized(to_person);
  const double allowed = allowed_toward(d);
  const double toward = dot(v, n);
  return toward > allowed ? v - n * (toward - allowed) : v;
}

Vec2 FollowTarget::proxemics(const Pose2& map_T_base, Vec2 v, const FollowedPerson& target) const noexcept {
  if (target.state() == TargetState::none) return v;
  const Vec2 p = target.estimate().position;
  return keep_off(v, p - map_T_base.position(), footprint_distance(map_T_base, p));
}

Twist2 FollowTarget::follow(const Pose2& map_T_base, const TargetEstimate& person, Status& status) noexcept {
  const FollowConfig& c = config_;
  const Vec2 p = person.position, r = map_T_base.position();
  const double speed = norm(person.velocity);
  if (!heading_known_) {
    heading_ = map_T_base.yaw;
    heading_known_ = true;
  }
  walking_ = walking_ ? speed > c.stop_speed_mps : speed > c.walk_speed_mps;
  if (walking_) heading_ = std::atan2(person.velocity.y, person.velocity.x);
  const Vec2 h{std::cos(heading_), std::sin(heading_)};
  // The free side: left of the walking direction when the crutch is in the right hand.
  const double side = c.crutch_side == CrutchSide::right ? 1.0 : -1.0;
  const Vec2 place = choose_place(p, side);
  const Vec2 to_person = p - r;
  const double d = footprint_distance(map_T_base, p);
  const bool in_band = d >= c.band_min_m && d <= c.band_max_m;

  Vec2 v;
  if (walking_) {
    // Feed-forward of the person's pace plus a pull to the place.
    v = person.velocity + (place - r) * c.position_gain;
    // Never walk back toward a person who lags: wait for them instead.
    const double along = dot(v, h);
    if (along < 0.0) v -= h * along;
    const bool ahead_of_person = dot(r - p, h) > 0.0;
    status = (d > c.band_max_m && ahead_of_person) ? Status::waiting_for_person : Status::ok;
  } else {
    // The person stands: hold still (a still robot steadies the person) while inside the band;
    // only re-place when outside it.
    status = Status::waiting_for_person;
    v = in_band ? Vec2{} : (place - r) * c.position_gain;
  }
  v = clamp_norm(v, limits_.max_speed);
  diag_.pace_mps = norm(v);
  v = keep_off(v, to_person, d);  // proxemics()
  // Keep the person at the side laser's bearing (on the person's side of the robot) and, while
  // moving, the direction of travel in the front view: the yaw nearest the person's bearing
  // that puts the travel within travel_view of the nose, or as near it as the slack allows.
  double omega = 0.0;
  if (norm(to_person) > 1e-6) {
    const double bearing = std::atan2(to_person.y, to_person.x);
    const double yaw_person = bearing + side * c.person_bearing_rad;
    const Vec2 moving = have_travel_ ? travel_ : v;
    const double moving_speed = norm(moving);
    const double turn = moving_speed > 1e-6 ? travel_turn(c, wrap_angle(std::atan2(moving.y, moving.x) - yaw_person),
                                                          -side * c.person_bearing_rad, moving_speed)
                                            : 0.0;
    omega = yaw_rate_toward(yaw_person + turn - map_T_base.yaw);
  }
  diag_.place = place;
  diag_.distance_m = d;
  diag_.heading_rad = heading_;
  diag_.person_walking = walking_;
  diag_.in_band = in_band;
  const Vec2 vb = rotate(v, -map_T_base.yaw);
  return Twist2{vb.x, vb.y, omega};
}

Twist2 FollowTarget::search(double dt, const Pose2& map_T_base, Vec2 last_seen, bool turn) noexcept {
  // Slow down along the last command's direction at lost_decel; turn only once stopped.
  const Vec2 lin = last_.linear();
  const double s = norm(lin);
  const double slower = std::max(0.0, s - config_.lost_decel_mps2 * dt);
  const Vec2 v = s > 1e-12 ? lin * (slower / s) : Vec2{};
  double omega = 0.0;
  if (slower <= 1e-9 && turn) {
    const Vec2 to = last_seen - map_T_base.position();
    if (norm(to) > 1e-6) omega = yaw_rate_toward(std::atan2(to.y, to.x) - map_T_base.yaw);
  } else if (slower > 1e-9) {
    // Keep turning less and less while slowing, in step with the linear part.
    omega = s > 1e-12 ? last_.omega * (slower / s) : 0.0;
  }
  walking_ = false;
  diag_.pace_mps = 0.0;
  diag_.place = last_seen;
  diag_.distance_m = turn ? footprint_distance(map_T_base, last_seen) : 0.0;
  diag_.person_walking = false;
  diag_.in_band = false;
  return Twist2{v.x, v.y, omega};
}

}  // namespace walkmate
