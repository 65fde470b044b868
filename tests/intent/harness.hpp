#pragma once
// Drives the intent estimator with joint signals from the body model (the physical forward
// model), as the simulator does: the estimator never sees the force.
#include <functional>
#include <vector>

#include "walkmate/body/body_model.hpp"
#include "walkmate/intent/intent_estimator.hpp"

namespace walkmate::intent::test {


struct Harness {
  body::BodyModel robot;
  IntentEstimator est;
  IntentConfig config;
  PatientProfile profile;
  ContactSensors touch;
  double t = 0.0;
  double dt = 0.02;
  IntentOutput last;
  std::vector<IntentEvent> events;

  explicit Harness(const PatientProfile& p = {}, IntentConfig c = {}, std::uint64_t seed = 1, bool unlock = true)
      : robot([seed] {
          body::BodyModelConfig b;
          b.seed = seed;
          return b;
        }()),
        config(c),
        profile(p) {
    est.configure(config, profile);
    robot.settle(1.0);
    idle(config.calibration_duration + 0.1);  // calibration, nobody touching
    if (unlock) est.set_locked(false);
    drain();
  }

  body::Push push(Vec2 f, double lean = 0.0) const { return body::Push{profile.contact, f, lean, 0.0}; }

  const IntentOutput& step(const body::Push& p) {
    robot.step(dt, p);
    t += dt;
    last = est.update(t, robot.signals(), touch);
    drain();
    return last;
  }
  void idle(double seconds) {
    for (double s = 0.0; s < seconds - 1e-9; s += dt) step(body::Push{});
  }
  /// Holds a push for `seconds`; returns the outputs.
  std::vector<IntentOutput> hold(Vec2 f, double seconds, double lean = 0.0) {
    std::vector<IntentOutput> out;
    for (double s = 0.0; s < seconds - 1e-9; s += dt) out.push_back(step(push(f, lean)));
    return out;
  }
  void drain() {
    IntentEvent e;
    while (est.pop_event(e)) events.push_back(e);
  }
  bool saw(IntentEventType type) const {
    for (const auto& e : events)
      if (e.type == type) return true;
    return false;
  }
};

}  // namespace walkmate::intent::test
