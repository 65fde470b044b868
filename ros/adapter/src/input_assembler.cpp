#include "walkmate_ros/input_assembler.hpp"

#include <cmath>
#include <limits>

namespace walkmate::naoqi {

namespace {
constexpr double kNever = std::numeric_limits<double>::quiet_NaN();
constexpr std::int64_t kNsPerS = 1000000000;

bool heard_by(double first, double now) { return first == first && first <= now; }
}  // namespace

// --- StepClock ----------------------------------------------------------------------------------

StepClock::StepClock(double rate_hz) : period_ns_(static_cast<std::int64_t>(std::llround(1e9 / rate_hz))) {}

void StepClock::start(std::int64_t now_ns) noexcept {
  if (has_epoch_) return;
  epoch_ns_ = (now_ns / kNsPerS) * kNsPerS;
  has_epoch_ = true;
}

double StepClock::seconds(std::int64_t stamp_ns) const noexcept {
  const std::int64_t rel = stamp_ns - epoch_ns_;
  std::int64_t q = rel / period_ns_, r = rel % period_ns_;
  if (r < 0) {
    r += period_ns_;
    --q;
  }
  // The cycle part as the step's clock computes it (cycle * period), then the remainder.
  return cycle_time(q) + static_cast<double>(r) * 1e-9;
}

std::int64_t StepClock::cycle_at(std::int64_t t_ns) const noexcept {
  const std::int64_t rel = t_ns - epoch_ns_;
  std::int64_t q = rel / period_ns_;
  if (rel % period_ns_ < 0) --q;
  return q;
}

double StepClock::cycle_time(std::int64_t cycle) const noexcept {
  return static_cast<double>(cycle) * (static_cast<double>(period_ns_) * 1e-9);
}

// --- InputAssembler -----------------------------------------------------------------------------

InputAssembler::InputAssembler(SensorLayout layout, std::size_t capacity)
    : layout_(std::move(layout)), capacity_(capacity), measured_stamp_(kNever), command_stamp_(kNever),
      first_measured_(kNever), first_command_(kNever), first_odom_(kNever) {
  first_laser_.fill(kNever);
  first_sonar_.fill(kNever);
  for (std::size_t i = 0; i < layout_.lasers.size() && i < sensors_.lasers.size(); ++i) {
    sensors_.lasers[i].value.beam_count = layout_.lasers[i].beam_count;
  }
}

template <class T>
void InputAssembler::push(Queue<T>& q, double stamp, T value) {
  if (q.size() >= capacity_) {
    q.pop_front();
    ++dropped_;
  }
  q.push_back(Timed<T>{stamp, std::move(value)});
}

template <class T, class F>
void InputAssembler::drain(Queue<T>& q, double now, F&& apply) {
  while (!q.empty() && q.front().stamp <= now) {
    apply(q.front());
    q.pop_front();
  }
}

std::string InputAssembler::add_naoqi_scan(const LaserScanData& scan) {
  std::array<LaserFrame, kMaxLasers> frames{};
  std::array<bool, kMaxLasers> filled{};
  std::string error = lasers_from_naoqi_scan(scan, layout_, frames, filled);
  if (!error.empty()) return error;
  for (std::size_t l = 0; l < frames.size(); ++l) {
    if (!filled[l]) continue;
    if (!(first_laser_[l] == first_laser_[l])) first_laser_[l] = scan.stamp;
    push(laser_q_[l], scan.stamp, frames[l]);
  }
  return {};
}

std::string InputAssembler::add_laser_scan(int laser, const LaserScanData& scan) {
  if (laser < 0 || laser >= static_cast<int>(layout_.lasers.size()) || laser >= kMaxLasers) {
    return "laser " + std::to_string(laser) + ": not in the sensor layout";
  }
  LaserFrame frame;
  std::string error = laser_from_scan(scan, layout_.lasers[static_cast<std::size_t>(laser)], frame);
  if (!error.empty()) return error;
  const auto l = static_cast<std::size_t>(laser);
  if (!(first_laser_[l] == first_laser_[l])) first_laser_[l] = scan.stamp;
  push(laser_q_[l], scan.stamp, frame);
  return {};
}

std::string InputAssembler::add_sonar(int sonar, const RangeData& range) {
  if (sonar < 0 || sonar >= static_cast<int>(layout_.sonars.size()) || sonar >= kMaxSonars) {
    return "sonar " + std::to_string(sonar) + ": not in the sensor layout";
  }
  SonarReading reading;
  std::string error = sonar_from_range(range, reading);
  if (!error.empty()) return error;
  const auto s = static_cast<std::size_t>(sonar);
  if (!(first_sonar_[s] == first_sonar_[s])) first_sonar_[s] = range.stamp;
  push(sonar_q_[s], range.stamp, reading);
  return {};
}

std::string InputAssembler::add_infrared(int spot, const RangeData& range) {
  if (spot < 0 || spot >= static_cast<int>(layout_.infrared.size()) || spot >= kMaxInfrared) {
    return "infrared " + std::to_string(spot) + ": not in the sensor layout";
  }
  bool detected = false;
  std::string error = infrared_from_range(range, detected);
  if (!error.empty()) return error;
  push(touch_q_, range.stamp, Touch{true, spot, TouchEvent{}, detected});
  return {};
}

std::string InputAssembler::add_joint_states(const JointStateData& msg) {
  JointSignals js;
  std::string error = apply_joint_states(msg, js);
  if (!error.empty()) return error;
  JointMeasurement m;
  for (std::size_t j = 0; j < static_cast<std::size_t>(kJointCount); ++j) {
    m.sensed[j] = js.joints[j].sensed;
    m.current[j] = js.joints[j].current;
  }
  if (!(first_measured_ == first_measured_)) first_measured_ = msg.stamp;
  push(measured_q_, msg.stamp, m);
  return {};
}

std::string InputAssembler::add_joint_commands(const JointStateData& msg) {
  JointSignals js;
  std::string error = apply_joint_commands(msg, js);
  if (!error.empty()) return error;
  JointCommand c;
  for (std::size_t j = 0; j < static_cast<std::size_t>(kJointCount); ++j) c.commanded[j] = js.joints[j].commanded;
  if (!(first_command_ == first_command_)) first_command_ = msg.stamp;
  push(command_q_, msg.stamp, c);
  return {};
}

std::string InputAssembler::add_joint_diagnostics(double stamp, const std::vector<JointDiagnosticData>& statuses) {
  // The thermal state builds on the newest queued one, so that a status naming only some
  // joints leaves the others as they were.
  JointSignals js = thermal_q_.empty() ? joints_.value : thermal_q_.back().value;
  std::string error = apply_joint_diagnostics(statuses, js);
  if (!error.empty()) return error;
  push(thermal_q_, stamp, js);
  return {};
}

std::string InputAssembler::add_odometry(const OdometryData& odom) {
  std::string error = check_odometry(odom);
  if (!error.empty()) return error;
  if (!(first_odom_ == first_odom_)) first_odom_ = odom.stamp;
  push(odom_q_, odom.stamp, odom);
  return {};
}

std::string InputAssembler::add_touch(double stamp, const TouchEvent& event) {
  ContactSensors probe;
  std::string error = apply_touch_event(event, layout_, probe);
  if (!error.empty()) return error;
  push(touch_q_, stamp, Touch{false, 0, event, false});
  return {};
}

void InputAssembler::add_person(double stamp, const PersonObservation& person) { push(person_q_, stamp, person); }

void InputAssembler::assemble(double now, const Pose2& map_T_odom, bool have_localisation, StepInput& in) {
  for (std::size_t l = 0; l < laser_q_.size(); ++l) {
    drain(laser_q_[l], now, [&](const Timed<LaserFrame>& m) { sensors_.lasers[l] = Stamped<LaserFrame>{m.stamp, m.value}; });
  }
  for (std::size_t s = 0; s < sonar_q_.size(); ++s) {
    drain(sonar_q_[s], now, [&](const Timed<SonarReading>& m) { sensors_.sonars[s] = Stamped<SonarReading>{m.stamp, m.value}; });
  }
  drain(measured_q_, now, [&](const Timed<JointMeasurement>& m) {
    for (std::size_t j = 0; j < static_cast<std::size_t>(kJointCount); ++j) {
      joints_.value.joints[j].sensed = m.value.sensed[j];
      joints_.value.joints[j].current = m.value.current[j];
    }
    measured_stamp_ = m.stamp;
  });
  drain(command_q_, now, [&](const Timed<JointCommand>& m) {
    for (std::size_t j = 0; j < static_cast<std::size_t>(kJointCount); ++j) joints_.value.joints[j].commanded = m.value.commanded[j];
    command_stamp_ = m.stamp;
  });
  drain(thermal_q_, now, [&](const Timed<JointSignals>& m) {
    for (std::size_t j = 0; j < static_cast<std::size_t>(kJointCount); ++j) {
      joints_.value.joints[j].temperature = m.value.joints[j].temperature;
      joints_.value.joints[j].temperature_status = m.value.joints[j].temperature_status;
    }
  });
  drain(odom_q_, now, [&](const Timed<OdometryData>& m) { odom_ = Stamped<OdometryData>{m.stamp, m.value}; });
  drain(touch_q_, now, [&](const Timed<Touch>& m) {
    if (m.value.infrared) {
      contacts_.infrared[static_cast<std::size_t>(m.value.index)] = m.value.detected;
    } else {
      apply_touch_event(m.value.event, layout_, contacts_);
    }
  });
  drain(person_q_, now, [&](const Timed<PersonObservation>& m) { person_ = Stamped<PersonObservation>{m.stamp, m.value}; });

  joints_.stamp = std::fmin(measured_stamp_, command_stamp_);
  if (!(measured_stamp_ == measured_stamp_) || !(command_stamp_ == command_stamp_)) joints_.stamp = kNever;
  sensors_.contacts = Stamped<ContactSensors>{measured_stamp_, contacts_};

  in.now = now;
  in.sensors = sensors_;
  in.joints = joints_;
  in.person = person_;
  if (have_localisation && odom_.received()) {
    // An identity localisation (odom is the map) passes the pose through bit for bit: composing
    // would re-wrap the yaw, which moves its last bits.
    const bool identity = map_T_odom.x == 0.0 && map_T_odom.y == 0.0 && map_T_odom.yaw == 0.0;
    in.map_T_base = Stamped<Pose2>{odom_.stamp, identity ? odom_.value.odom_T_base : map_T_odom * odom_.value.odom_T_base};
    in.base_velocity = Stamped<Twist2>{odom_.stamp, odom_.value.twist};
  } else {
    in.map_T_base = Stamped<Pose2>{};
    in.base_velocity = Stamped<Twist2>{};
  }
}

std::string InputAssembler::missing(double now) const {
  std::string m;
  auto note = [&m](const std::string& name) { m += (m.empty() ? "" : ", ") + name; };
  for (std::size_t l = 0; l < layout_.lasers.size() && l < first_laser_.size(); ++l) {
    if (!heard_by(first_laser_[l], now)) note(layout_.lasers[l].name);
  }
  for (std::size_t s = 0; s < layout_.sonars.size() && s < first_sonar_.size(); ++s) {
    if (!heard_by(first_sonar_[s], now)) note(layout_.sonars[s].name);
  }
  if (!heard_by(first_measured_, now)) note("joint_states");
  if (!heard_by(first_command_, now)) note("joint_commands");
  if (!heard_by(first_odom_, now)) note("odom");
  return m;
}

}  // namespace walkmate::naoqi
