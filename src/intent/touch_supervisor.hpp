#pragma once
// The therapist's supervision through the head touch sensors and the bumpers (docs/method.md
// section 3): a deliberate gesture toggles the lock (front + rear held together >= lock_hold),
// a bumper press is reported, and a distinct gesture (three short taps on the middle sensor
// within triple_tap_window, front and rear untouched) asks to reset the bumper latch, which the
// safety layer holds (one latch: the estimator reports what it sees, safety decides). A brush
// across the head touches each sensor briefly and in turn, so it makes neither gesture.
#include <array>

#include "walkmate/core/sensor_data.hpp"
#include "walkmate/intent/intent_config.hpp"
#include "walkmate/intent/intent_events.hpp"

namespace walkmate::intent::detail {

class EventSink {
 public:
  virtual void raise(double now, IntentEventType type, double value) noexcept = 0;

 protected:
  ~EventSink() = default;
};

class TouchSupervisor {
 public:
  void configure(const SupervisionConfig& c) noexcept;
  void update(double now, const ContactSensors& s, EventSink& sink) noexcept;
  bool locked() const noexcept { return locked_; }
  /// A bumper is pressed now (the safety layer latches the stop; this only reports it).
  bool bumper_pressed() const noexcept { return bumper_down_; }
  /// The reset gesture was completed in the last update(), with no bumper pressed.
  bool latch_reset_asked() const noexcept { return reset_asked_; }
  void set_locked(double now, bool locked, EventSink& sink) noexcept;

 private:
  SupervisionConfig c_;
  bool locked_ = true;
  bool reset_asked_ = false;
  bool bumper_down_ = false;
  double both_since_ = -1.0;  // < 0: front and rear not held together
  bool both_fired_ = false;   // the hold toggled once; release before the next toggle
  double middle_since_ = -1.0;
  bool middle_spoiled_ = false;  // front or rear touched during this middle press
  std::array<double, 3> taps_{{-1e9, -1e9, -1e9}};  // end times of the last taps, oldest first
};

}  // namespace walkmate::intent::detail
