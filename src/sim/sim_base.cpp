#include "walkmate/sim/sim_base.hpp"

#include <algorithm>
#include <cmath>

namespace walkmate::sim {

SimBase::SimBase(const Pose2& start, const BaseParams& params, std::uint64_t seed)
    : p_(params), rng_(seed), pose_(start), odom_T_base_{}, map_T_odom_(start) {}

void SimBase::propose(double dt, Twist2& velocity, Pose2& pose) const noexcept {
  // Speed ceiling of the platform, then the acceleration ceiling toward the applied command.
  Twist2 target = applied_;
  const double s = target.speed();
  if (s > p_.hardware.max_speed) {
    target.vx *= p_.hardware.max_speed / s;
    target.vy *= p_.hardware.max_speed / s;
  }
  target.omega = std::clamp(target.omega, -p_.hardware.max_omega, p_.hardware.max_omega);
  Vec2 dv = target.linear() - velocity_.linear();
  const double max_dv = p_.hardware.max_accel * dt;
  if (norm(dv) > max_dv) dv = normalized(dv) * max_dv;
  const double max_dw = p_.hardware.max_alpha * dt;
  const double dw = std::clamp(target.omega - velocity_.omega, -max_dw, max_dw);
  velocity = {velocity_.vx + dv.x, velocity_.vy + dv.y, velocity_.omega + dw};
  pose = integrate(pose_, velocity, dt);
}

void SimBase::accept(double dt, const Twist2& velocity, const Pose2& pose) {
  velocity_ = velocity;
  pose_ = pose;
  applied_ = pending_;
  advance_odometry(dt);
}

void SimBase::block(double dt) {
  velocity_ = {};
  applied_ = pending_;
  advance_odometry(dt);
}

void SimBase::advance_odometry(double dt) {
  std::normal_distribution<double> n(0.0, 1.0);
  const double k = 1.0 + p_.odom_scale_error;
  measured_ = {velocity_.vx * k + p_.odom_velocity_noise * n(rng_), velocity_.vy * k + p_.odom_velocity_noise * n(rng_),
               velocity_.omega + p_.odom_yaw_bias + p_.odom_velocity_noise * n(rng_)};
  odom_T_base_ = integrate(odom_T_base_, measured_, dt);
  since_localisation_ += dt;
  if (since_localisation_ >= p_.localisation_period_s) {
    since_localisation_ = 0.0;
    // The localiser's estimate of the true pose, and the correction that makes odometry agree.
    const Pose2 estimate{pose_.x + p_.localisation_xy_std * n(rng_), pose_.y + p_.localisation_xy_std * n(rng_),
                         wrap_angle(pose_.yaw + p_.localisation_yaw_std * n(rng_))};
    map_T_odom_ = estimate * odom_T_base_.inverse();
  }
}

}  // namespace walkmate::sim
