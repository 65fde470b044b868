#pragma once
// Physical forward model of how a person's push reaches Pepper's joint signals (docs/method.md
// section 1; docs/pepper-platform.md sections 1.3, 5, 5.2). Used by the simulator to produce the
// joint signals the intent estimator reads, and by tests. The intent module never sees this.
//
// Model, per joint (knee pitch, hip pitch, hip roll, head yaw, head pitch), integrated with
// fixed sub-steps:
//   I qdd = tau_motor + tau_friction(qd) + tau_gravity(q) + tau_push
//   tau_motor    = s (k (q_cmd - q) - d qd), saturated at s * max_torque   (compliant P-D servo;
//                  s = stiffness factor from the temperature status, 1 / 0.9 / 0.6 / 0)
//   tau_friction = -F_c tanh(qd / v_eps) - b qd                 (Coulomb, smoothed, + viscous)
//   tau_gravity  = torque of the distal bodies' weight about the axis (sagittal forward kinematics
//                  of the URDF link inertials; zero pose: knee -2.16 N m, hip pitch -2.21 N m,
//                  i.e. the upper body with the arms hanging tips slightly backwards)
//   tau_push     = (contact point - joint axis) x (planar force, -lean load), about the joint axis,
//                  for every joint the contact lies distal to (a neck push loads the head joints
//                  and also the hip and knee below them)
//   current      = |tau_motor| / (k_t N) + noise   (ALMemory reports the absolute value)
//   sensed angle = q quantised to the 12-bit encoder
//   temperature  : C dT/dt = R i^2 - (T - T_ambient) / R_th, i.e. first order towards
//                  T_ambient + heat_gain i^2 with time constant thermal_tau; status 0..3 at the
//                  configured thresholds (with hysteresis on the way down).
// Everything is deterministic given the seed of the current noise.
#include <array>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <string_view>

#include "walkmate/core/geometry.hpp"
#include "walkmate/core/modes.hpp"
#include "walkmate/core/sensor_data.hpp"

namespace walkmate::body {


/// One push, held for a step.
struct Push {
  ContactPoint contact = ContactPoint::back;
  Vec2 force;               ///< planar force on the robot at the contact, base frame (N)
  double lean_load = 0.0;   ///< downward load of the person's weight at the contact (N, >= 0)
  double lateral_offset = 0.0;  ///< y offset of the hands' centre from the midline (m), e.g. a
                                ///< one-sided push; moves the application point left (+) or right
};

/// A point of the body at zero pose, in the base frame (x forward, z above the floor).
struct BodyPoint {
  double x = 0.0;
  double z = 0.0;
};

/// A lumped mass at zero pose (base frame), from the URDF link inertials (ros-naoqi pepper.urdf),
/// arms hanging down as in Pepper's Stand posture [derived].
struct MassPoint {
  double mass = 0.0;  ///< kg
  BodyPoint com;
};

/// Sign conventions. Angles and joint torques follow the URDF (what ALMemory reports): for the
/// leg joints the URDF child link is the one *below* the axis (torso -> Hip -> Pelvis -> Tibia),
/// so a positive KneePitch / HipPitch angle tilts the upper body backwards and a positive HipRoll
/// tilts it to the left; for the head joints a positive HeadPitch looks down, HeadYaw turns left.
/// kJointSign maps a world-frame torque on the distal body (about +y, +x, +z) to the joint's
/// coordinate: tau_joint = sign * tau_world.
inline constexpr std::array<double, kJointCount> kJointSign = {{-1.0, -1.0, -1.0, 1.0, 1.0}};

/// Mechanical and electrical parameters of one joint. Defaults per joint in kDefaultJoints.
struct JointParams {
  double stiffness = 0.0;   ///< servo stiffness k (N m / rad) at full Hardness
  double damping = 0.0;     ///< servo damping d (N m s / rad)
  double inertia = 0.0;     ///< distal inertia about the axis I (kg m^2)
  double coulomb = 0.0;     ///< Coulomb friction F_c (N m)
  double viscous = 0.0;     ///< viscous friction b (N m s / rad)
  double gear_ratio = 0.0;  ///< N (URDF transmission reduction)
  double max_torque = 0.0;  ///< output torque limit (N m, URDF effort)
  double lower = 0.0;       ///< joint limits (rad, URDF)
  double upper = 0.0;
};

/// Defaults: stiffness/damping/friction are our assumptions (Pepper publishes none; chosen so a
/// 15 N push on the back deflects the knee about 1 degree, damping ratio 0.7); inertia from the
/// URDF link inertials; gear ratios, efforts and limits from the URDF (docs/pepper-platform.md 5).
inline constexpr std::array<JointParams, kJointCount> kDefaultJoints = {{
    // k     d     I      F_c   b     N       effort   lower      upper
    {500.0, 48.5, 2.40, 0.30, 0.5, 108.33, 27.702, -0.514872, 0.514872},   // KneePitch
    {400.0, 21.7, 0.60, 0.25, 0.4, 108.33, 19.787, -1.03847, 1.03847},     // HipPitch
    {250.0, 13.1, 0.35, 0.15, 0.3, 108.33, 10.1884, -0.514872, 0.514872},  // HipRoll
    {15.0, 0.54, 0.010, 0.02, 0.02, 101.3, 5.428, -2.08567, 2.08567},      // HeadYaw
    {15.0, 0.86, 0.025, 0.02, 0.02, 118.1, 2.666, -0.706858, 0.637045},    // HeadPitch
}};

/// First-order thermal model of one motor.
struct ThermalParams {
  double ambient = 25.0;       ///< deg C
  double heat_gain = 1.0;      ///< steady-state rise per A^2 (K / A^2): 7.4 A (a 16 N m knee load)
                               ///< settles at 80 deg C; a 4.5 A walking load at 45 deg C
  double time_constant = 300.0;///< s
  std::array<double, 3> status_thresholds{{60.0, 68.0, 74.0}};  ///< deg C for status 1, 2, 3
                               ///< (Pepper's are unpublished; naoqi_driver warns at 68, errors at 74)
  double hysteresis = 2.0;     ///< K below a threshold before the status drops again
  std::array<double, 4> stiffness_factor{{1.0, 0.9, 0.6, 0.0}};  ///< per status (5.2: status 1
                               ///< starts reducing, 2 reduces > 30 %, 3 sets stiffness 0)
};

struct BodyModelConfig {
  std::array<JointParams, kJointCount> joints = kDefaultJoints;
  ThermalParams thermal;                 ///< applied to every joint's motor (the knee is the one
                                         ///< that heats: it carries the largest torque)
  double initial_temperature = 30.0;     ///< deg C at reset
  double motor_torque_constant = 0.02;   ///< k_t (N m / A) of the motors: an assumption (Pepper's
                                         ///< Maxon-class motors are not documented); with N = 108.33
                                         ///< one amp is 2.17 N m at the knee
  double current_noise = 0.02;           ///< std of the current sensor noise (A)
  double encoder_resolution = 2.0 * kPi / 4096.0;  ///< 12-bit magnetic encoder (rad); 0 = exact
  double substep = 0.0005;               ///< integration sub-step (s)
  double friction_velocity = 0.02;       ///< v_eps of the smoothed Coulomb friction (rad/s)
  double gravity = 9.81;                 ///< m/s^2
  MassPoint pelvis{2.45917, {0.00237, 0.5055}};        ///< between knee and hip pitch axes
  MassPoint above_hip_pitch{9.87955, {-0.0228, 0.8238}};///< hip, torso, neck, head, arms
  MassPoint above_hip_roll{8.85617, {-0.0255, 0.8473}}; ///< torso, neck, head, arms
  MassPoint head{1.51893, {-0.0349, 1.1015}};           ///< distal to HeadPitch
  /// Contact points at zero pose (base frame): upper back, front of the shoulders, back of the
  /// head (docs/pepper-platform.md 1.3: torso 0.82 m, shoulders 0.907 m at x -0.057, head 0.99 m).
  std::array<BodyPoint, kContactPointCount> contacts{{{-0.10, 0.86}, {0.0, 0.91}, {-0.11, 1.05}}};
  std::uint64_t seed = 1;                ///< seed of the current noise
};

/// Empty when valid, else "body.<key> = <value>: rule".
std::string check(const BodyModelConfig& c);

/// Joint axis positions at zero pose in the base frame (docs/pepper-platform.md 1.3).
inline constexpr double kKneeAxisHeight = 0.334;
inline constexpr double kHipPitchAxisHeight = 0.602;
inline constexpr double kHipRollAxisHeight = 0.681;
inline constexpr double kHeadAxisHeight = 0.990;
inline constexpr double kHeadAxisX = -0.038;

/// Torque (N m) a push applies about each joint axis at zero pose, in the joint's coordinate
/// (positive tends to increase the reported angle; see kJointSign). Zero for joints the contact
/// is not distal to (a push on the back does not load the head joints).
std::array<double, kJointCount> push_torques(const BodyModelConfig& c, const Push& p) noexcept;

class BodyModel {
 public:
  /// Throws InputError (file "<body config>") when check(config) is not empty.
  explicit BodyModel(const BodyModelConfig& config = {});

