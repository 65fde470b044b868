#pragma once
// Hand-made sessions for the recorder's tests: 50 Hz cycles whose state (speed along +x, push,
// R_c, status, ...) is set per time segment, with the pose integrated from the speed.
#include <cmath>

#include "walkmate/core/error.hpp"
#include "walkmate/session/session_recorder.hpp"

namespace walkmate::session::test {

struct Cycle {
  double speed = 0.0;  // m/s along +x (map and base frame: the robot heads +x)
  StepOutput out;
  double knee_c = 35.0;
  bool odometry = true;
};

class Sequence {
 public:
  explicit Sequence(SessionRecorder& r, double dt = 0.02) : rec_(r), dt_(dt) {}

  /// The first cycle at t = 0 (it covers no time).
  void begin(const Cycle& c) {
    k_ = 0;
    emit(c);
  }
  /// Cycles covering (from, to]: one per dt, the last at `to`.
  void run(double to, const Cycle& c, const intent::IntentOutput* intent = nullptr) {
    while (static_cast<double>(k_ + 1) * dt_ <= to + 1e-9) {
      ++k_;
      x_ += c.speed * dt_;
      emit(c, intent);
    }
  }
  /// Skips ahead without cycles (a paused recording), then one cycle at `at`.
  void jump(double at, const Cycle& c) {
    k_ = static_cast<long>(at / dt_ + 0.5);
    emit(c);
  }
  double x() const { return x_; }
  double t() const { return static_cast<double>(k_) * dt_; }

 private:
  void emit(const Cycle& c, const intent::IntentOutput* intent = nullptr) {
    StepInput in;
    in.now = static_cast<double>(k_) * dt_;
    in.map_T_base = stamped(in.now, Pose2{x_, 0.0, 0.0});
    if (c.odometry) in.base_velocity = stamped(in.now, Twist2{c.speed, 0.0, 0.0});
    JointSignals js;
    js[JointId::knee_pitch].temperature = c.knee_c;
    in.joints = stamped(in.now, js);
    rec_.record(in, c.out, intent);
  }

  SessionRecorder& rec_;
  double dt_;
  long k_ = 0;
  double x_ = 0.0;
};

inline Cycle still(Status s = Status::idle) {
  Cycle c;
  c.out.status = s;
  c.out.clearance_m = 2.0;
  return c;
}
inline Cycle walking(double speed, double force_n, Status s = Status::ok) {
  Cycle c;
  c.speed = speed;
  c.out.status = s;
  c.out.clearance_m = 2.0;
  c.out.intent = Twist2{speed, 0.0, 0.0};
  c.out.command = c.out.intent;
  c.out.push_force_n = force_n;
  c.out.intent_confidence = force_n > 0.0 ? 0.9 : 0.0;
  return c;
}

}  // namespace walkmate::session::test
