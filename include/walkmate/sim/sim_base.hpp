#pragma once
// Pepper's holonomic base as the simulator drives it: the command of one cycle takes effect at
// the next (one cycle of latency, as ALMotion's move() is applied by the next motion cycle), the
// velocity follows it within the platform's acceleration ceiling, and odometry drifts.
//
// Localisation (what the controller gets as map_T_base): odometry (integrated wheel velocity
// with a scale error, a yaw-rate bias and noise) composed with a map_T_odom correction that a
// localiser re-estimates once per second from the true pose plus a small estimation error. So
// the controller's pose is good to a few centimetres, drifts between corrections and jumps a
// little at each correction, like AMCL on a real robot.
#include <cstdint>
#include <random>

#include "walkmate/core/geometry.hpp"
#include "walkmate/core/limits.hpp"

namespace walkmate::sim {

struct BaseParams {
  /// The platform's own ceiling (ALMotion maxima, docs/pepper-platform.md section 2). The scenario's
  /// limits are for the controller to respect; the base does not enforce them, so the benchmark
  /// can see a controller that exceeds them.
  MotionLimits hardware{0.55, 0.55, 2.0, 3.0};
  double odom_scale_error = 0.01;      ///< wheel odometry scale error (fraction)
  double odom_yaw_bias = 0.002;        ///< rad/s yaw-rate bias of odometry
  double odom_velocity_noise = 0.005;  ///< m/s (and rad/s) white noise on measured velocity
  double localisation_period_s = 1.0;  ///< map_T_odom re-estimated at this period
  double localisation_xy_std = 0.02;   ///< m
  double localisation_yaw_std = 0.01;  ///< rad
};

class SimBase {
 public:
  SimBase(const Pose2& start, const BaseParams& params, std::uint64_t seed);

  /// The controller's command for this cycle; it takes effect at the next step().
  void command(const Twist2& base_cmd) noexcept { pending_ = base_cmd; }
  /// The velocity the base would have after dt (applied command, acceleration-limited), and the
  /// pose it would reach; nothing changes until accept() or block().
  void propose(double dt, Twist2& velocity, Pose2& pose) const noexcept;
  /// Takes the proposed motion (the path is free).
  void accept(double dt, const Twist2& velocity, const Pose2& pose);
  /// The proposed motion hits something: the base stays where it is and stops dead.
  void block(double dt);

  const Pose2& true_pose() const noexcept { return pose_; }
  const Twist2& true_velocity() const noexcept { return velocity_; }
  /// Measured velocity (odometry), base frame.
  const Twist2& measured_velocity() const noexcept { return measured_; }
  /// What a localiser reports: map_T_odom * odom_T_base.
  Pose2 localised_pose() const noexcept { return map_T_odom_ * odom_T_base_; }

 private:
  void advance_odometry(double dt);

  BaseParams p_;
  std::mt19937_64 rng_;
  Pose2 pose_;
  Twist2 velocity_{};
  Twist2 applied_{};   // the command in effect this cycle
  Twist2 pending_{};   // the command given this cycle, applied next cycle
  Twist2 measured_{};
  Pose2 odom_T_base_{};
  Pose2 map_T_odom_{};
  double since_localisation_ = 0.0;
};

}  // namespace walkmate::sim