  const BodyModelConfig& config() const noexcept { return config_; }

  /// Back to rest at the commanded pose (0 unless set), initial temperature, noise reseeded.
  void reset(std::uint64_t seed) noexcept;
  /// Sets a joint's commanded angle (clamped to its limits). The joint settles under gravity.
  void set_commanded(JointId j, double angle) noexcept;
  /// Lets the joints settle with no push (steps for `duration` seconds), e.g. before calibration.
  void settle(double duration) noexcept;
  /// Advances dt seconds with the push held constant; signals() then reports the end state.
  void step(double dt, const Push& push) noexcept;
  /// Advances dt seconds with nobody touching.
  void step(double dt) noexcept { step(dt, Push{}); }

  /// What ALMemory would report now.
  const JointSignals& signals() const noexcept { return signals_; }

  // --- ground truth, for tests and the simulator's diagnostics -------------------------------
  double angle(JointId j) const noexcept { return q_[index(j)]; }
  double velocity(JointId j) const noexcept { return qd_[index(j)]; }
  /// The motor's signed output torque (N m) at the end of the last step.
  double motor_torque(JointId j) const noexcept { return tau_motor_[index(j)]; }
  /// The push's torque about the axis during the last step (N m).
  double push_torque(JointId j) const noexcept { return tau_push_[index(j)]; }
  /// Gravity torque about the axis at the current angles (N m).
  double gravity_torque(JointId j) const noexcept;
  double temperature(JointId j) const noexcept { return temperature_[index(j)]; }
  int temperature_status(JointId j) const noexcept { return status_[index(j)]; }
  double time() const noexcept { return time_; }

 private:
  static std::size_t index(JointId j) noexcept { return static_cast<std::size_t>(j); }
  void substep(double h, const std::array<double, kJointCount>& tau_push) noexcept;
  void update_signals() noexcept;

  BodyModelConfig config_;
  std::array<double, kJointCount> q_{}, qd_{}, q_cmd_{}, tau_motor_{}, tau_push_{};
  std::array<double, kJointCount> temperature_{}, current_{};
  std::array<int, kJointCount> status_{};
  JointSignals signals_;
  double time_ = 0.0;
  std::mt19937_64 rng_;
  std::normal_distribution<double> noise_{0.0, 1.0};
};

}  // namespace walkmate::body
