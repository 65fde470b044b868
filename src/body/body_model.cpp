#include "walkmate/body/body_model.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "walkmate/core/error.hpp"

namespace walkmate::body {

namespace {

constexpr std::size_t kKnee = static_cast<std::size_t>(JointId::knee_pitch);
constexpr std::size_t kHipPitch = static_cast<std::size_t>(JointId::hip_pitch);
constexpr std::size_t kHipRoll = static_cast<std::size_t>(JointId::hip_roll);
constexpr std::size_t kHeadYaw = static_cast<std::size_t>(JointId::head_yaw);
constexpr std::size_t kHeadPitch = static_cast<std::size_t>(JointId::head_pitch);

// Rotation about +y by a (sagittal plane, x forward, z up): returns the new x only, which is all
// a gravity torque about a pitch axis needs (tau_y = r_x * m g for a downward weight).
double rotated_x(double x, double z, double a) noexcept { return x * std::cos(a) + z * std::sin(a); }

std::string bad(const std::string& key, double v, const char* rule) {
  std::ostringstream s;
  s << "body." << key << " = " << v << ": " << rule;
  return s.str();
}

}  // namespace

std::string check(const BodyModelConfig& c) {
  for (int i = 0; i < kJointCount; ++i) {
    const JointParams& p = c.joints[static_cast<std::size_t>(i)];
    const std::string j = std::string("joints.") + to_string(static_cast<JointId>(i)) + ".";
    const struct {
      const char* name;
      double v;
      bool strictly;
    } pos[] = {{"stiffness", p.stiffness, true}, {"damping", p.damping, false}, {"inertia", p.inertia, true},
               {"coulomb", p.coulomb, false},    {"viscous", p.viscous, false}, {"gear_ratio", p.gear_ratio, true},
               {"max_torque", p.max_torque, true}};
    for (const auto& f : pos) {
      if (!std::isfinite(f.v) || f.v < 0.0 || (f.strictly && f.v == 0.0))
        return bad(j + f.name, f.v, f.strictly ? "must be finite and > 0" : "must be finite and >= 0");
    }
    if (!std::isfinite(p.lower) || !std::isfinite(p.upper) || !(p.lower < 0.0 && p.upper > 0.0))
      return bad(j + "lower", p.lower, "limits must be finite with lower < 0 < upper");
  }
  const ThermalParams& t = c.thermal;
  if (!std::isfinite(t.ambient) || t.ambient < -20.0 || t.ambient > 60.0)
    return bad("thermal.ambient", t.ambient, "must be in [-20, 60] deg C");
  if (!std::isfinite(t.heat_gain) || t.heat_gain < 0.0) return bad("thermal.heat_gain", t.heat_gain, "must be >= 0");
  if (!std::isfinite(t.time_constant) || t.time_constant <= 0.0)
    return bad("thermal.time_constant", t.time_constant, "must be > 0");
  double prev = t.ambient;
  for (std::size_t i = 0; i < 3; ++i) {
    if (!std::isfinite(t.status_thresholds[i]) || t.status_thresholds[i] <= prev)
      return bad("thermal.status_thresholds[" + std::to_string(i) + "]", t.status_thresholds[i],
                 "must increase above the ambient temperature");
    prev = t.status_thresholds[i];
  }
  if (!std::isfinite(t.hysteresis) || t.hysteresis < 0.0) return bad("thermal.hysteresis", t.hysteresis, "must be >= 0");
  for (std::size_t i = 0; i < 4; ++i) {
    if (!std::isfinite(t.stiffness_factor[i]) || t.stiffness_factor[i] < 0.0 || t.stiffness_factor[i] > 1.0)
      return bad("thermal.stiffness_factor[" + std::to_string(i) + "]", t.stiffness_factor[i], "must be in [0, 1]");
  }
  if (!std::isfinite(c.initial_temperature) || c.initial_temperature < t.ambient - 30.0 ||
      c.initial_temperature > t.status_thresholds[2] + 30.0)
    return bad("initial_temperature", c.initial_temperature, "must be finite and near the thermal range");
  if (!std::isfinite(c.motor_torque_constant) || c.motor_torque_constant <= 0.0)
    return bad("motor_torque_constant", c.motor_torque_constant, "must be > 0");
  if (!std::isfinite(c.current_noise) || c.current_noise < 0.0) return bad("current_noise", c.current_noise, "must be >= 0");
  if (!std::isfinite(c.encoder_resolution) || c.encoder_resolution < 0.0 || c.encoder_resolution > 0.1)
    return bad("encoder_resolution", c.encoder_resolution, "must be in [0, 0.1] rad");
  if (!std::isfinite(c.substep) || c.substep <= 0.0 || c.substep > 0.005)
    return bad("substep", c.substep, "must be in (0, 0.005] s (the servo is stiff)");
  if (!std::isfinite(c.friction_velocity) || c.friction_velocity <= 0.0)
    return bad("friction_velocity", c.friction_velocity, "must be > 0");
  if (!std::isfinite(c.gravity) || c.gravity < 0.0) return bad("gravity", c.gravity, "must be >= 0");
  const MassPoint* masses[] = {&c.pelvis, &c.above_hip_pitch, &c.above_hip_roll, &c.head};
  const char* mass_names[] = {"pelvis", "above_hip_pitch", "above_hip_roll", "head"};
  for (std::size_t i = 0; i < 4; ++i) {
    const MassPoint& m = *masses[i];
    if (!std::isfinite(m.mass) || m.mass < 0.0 || !std::isfinite(m.com.x) || !std::isfinite(m.com.z))
      return bad(std::string(mass_names[i]) + ".mass", m.mass, "mass must be >= 0 and the COM finite");
  }
  for (int i = 0; i < kContactPointCount; ++i) {
    const BodyPoint& p = c.contacts[static_cast<std::size_t>(i)];
    const double min_z = static_cast<ContactPoint>(i) == ContactPoint::neck ? kHeadAxisHeight : kHipRollAxisHeight;
    if (!std::isfinite(p.x) || !std::isfinite(p.z) || p.z <= min_z || p.z > 1.3 || std::fabs(p.x) > 0.3)
      return bad(std::string("contacts.") + to_string(static_cast<ContactPoint>(i)) + ".z", p.z,
                 "must lie above the joint it loads (hip roll, or the head axis for the neck) and on the body");
  }
  return {};
}

std::array<double, kJointCount> push_torques(const BodyModelConfig& c, const Push& p) noexcept {
  std::array<double, kJointCount> tau{};
  const auto ci = static_cast<std::size_t>(p.contact);
  if (ci >= static_cast<std::size_t>(kContactPointCount)) return tau;
  const BodyPoint at = c.contacts[ci];
  const double fx = p.force.x, fy = p.force.y, fz = -std::max(0.0, p.lean_load), ry = p.lateral_offset;
  // Pitch axes (about +y) at x = 0: tau_y = r_z F_x - r_x F_z.
  const auto pitch = [&](double axis_z) { return (at.z - axis_z) * fx - at.x * fz; };
  tau[kKnee] = kJointSign[kKnee] * pitch(kKneeAxisHeight);
  tau[kHipPitch] = kJointSign[kHipPitch] * pitch(kHipPitchAxisHeight);
  // Roll axis (about +x): tau_x = r_y F_z - r_z F_y.
  tau[kHipRoll] = kJointSign[kHipRoll] * (ry * fz - (at.z - kHipRollAxisHeight) * fy);
  if (p.contact == ContactPoint::neck) {
    const double rx = at.x - kHeadAxisX, rz = at.z - kHeadAxisHeight;
    tau[kHeadPitch] = kJointSign[kHeadPitch] * (rz * fx - rx * fz);
    // Yaw axis (about +z): tau_z = r_x F_y - r_y F_x.
    tau[kHeadYaw] = kJointSign[kHeadYaw] * (rx * fy - ry * fx);
  }
  return tau;
}

BodyModel::BodyModel(const BodyModelConfig& config) : config_(config) {
  const std::string problem = check(config_);
  if (!problem.empty()) throw InputError("<body config>", "body", "", problem);
  reset(config_.seed);
}

double BodyModel::gravity_torque(JointId j) const noexcept {
  // Physical (world) tilts: phi = sign * q. The torso's tilt is the sum of knee and hip pitch.
  const double phi_knee = kJointSign[kKnee] * q_[kKnee];
  const double phi_torso = phi_knee + kJointSign[kHipPitch] * q_[kHipPitch];
  const double g = config_.gravity;
  const MassPoint& up = config_.above_hip_pitch;
  const double ux = up.com.x, uz = up.com.z - kHipPitchAxisHeight;
  double world = 0.0;
  switch (j) {
    case JointId::knee_pitch: {
      const MassPoint& pe = config_.pelvis;
      const double hip_x = rotated_x(0.0, kHipPitchAxisHeight - kKneeAxisHeight, phi_knee);
      world = g * (pe.mass * rotated_x(pe.com.x, pe.com.z - kKneeAxisHeight, phi_knee) +
                   up.mass * (hip_x + rotated_x(ux, uz, phi_torso)));
      break;
    }
    case JointId::hip_pitch: world = g * up.mass * rotated_x(ux, uz, phi_torso); break;
    case JointId::hip_roll: {
      const MassPoint& r = config_.above_hip_roll;
      world = g * r.mass * (r.com.z - kHipRollAxisHeight) * std::sin(kJointSign[kHipRoll] * q_[kHipRoll]);
      break;
    }
    case JointId::head_pitch: {
      const MassPoint& h = config_.head;
      world = g * h.mass *
              rotated_x(h.com.x - kHeadAxisX, h.com.z - kHeadAxisHeight, phi_torso + kJointSign[kHeadPitch] * q_[kHeadPitch]);
      break;
    }
    case JointId::head_yaw:
    case JointId::count: break;
  }
  return kJointSign[index(j)] * world;
}

void BodyModel::reset(std::uint64_t seed) noexcept {
  rng_.seed(seed);
  noise_.reset();
  time_ = 0.0;
  qd_.fill(0.0);
  tau_push_.fill(0.0);
  temperature_.fill(config_.initial_temperature);
  status_.fill(0);
  for (std::size_t i = 0; i < static_cast<std::size_t>(kJointCount); ++i) {
    int s = 0;
    while (s < 3 && config_.initial_temperature >= config_.thermal.status_thresholds[static_cast<std::size_t>(s)]) ++s;
    status_[i] = s;
  }
  // Start at the static equilibrium under gravity (a few fixed-point iterations of
  // q = q_cmd + tau_g(q) / k), so a fresh model does not ring.
  q_ = q_cmd_;
  for (int it = 0; it < 5; ++it) {
    for (std::size_t i = 0; i < static_cast<std::size_t>(kJointCount); ++i) {
      const double k = config_.joints[i].stiffness * config_.thermal.stiffness_factor[static_cast<std::size_t>(status_[i])];
      if (k > 0.0) q_[i] = q_cmd_[i] + gravity_torque(static_cast<JointId>(i)) / k;
    }
  }
  for (std::size_t i = 0; i < static_cast<std::size_t>(kJointCount); ++i) {
    tau_motor_[i] = -gravity_torque(static_cast<JointId>(i));
    current_[i] = std::fabs(tau_motor_[i]) / (config_.motor_torque_constant * config_.joints[i].gear_ratio);
  }
  update_signals();
}

void BodyModel::set_commanded(JointId j, double angle) noexcept {
  const std::size_t i = index(j);
  if (i >= static_cast<std::size_t>(kJointCount) || !std::isfinite(angle)) return;
  q_cmd_[i] = std::clamp(angle, config_.joints[i].lower, config_.joints[i].upper);
  signals_.joints[i].commanded = q_cmd_[i];
}

void BodyModel::settle(double duration) noexcept {
  const double dt = 0.02;
  for (double t = 0.0; t < duration; t += dt) step(dt);
}

void BodyModel::substep(double h, const std::array<double, kJointCount>& tau_push) noexcept {
  const ThermalParams& th = config_.thermal;
  for (std::size_t i = 0; i < static_cast<std::size_t>(kJointCount); ++i) {
    const JointParams& p = config_.joints[i];
    const double s = th.stiffness_factor[static_cast<std::size_t>(status_[i])];
    // Joint coordinates throughout: the servo, friction and the push/gravity torques are all
    // expressed about the joint axis with the URDF sign.
    const double limit = s * p.max_torque;
    const double motor = std::clamp(s * (p.stiffness * (q_cmd_[i] - q_[i]) - p.damping * qd_[i]), -limit, limit);
    const double friction = -p.coulomb * std::tanh(qd_[i] / config_.friction_velocity) - p.viscous * qd_[i];
    const double qdd = (motor + friction + gravity_torque(static_cast<JointId>(i)) + tau_push[i]) / p.inertia;
    // Semi-implicit Euler: stable for the servo's stiffness at the sub-step check() allows.
    qd_[i] += h * qdd;
    q_[i] += h * qd_[i];
    if (q_[i] < p.lower || q_[i] > p.upper) {  // mechanical end stop: inelastic
      q_[i] = std::clamp(q_[i], p.lower, p.upper);
      qd_[i] = 0.0;
    }
    tau_motor_[i] = motor;
    current_[i] = std::fabs(motor) / (config_.motor_torque_constant * p.gear_ratio);

    // Thermal: first order towards ambient + heat_gain * i^2.
    const double target = th.ambient + th.heat_gain * current_[i] * current_[i];
    temperature_[i] += (h / th.time_constant) * (target - temperature_[i]);
    int& st = status_[i];
    while (st < 3 && temperature_[i] >= th.status_thresholds[static_cast<std::size_t>(st)]) ++st;
    while (st > 0 && temperature_[i] < th.status_thresholds[static_cast<std::size_t>(st - 1)] - th.hysteresis) --st;
  }
}

void BodyModel::step(double dt, const Push& push) noexcept {
  if (!std::isfinite(dt) || dt <= 0.0) return;
  tau_push_ = push_torques(config_, push);
  const int n = std::max(1, static_cast<int>(std::ceil(dt / config_.substep - 1e-9)));
  const double h = dt / n;
  for (int k = 0; k < n; ++k) substep(h, tau_push_);
  time_ += dt;
  update_signals();
}

void BodyModel::update_signals() noexcept {
  const double res = config_.encoder_resolution;
  for (std::size_t i = 0; i < static_cast<std::size_t>(kJointCount); ++i) {
    JointState& js = signals_.joints[i];
    js.commanded = q_cmd_[i];
    js.sensed = res > 0.0 ? std::round(q_[i] / res) * res : q_[i];
    js.current = std::max(0.0, current_[i] + config_.current_noise * noise_(rng_));
    js.temperature = temperature_[i];
    js.temperature_status = status_[i];
  }
}

}  // namespace walkmate::body
