#include "walkmate/intent/intent_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "intent/biquad.hpp"
#include "intent/thermal_watch.hpp"
#include "intent/touch_supervisor.hpp"
#include "walkmate/core/error.hpp"

namespace walkmate::intent {

namespace {

constexpr std::size_t kN = static_cast<std::size_t>(kJointCount);
constexpr std::size_t kKnee = static_cast<std::size_t>(JointId::knee_pitch);
constexpr std::size_t kHipPitch = static_cast<std::size_t>(JointId::hip_pitch);
constexpr std::size_t kHipRoll = static_cast<std::size_t>(JointId::hip_roll);
constexpr std::size_t kHeadYaw = static_cast<std::size_t>(JointId::head_yaw);

// Axis positions at zero pose (docs/pepper-platform.md 1.3), for the levers.
constexpr std::array<double, kN> kAxisZ = {{0.334, 0.602, 0.681, 0.990, 0.990}};
constexpr double kHeadAxisX = -0.038;

bool lateral_joint(std::size_t j) { return j == kHipRoll || j == kHeadYaw; }

double ema_alpha(double dt, double tau) { return dt / (tau + dt); }

}  // namespace

const char* to_string(ThermalState s) noexcept {
  switch (s) {
    case ThermalState::normal: return "normal";
    case ThermalState::warning: return "warning";
    case ThermalState::critical: return "critical";
  }
  return "?";
}

struct IntentEstimator::Impl final : detail::EventSink {
  IntentConfig cfg;
  PatientProfile profile;
  bool configured = false;

  // Per-joint state.
  std::array<detail::TremorFilter, kN> tau_filter{}, theta_filter{};
  std::array<double, kN> sign{}, prev_sensed{}, velocity{};
  std::array<double, kN> tau_m{}, theta_offset{}, q_cal{};
  // Force per joint -> base-frame force: F_axis = world_torque / lever.
  std::array<double, kN> lever{};
  bool have_holding = false;

  // Calibration accumulators.
  bool calibrating = false;
  double cal_end = 0.0, cal_duration = 0.0;
  bool cal_pending_start = false;
  std::array<double, kN> cal_sum_load{}, cal_sum_theta{}, cal_sum_cmd{};
  double cal_sum_sq_knee = 0.0;
  long cal_count = 0;
  bool pose_warned = false;

  // Detection.
  double lean_torque = 0.0;  // the weight on the contact's moment about the pitch axes (N m), low-passed
  bool pushing = false;
  double above_since = -1.0, below_since = -1.0;

  // Personalisation.
  double noise_floor = 0.3, threshold = 4.0, gain_scale = 1.0, push_level = 15.0, pushing_seconds = 0.0;
  long long sessions = 0;

  detail::TouchSupervisor touch;
  detail::ThermalWatch thermal;
  EventRing<kEventLogCapacity> log;
  IntentOutput* current = nullptr;  // output of the running update, for raise()

  double last_now = std::numeric_limits<double>::quiet_NaN();
  bool input_bad = false;

  void raise(double now, IntentEventType type, double value) noexcept override {
    const IntentEvent e{now, type, value};
    log.push(e);
    if (current && current->event_count < kMaxEventsPerUpdate) current->events[current->event_count++] = e;
  }

  void reset_filters() noexcept {
    lean_torque = 0.0;
    for (std::size_t j = 0; j < kN; ++j) {
      tau_filter[j].reset(0.0);
      theta_filter[j].reset(0.0);
    }
  }

  double personal_gain_target() const noexcept {
    const AdaptationConfig& a = cfg.adaptation;
    const double db = cfg.detection.deadband;
    return std::clamp((a.reference_force - db) / std::max(push_level - db, 0.5), a.gain_min, a.gain_max);
  }

  double threshold_target() const noexcept {
    const AdaptationConfig& a = cfg.adaptation;
    return std::clamp(std::max(a.noise_multiplier * noise_floor, a.threshold_fraction * push_level), a.threshold_min,
                      a.threshold_max);
  }

