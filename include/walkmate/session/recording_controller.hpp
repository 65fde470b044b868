#pragma once
// A Controller that runs another one and hands every cycle to a SessionRecorder, so a session
// is summarised from exactly what the controller was given and answered (the benchmark wraps
// its controllers in it; a robot's control loop can do the same).
#include "walkmate/control/controller.hpp"
#include "walkmate/session/session_recorder.hpp"

namespace walkmate::session {

class RecordingController final : public Controller {
 public:
  /// Both must outlive this object; the recorder must be configured.
  RecordingController(Controller& inner, SessionRecorder& recorder) noexcept : inner_(inner), recorder_(recorder) {}

  const char* name() const noexcept override { return inner_.name(); }
  void set_route(const std::vector<Vec2>& route) override { inner_.set_route(route); }
  Status step(const StepInput& in, StepOutput& out) noexcept override {
    const Status s = inner_.step(in, out);
    recorder_.record(in, out);
    return s;
  }

 private:
  Controller& inner_;
  SessionRecorder& recorder_;
};

}  // namespace walkmate::session
