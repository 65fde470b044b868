#include "walkmate/safety/safety_monitor.hpp"

#include <algorithm>
#include <cmath>

#include "safety/input_checks.hpp"
#include "walkmate/safety/stop_generator.hpp"

namespace walkmate {

namespace {
bool any_pressed(const ContactSensors& c) {
  return std::any_of(c.bumpers.begin(), c.bumpers.end(), [](bool b) { return b; });
}

// The proposal held to the speed limits (times factor), then to the acceleration limits from
// the last command. If the last command is itself above a freshly reduced speed limit, the
// linear part decelerates at the limit instead (the limit cannot be reached in one cycle).
Twist2 hold_to_limits(const Twist2& proposed, const Twist2& last, const MotionLimits& l, double factor, double dt) {
  Twist2 u = proposed;
  const double vmax = l.max_speed * factor, wmax = l.max_omega * factor;
  const double s = u.speed();
  if (s > vmax) {
    u.vx *= vmax / s;
    u.vy *= vmax / s;
  }
  u.omega = std::clamp(u.omega, -wmax, wmax);
  const Vec2 dv = u.linear() - last.linear();
  const double step = norm(dv), dv_max = l.max_accel * dt;
  if (step > dv_max) {
    const Vec2 v = last.linear() + dv * (dv_max / step);
    u.vx = v.x;
    u.vy = v.y;
  }
  u.omega = std::clamp(u.omega, last.omega - l.max_alpha * dt, last.omega + l.max_alpha * dt);
  const Twist2 braking = decelerate(last, l, dt);
  if (u.speed() > vmax) {
    u.vx = braking.vx;
    u.vy = braking.vy;
  }
  if (std::fabs(u.omega) > wmax) u.omega = braking.omega;
  return u;
}
}  // namespace

std::string SafetyMonitor::configure(const SafetyConfig& config) {
  if (std::string problem = check(config); !problem.empty()) return problem;
  config_ = config;
  configured_ = true;
  reset();
  return {};
}

void SafetyMonitor::reset() noexcept {
  have_time_ = false;
  last_now_ = 0.0;
  dt_ = config_.nominal_dt_s;
  last_command_ = {};
  bumper_latched_ = bumper_pressed_now_ = thermal_stopped_ = false;
  have_joints_ = false;
  joints_stamp_ = 0.0;
  last_sensed_.fill(0.0);
  last_current_.fill(0.0);
  unchanged_since_.fill(0.0);
}

bool SafetyMonitor::reset_bumper_latch() noexcept {
  if (bumper_pressed_now_) return false;
  bumper_latched_ = false;
  return true;
}

Status SafetyMonitor::assess(const StepInput& in, SafetyVerdict& v) noexcept {
  v = SafetyVerdict{};
  v.stop = true;
  if (!configured_) return v.status = Status::not_configured;
  // A clock that stalls or runs backwards makes every freshness judgement meaningless. The
  // newest time seen is kept, so after a clock reset the robot holds until reset() is called.
  if (!std::isfinite(in.now) || (have_time_ && in.now <= last_now_)) {
    v.dt_s = dt_ = config_.nominal_dt_s;
    return v.status = Status::input_invalid_time;
  }
  v.dt_s = dt_ = have_time_ ? std::min(in.now - last_now_, config_.max_dt_s) : config_.nominal_dt_s;
  last_now_ = in.now;
  have_time_ = true;

  // The bumper latches on any pressed bumper in fresh data, and holds until the reset.
  const auto& contacts = in.sensors.contacts;
  if (contacts.fresh(in.now, config_.timeouts.touch_s)) {
    bumper_pressed_now_ = any_pressed(contacts.value);
    if (bumper_pressed_now_) bumper_latched_ = true;
  }
  if (bumper_latched_) return v.status = Status::bumper_latched;

  if (Status s = check_sources(in); s != Status::ok) return v.status = s;
  if (Status s = check_frozen(in); s != Status::ok) return v.status = s;
  if (Status s = check_thermal(in, v); s != Status::ok) return v.status = s;
  v.stop = false;
  return v.status = v.speed_factor < 1.0 ? Status::limited : Status::ok;
}

Status SafetyMonitor::check_sources(const StepInput& in) noexcept {
  const SafetyConfig& c = config_;
  const double now = in.now;
  if (!in.map_T_base.fresh(now, c.timeouts.odometry_s) || !in.base_velocity.fresh(now, c.timeouts.odometry_s)) {
    return Status::input_stale_odometry;
  }
  if (!safety::odometry_valid(c, in.map_T_base.value, in.base_velocity.value)) return Status::input_invalid_odometry;
  for (std::size_t i = 0; i < c.laser_beams.size(); ++i) {
    if (c.laser_beams[i] == 0) continue;
    const auto& laser = in.sensors.lasers[i];
    if (!laser.fresh(now, c.timeouts.laser_s)) return Status::input_stale_laser;
    if (!safety::laser_valid(laser.value, c.laser_beams[i])) return Status::input_invalid_laser;
  }
  for (std::size_t i = 0; i < static_cast<std::size_t>(c.sonar_count); ++i) {
    const auto& sonar = in.sensors.sonars[i];
    if (!sonar.fresh(now, c.timeouts.sonar_s)) return Status::input_stale_sonar;
    if (!safety::sonar_valid(sonar.value)) return Status::input_invalid_sonar;
  }
  if (!in.joints.fresh(now, c.timeouts.joints_s)) return Status::input_stale_joints;
  if (!safety::joints_valid(c, in.joints.value)) return Status::input_invalid_joints;
  if (!in.sensors.contacts.fresh(now, c.timeouts.touch_s)) return Status::input_stale_touch;
  if (c.require_person) {
    // There is no "invalid person" code: a non-finite person pose is no usable person pose.
    const auto& p = in.person;
    if (!p.fresh(now, c.timeouts.person_s) || !is_finite(p.value.position) || !is_finite(p.value.velocity)) {
      return Status::input_stale_person;
    }
  }
  return Status::ok;
}

Status SafetyMonitor::check_frozen(const StepInput& in) noexcept {
  const double stamp = in.joints.stamp;
  const auto& joints = in.joints.value.joints;
  if (!have_joints_ || stamp > joints_stamp_) {
    for (std::size_t i = 0; i < joints.size(); ++i) {
      // Bit-for-bit repetition of both the angle and the (always noisy) current.
      const bool same = have_joints_ && joints[i].sensed == last_sensed_[i] && joints[i].current == last_current_[i];
      if (!same) unchanged_since_[i] = stamp;
      last_sensed_[i] = joints[i].sensed;
      last_current_[i] = joints[i].current;
    }
    joints_stamp_ = stamp;
    have_joints_ = true;
  }
  for (std::size_t i = 0; i < joints.size(); ++i) {
    if (config_.frozen_watch[i] && joints_stamp_ - unchanged_since_[i] >= config_.frozen_after_s) {
      return Status::input_frozen_joints;
    }
  }
  return Status::ok;
}

Status SafetyMonitor::check_thermal(const StepInput& in, SafetyVerdict& v) noexcept {
  const ThermalConfig& t = config_.thermal;
  double factor = 1.0;
  bool must_stop = false, may_release = true;
  v.hottest_c = -1e9;
  for (std::size_t i = 0; i < in.joints.value.joints.size(); ++i) {
    if (!t.guarded[i]) continue;
    const JointState& j = in.joints.value.joints[i];
    if (j.temperature > v.hottest_c) {
      v.hottest_c = j.temperature;
      v.hottest = static_cast<JointId>(i);
    }
    const double by_status = t.status_factor[static_cast<std::size_t>(j.temperature_status)];
    double by_temp = 1.0;
    if (j.temperature >= t.stop_c) {
      by_temp = 0.0;
    } else if (j.temperature > t.warn_c) {
      by_temp = 1.0 - (1.0 - t.min_factor) * (j.temperature - t.warn_c) / (t.stop_c - t.warn_c);
    }
    factor = std::min({factor, by_status, by_temp});
    must_stop = must_stop || by_status <= 0.0 || by_temp <= 0.0;
    may_release = may_release && by_status > 0.0 && j.temperature < t.stop_c - t.hysteresis_c;
  }
  if (must_stop) thermal_stopped_ = true;
  if (thermal_stopped_ && may_release) thermal_stopped_ = false;
  v.speed_factor = thermal_stopped_ ? 0.0 : factor;
  return thermal_stopped_ ? Status::thermal_stop : Status::ok;
}

Status SafetyMonitor::apply(const SafetyVerdict& verdict, const Twist2& proposed, double clearance_m,
                            Vec2 obstacle_direction, Twist2& command) noexcept {
  if (!configured_) {
    command = {};
    return Status::not_configured;
  }
  Status status = verdict.status;
  bool stop = verdict.stop;
  if (!stop && !is_finite(proposed)) {
    stop = true;
    status = Status::optimisation_failed;
  }
  if (!stop) {
    // Unknown clearance counts as contact; an unknown direction makes any motion "toward".
    const double d = std::isnan(clearance_m) ? 0.0 : clearance_m;
    if (d < config_.stop_distance_m) {
      const bool known = is_finite(obstacle_direction) && norm(obstacle_direction) >= 0.5;
      const double toward = known ? dot(normalized(obstacle_direction), proposed.linear()) : proposed.speed();
      if (toward > 0.0) {
        stop = true;
        status = Status::obstacle_too_close;
      }
    }
  }
  const double factor = std::clamp(verdict.speed_factor, 0.0, 1.0);
  command = stop ? decelerate(last_command_, config_.limits, dt_)
                 : hold_to_limits(proposed, last_command_, config_.limits, factor, dt_);
  last_command_ = command;
  return status;
}

}  // namespace walkmate