  // Only what the estimate cannot be computed from. Whether a reading is physically plausible
  // (angle ranges, a current at the torque limit, temperatures) is the safety layer's judgement
  // (SafetySettings), made once: a strong push saturating the knee is a reading, not a fault.
  static bool valid(const JointState& s) noexcept {
    return std::isfinite(s.commanded) && std::isfinite(s.sensed) && std::isfinite(s.current) &&
           std::isfinite(s.temperature) && s.temperature_status >= 0 && s.temperature_status <= 3;
  }

  using JointArray = std::array<double, kN>;
  struct PushEstimate {
    Vec2 force;  // planar push at the contact, base frame (N)
    double magnitude = 0.0;
    bool pose_moved = false;  // an input joint's commanded pose left the calibrated one
    double forward_min = std::numeric_limits<double>::infinity(), forward_max = -std::numeric_limits<double>::infinity();
    double forward_abs = 0.0;
    int forward_inputs = 0;
  };
  bool inputs_valid(double now, const JointSignals& js, IntentOutput& out) noexcept;
  void joint_loads(double dt, const JointSignals& js, JointArray& load, JointArray& theta_raw) noexcept;
  void calibrate(double now, const JointSignals& js, const JointArray& load, const JointArray& theta_raw) noexcept;
  PushEstimate estimate_push(double dt, const JointSignals& js, const JointArray& load, const JointArray& theta_raw,
                             IntentOutput& out) noexcept;
  void detect(double now, double magnitude) noexcept;
  void personalise(double dt, double magnitude) noexcept;
  struct PersonPush {
    double o = 1.0;        // +1, or -1 for the front shoulders
    double forward = 0.0, left = 0.0;  // N, person frame, after the dead band
    double gain = 1.0;     // the personal gain scale
  };
  PersonPush person_push(const Vec2& force) const noexcept;
  Twist2 twist(const Vec2& force) const noexcept;
  Vec2 pushed_velocity(const Vec2& force) const noexcept;
  double confidence(const PushEstimate& e, bool ready) const noexcept;
  IntentOutput update(double now, const JointSignals& js, const ContactSensors& cs) noexcept;
};

IntentEstimator::IntentEstimator() : impl_(std::make_unique<Impl>()) {}
IntentEstimator::~IntentEstimator() = default;
IntentEstimator::IntentEstimator(IntentEstimator&&) noexcept = default;
IntentEstimator& IntentEstimator::operator=(IntentEstimator&&) noexcept = default;

void IntentEstimator::configure(const IntentConfig& config, const PatientProfile& profile) {
  std::string problem = check(config);
  if (!problem.empty()) throw InputError("<intent config>", "intent", "", problem);
  problem = check(profile);
  if (!problem.empty()) throw InputError("<patient profile " + profile.name + ">", "profile", "", problem);
  if (!impl_) impl_ = std::make_unique<Impl>();
  Impl& m = *impl_;
  m = Impl{};
  m.cfg = config;
  m.profile = profile;
  const double fs = 1.0 / config.sample_period;
  const FilterConfig& f = config.filter;
  for (std::size_t j = 0; j < kN; ++j) {
    m.tau_filter[j] = detail::TremorFilter(f.notch_hz, f.notch_q, f.lowpass_hz, fs);
    m.theta_filter[j] = m.tau_filter[j];
    m.sign[j] = 1.0;
  }
  m.prev_sensed.fill(std::numeric_limits<double>::quiet_NaN());
  const auto c = static_cast<std::size_t>(profile.contact);
  const double cz = config.contact_z[c], cx = config.contact_x[c];
  // World torques from a force F at the contact (zero pose, axes at x = 0 except the head's):
  //   pitch joints: tau_y = (z_c - z_axis) F_x;  hip roll: tau_x = -(z_c - z_axis) F_y;
  //   head yaw: tau_z = (x_c - x_axis) F_y.
  for (std::size_t j = 0; j < kN; ++j) m.lever[j] = cz - kAxisZ[j];
  m.lever[kHipRoll] = -(cz - kAxisZ[kHipRoll]);
  m.lever[kHeadYaw] = cx - kHeadAxisX;
  m.threshold = profile.push_threshold;
  m.push_level = config.adaptation.reference_force;
  m.gain_scale = 1.0;
  m.noise_floor = 0.3;
  m.touch.configure(config.supervision);
  m.thermal.configure(config.thermal);
  m.configured = true;
  m.cal_pending_start = true;  // the first update starts the no-touch calibration
  m.cal_duration = config.calibration_duration;
  m.calibrating = true;
}

bool IntentEstimator::configured() const noexcept { return impl_ && impl_->configured; }

void IntentEstimator::start_calibration(double duration) noexcept {
  if (!configured() || !std::isfinite(duration) || duration <= 0.0) return;
  impl_->calibrating = true;
  impl_->cal_pending_start = true;
  impl_->cal_duration = duration;
}

void IntentEstimator::set_holding(JointId j, double tau_m, double theta_offset) noexcept {
  const auto i = static_cast<std::size_t>(j);
  if (!impl_ || i >= kN || !std::isfinite(tau_m) || !std::isfinite(theta_offset)) return;
  impl_->tau_m[i] = tau_m;
  impl_->theta_offset[i] = theta_offset;
  impl_->have_holding = true;
}

double IntentEstimator::holding_torque(JointId j) const noexcept {
  const auto i = static_cast<std::size_t>(j);
  return impl_ && i < kN ? impl_->tau_m[i] : 0.0;
}

bool IntentEstimator::calibrated() const noexcept { return impl_ && impl_->have_holding; }

void IntentEstimator::set_locked(bool locked) noexcept {
  if (!impl_) return;
  impl_->touch.set_locked(std::isfinite(impl_->last_now) ? impl_->last_now : 0.0, locked, *impl_);
}

bool IntentEstimator::pop_event(IntentEvent& out) noexcept { return impl_ && impl_->log.pop(out); }
std::size_t IntentEstimator::dropped_events() const noexcept { return impl_ ? impl_->log.dropped() : 0; }

PersonalState IntentEstimator::personal_state() const {
  PersonalState s;
  if (!impl_) return s;
  s.noise_floor = impl_->noise_floor;
  s.threshold = impl_->threshold;
  s.gain_scale = impl_->gain_scale;
  s.push_level = impl_->push_level;
  s.sessions = impl_->sessions;
  s.pushing_seconds = impl_->pushing_seconds;
  return s;
}

std::string IntentEstimator::apply_personal_state(const PersonalState& s) {
  if (!configured()) return "the estimator is not configured";
  const AdaptationConfig& a = impl_->cfg.adaptation;
  const auto out_of = [](const char* key, double v, double lo, double hi) -> std::string {
    if (std::isfinite(v) && v >= lo && v <= hi) return {};
    return std::string("personal state ") + key + " = " + std::to_string(v) + ": outside the safe bounds [" +
           std::to_string(lo) + ", " + std::to_string(hi) + "]";
  };
  for (const std::string& m : {out_of("threshold", s.threshold, a.threshold_min, a.threshold_max),
                               out_of("gain_scale", s.gain_scale, a.gain_min, a.gain_max),
                               out_of("noise_floor", s.noise_floor, 0.0, a.threshold_max),
                               out_of("push_level", s.push_level, impl_->cfg.detection.deadband + 0.5, 200.0)}) {
    if (!m.empty()) return m;
  }
  impl_->noise_floor = s.noise_floor;
  impl_->threshold = s.threshold;
  impl_->gain_scale = s.gain_scale;
  impl_->push_level = s.push_level;
  impl_->sessions = s.sessions;
  impl_->pushing_seconds = s.pushing_seconds;
  return {};
}

std::string IntentEstimator::load_personal_state_file(const std::string& path) {
  const PersonalStateLoad r = load_personal_state(path);
  if (!r.state) return "ignored: " + r.error;
  const std::string refused = apply_personal_state(*r.state);
  if (!refused.empty()) return "ignored: " + path + ": " + refused;
  return {};
}

void IntentEstimator::save_personal_state_file(const std::string& path, const std::string& person) const {
  PersonalState s = personal_state();
  s.person = person;
  s.sessions += 1;
  save_personal_state(path, s);
}

IntentOutput IntentEstimator::update(double now, const JointSignals& joints, const ContactSensors& contacts) noexcept {
  if (!impl_ || !impl_->configured) return IntentOutput{};
  return impl_->update(now, joints, contacts);
}

// The update's jobs, in the order update() runs them.

// Only a finite, forward clock and finite joint readings can be estimated from.
bool IntentEstimator::Impl::inputs_valid(double now, const JointSignals& js, IntentOutput& out) noexcept {
  const bool ok_time = std::isfinite(now) && !(std::isfinite(last_now) && now < last_now);
  bool ok_joints = true;
  for (const JointState& s : js.joints) ok_joints = ok_joints && valid(s);
  if (ok_time && ok_joints) {
    input_bad = false;
    return true;
  }
  if (!input_bad) raise(std::isfinite(now) ? now : last_now, IntentEventType::invalid_input, ok_time ? 1.0 : 0.0);
  input_bad = true;
  out.status = ok_time ? Status::input_invalid_joints : Status::input_invalid_time;
  out.locked = touch.locked();
  out.bumper_pressed = touch.bumper_pressed();
  return false;
}

// Eq. 1-2 per joint: the signed total torque from the motor current and the deflection, and the
// joint's filtered velocity (for the friction model).
void IntentEstimator::Impl::joint_loads(double dt, const JointSignals& js, JointArray& load, JointArray& theta_raw) noexcept {
  const double v_alpha = ema_alpha(dt, 1.0 / (2.0 * kPi * cfg.detection.velocity_cutoff_hz));
  for (std::size_t j = 0; j < kN; ++j) {
    const JointState& s = js.joints[j];
    const JointModel& jm = cfg.joints[j];
    theta_raw[j] = s.sensed - s.commanded;
    // Current is unsigned: the deflection gives the sign (eq. 2). Within one dead zone (about an
    // encoder count) of zero the sign is uncertain and so is the load small: a soft sign
    // theta / dead_zone, clamped to +-1, makes the signed torque pass smoothly through zero
    // instead of jumping by twice the current there.
    const double dz = cfg.detection.sign_deadzone;
    sign[j] = dz > 0.0 ? std::clamp(theta_raw[j] / dz, -1.0, 1.0) : (theta_raw[j] >= 0.0 ? 1.0 : -1.0);
    load[j] = sign[j] * s.current * jm.torque_constant * jm.gear_ratio;  // tau_total
    if (dt > 0.0 && prev_sensed[j] == prev_sensed[j]) velocity[j] += v_alpha * ((s.sensed - prev_sensed[j]) / dt - velocity[j]);
    prev_sensed[j] = s.sensed;
  }
}

// The holding torque tau_m, the deflection offset and the calibrated pose: averaged while the
// person does not touch the robot; a calibration too noisy to trust is refused.
void IntentEstimator::Impl::calibrate(double now, const JointSignals& js, const JointArray& load,
                                      const JointArray& theta_raw) noexcept {
  if (!calibrating) return;
  if (cal_pending_start) {
    cal_pending_start = false;
    cal_end = now + cal_duration;
    cal_sum_load = {};
    cal_sum_theta = {};
    cal_sum_cmd = {};
    cal_sum_sq_knee = 0.0;
    cal_count = 0;
  }
  for (std::size_t j = 0; j < kN; ++j) {
    cal_sum_load[j] += load[j];
    cal_sum_theta[j] += theta_raw[j];
    cal_sum_cmd[j] += js.joints[j].commanded;
  }
  cal_sum_sq_knee += load[kKnee] * load[kKnee];
  ++cal_count;
  if (!(now >= cal_end - 1e-9 && cal_count >= 5)) return;
  const double n = static_cast<double>(cal_count);
  const double mean_knee = cal_sum_load[kKnee] / n;
  const double sd = std::sqrt(std::max(0.0, cal_sum_sq_knee / n - mean_knee * mean_knee));
  calibrating = false;
  if (sd > cfg.calibration_max_std) {
    raise(now, IntentEventType::calibration_failed, sd);
    if (!have_holding) {  // nothing to fall back on: try again
      calibrating = true;
      cal_pending_start = true;
    }
    return;
  }
  for (std::size_t j = 0; j < kN; ++j) {
    tau_m[j] = cal_sum_load[j] / n;
    theta_offset[j] = cal_sum_theta[j] / n;
    q_cal[j] = cal_sum_cmd[j] / n;
  }
  have_holding = true;
  pose_warned = false;
  reset_filters();
  pushing = false;
  above_since = below_since = -1.0;
  raise(now, IntentEventType::calibration_done, tau_m[kKnee]);
}

// Eq. 3: the external torque per joint (total minus friction minus holding) and the planar push
// at the contact from the profile's input joints; out.motion gets every joint's V_m.
IntentEstimator::Impl::PushEstimate IntentEstimator::Impl::estimate_push(double dt, const JointSignals& js,
                                                                         const JointArray& load, const JointArray& theta_raw,
                                                                         IntentOutput& out) noexcept {
  PushEstimate e;
  double fx_sum = 0.0, fy_sum = 0.0, wx = 0.0, wy = 0.0;
  JointArray theta_err{};
  for (std::size_t j = 0; j < kN; ++j) theta_err[j] = theta_raw[j] - theta_offset[j];
  // Gravity's moment grows with the tilt. The upper body above the hip tilts with both pitch
  // joints, so the hip pitch's share couples into the knee and the knee's error into the hip.
  // Beyond gravity_tilt_max the deflection is the push's, not the weight's (a saturated motor).
  const double tilt_max = cfg.detection.gravity_tilt_max;
  const auto weight_tilt = [tilt_max](double a) { return std::clamp(a, -tilt_max, tilt_max); };
  JointArray tilt{}, world{};
  for (std::size_t j = 0; j < kN; ++j) tilt[j] = weight_tilt(theta_err[j]);
  tilt[kHipPitch] = weight_tilt(theta_err[kKnee] + theta_err[kHipPitch]);
  for (std::size_t j = 0; j < kN; ++j) {
    const JointModel& jm = cfg.joints[j];
    const double tau_f = -jm.coulomb * std::tanh(velocity[j] / cfg.detection.friction_velocity) - jm.viscous * velocity[j];
    double tau_hold = tau_m[j] + jm.gravity_stiffness * tilt[j];
    if (j == kKnee) tau_hold += cfg.joints[kHipPitch].gravity_stiffness * weight_tilt(theta_err[kHipPitch]);
    const double tau_ext = tau_filter[j].step(load[j] - tau_f - tau_hold);
    out.motion[j] = {tau_ext, theta_filter[j].step(theta_err[j])};
    const JointInput& in = profile.inputs[j];
    if (!in.enabled) continue;
    if (have_holding && std::fabs(js.joints[j].commanded - q_cal[j]) > cfg.pose_tolerance) e.pose_moved = true;
    world[j] = in.gain * jm.sign * tau_ext;  // the external torque about the world axis
    const double force = world[j] / lever[j];
    if (lateral_joint(j)) {
      fy_sum += force;
      wy += 1.0;
    } else {
      fx_sum += force;
      wx += 1.0;
      e.forward_min = std::min(e.forward_min, force);
      e.forward_max = std::max(e.forward_max, force);
      e.forward_abs += std::fabs(force);
      ++e.forward_inputs;
    }
  }
  e.force = Vec2{wx > 0.0 ? fx_sum / wx : 0.0, wy > 0.0 ? fy_sum / wy : 0.0};
  // The lean: W_j = (z_c - z_j) F_x + L for both pitch joints (axes at x = 0; L = -x_c F_z, the
  // weight on the contact), so L = (l_knee W_hip - l_hip W_knee) / (l_knee - l_hip) whatever the
  // push. A lean changes slowly: L is low-passed (the joints' different servo transients and
  // the tremor stay out of it) and taken off both joints' torques before their forces are
  // averaged. Not while a joint is driven past what its motor holds: its torque is capped there.
  const bool saturated = std::fabs(theta_err[kKnee]) > tilt_max || std::fabs(theta_err[kHipPitch]) > tilt_max;
  if (cfg.detection.separate_lean && profile.inputs[kKnee].enabled && profile.inputs[kHipPitch].enabled && wx > 0.0) {
    const double lk = lever[kKnee], lh = lever[kHipPitch];
    if (!saturated && dt > 0.0) {
      const double lean = (lk * world[kHipPitch] - lh * world[kKnee]) / (lk - lh);
      lean_torque += ema_alpha(dt, cfg.detection.lean_time_constant) * (lean - lean_torque);
    }
    e.force.x = (fx_sum - lean_torque / lk - lean_torque / lh) / wx;
  }
  e.magnitude = norm(e.force);
  return e;
}

// The threshold K with hysteresis and debounce, both ways.
void IntentEstimator::Impl::detect(double now, double magnitude) noexcept {
  const DetectionConfig& d = cfg.detection;
  if (!pushing) {
    if (!(magnitude > threshold)) {
      above_since = -1.0;
      return;
    }
    if (above_since < 0.0) above_since = now;
    if (now - above_since >= d.on_debounce - 1e-9) {
      pushing = true;
      below_since = -1.0;
      raise(now, IntentEventType::push_started, magnitude);
    }
    return;
  }
  if (!(magnitude < (1.0 - d.hysteresis) * threshold)) {
    below_since = -1.0;
    return;
  }
  if (below_since < 0.0) below_since = now;
  if (now - below_since >= d.off_debounce - 1e-9) {
    pushing = false;
    above_since = -1.0;
    raise(now, IntentEventType::push_ended, magnitude);
  }
}

// Personalisation: the noise floor at rest and the push level while pushing set the threshold
// and the gain.
void IntentEstimator::Impl::personalise(double dt, double magnitude) noexcept {
  const AdaptationConfig& a = cfg.adaptation;
  if (pushing) {
    // A warm knee outranks personalisation (finding 6 over 7): the push level relaxes to at most
    // the reference, giving back the gain a hard push took, so the walk takes a lighter push.
    // Learning the hard push would lower the gain and the same walk would load the knee more.
    const double learned = thermal.state() == ThermalState::normal ? magnitude : std::min(magnitude, a.reference_force);
    push_level += ema_alpha(dt, a.time_constant) * (learned - push_level);
  } else if (magnitude < (1.0 - cfg.detection.hysteresis) * threshold) {
    noise_floor += ema_alpha(dt, a.noise_time_constant) * (magnitude - noise_floor);
  }
  threshold += ema_alpha(dt, a.time_constant) * (threshold_target() - threshold);
  gain_scale = personal_gain_target();
}

// The push in the person's frame (reversed for the front shoulders): forward and left after
// the dead band, forward without its backward part unless backward is on; the personal gain.
IntentEstimator::Impl::PersonPush IntentEstimator::Impl::person_push(const Vec2& force) const noexcept {
  const DetectionConfig& d = cfg.detection;
  PersonPush p;
  p.o = profile.reversed ? -1.0 : 1.0;
  const auto dead = [&](double v) { return v > d.deadband ? v - d.deadband : (v < -d.deadband ? v + d.deadband : 0.0); };
  p.forward = dead(p.o * force.x);
  p.left = dead(p.o * force.y);
  if (!profile.backward) p.forward = std::max(0.0, p.forward);
  p.gain = profile.adapt ? gain_scale : 1.0;
  return p;
}

// The patient's mapping (section 5): the person-frame push, east/west option, gains; scaled to
// the limits keeping the direction.
Twist2 IntentEstimator::Impl::twist(const Vec2& force) const noexcept {
  const PersonPush p = person_push(force);
  const double o = p.o, f_forward = p.forward, f_left = p.left, g = p.gain;
  Twist2 u;
  u.vx = o * profile.speed_gain * g * f_forward;
  if (profile.east_west == EastWest::rotation) {
    u.omega = profile.turn_gain * g * f_left;  // person's left -> counter-clockwise in either orientation
  } else {
    u.vy = o * profile.speed_gain * g * f_left;
  }
  const double sp = u.speed();
  double scale = 1.0;
  if (sp > cfg.limits.max_speed) scale = std::min(scale, cfg.limits.max_speed / sp);
  if (std::fabs(u.omega) > cfg.limits.max_omega) scale = std::min(scale, cfg.limits.max_omega / std::fabs(u.omega));
  return Twist2{u.vx * scale, u.vy * scale, u.omega * scale};
}

// The walk the push points to, as if east/west were translation: with east/west mapped to
// rotation, u_h has no sideways part, yet a person pushing the robot's side still asks to walk.
// Within the speed limit, keeping the direction.
Vec2 IntentEstimator::Impl::pushed_velocity(const Vec2& force) const noexcept {
  const PersonPush p = person_push(force);
  const double g = p.gain * profile.speed_gain;
  Vec2 v{p.o * g * p.forward, p.o * g * p.left};
  const double sp = norm(v);
  if (sp > cfg.limits.max_speed) v = v * (cfg.limits.max_speed / sp);
  return v;
}

// Strength over the threshold, weighed by the agreement of the forward joints.
double IntentEstimator::Impl::confidence(const PushEstimate& e, bool ready) const noexcept {
  const double h = cfg.detection.hysteresis;
  double conf = ready ? std::clamp((e.magnitude - (1.0 - h) * threshold) / std::max(threshold, 1e-6), 0.0, 1.0) : 0.0;
  if (e.forward_inputs >= 2 && e.forward_abs > 1e-9) {
    const double agreement = 1.0 - std::clamp((e.forward_max - e.forward_min) / (e.forward_abs + 1.0), 0.0, 1.0);
    conf *= 0.5 + 0.5 * agreement;
  }
  return conf;
}

IntentOutput IntentEstimator::Impl::update(double now, const JointSignals& js, const ContactSensors& cs) noexcept {
  IntentOutput out;
  current = &out;
  out.threshold = threshold;
  if (!inputs_valid(now, js, out)) {
    current = nullptr;
    return out;
  }
  const double dt = std::isfinite(last_now) ? now - last_now : cfg.sample_period;
  last_now = now;

  touch.update(now, cs, *this);
  thermal.update(now, dt, js, *this);
  JointArray load{}, theta_raw{};
  joint_loads(dt, js, load, theta_raw);
  calibrate(now, js, load, theta_raw);
  const PushEstimate push = estimate_push(dt, js, load, theta_raw, out);
  out.push_force = push.force;
  out.push_magnitude = push.magnitude;
  if (push.pose_moved && !pose_warned) {
    pose_warned = true;
    raise(now, IntentEventType::recalibration_needed, 0.0);
  }
  const bool ready = have_holding && !calibrating && !push.pose_moved;
  if (ready) detect(now, push.magnitude);
  if (ready && profile.adapt && dt > 0.0) personalise(dt, push.magnitude);
  if (pushing && ready && dt > 0.0) pushing_seconds += dt;
  const Twist2 u = twist(push.force);

  out.pushing = pushing && ready;
  out.locked = touch.locked();
  out.bumper_pressed = touch.bumper_pressed();
  out.latch_reset_asked = touch.latch_reset_asked();
  out.calibrating = calibrating;
  out.thermal = thermal.state();
  out.knee_temperature = thermal.temperature();
  out.ask_less_load = thermal.ask_less_load();
  out.confidence = confidence(push, ready);
  out.threshold = threshold;
  if (out.locked) {
    out.status = Status::locked;
  } else if (!out.pushing || u.is_zero()) {
    out.status = Status::idle;
  } else {
    out.status = Status::ok;
    out.u_h = u;
    out.pushed_velocity = pushed_velocity(push.force);
  }
  current = nullptr;
  return out;
}

}  // namespace walkmate::intent
