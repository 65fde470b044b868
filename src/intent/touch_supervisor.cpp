#include "intent/touch_supervisor.hpp"

namespace walkmate::intent::detail {

void TouchSupervisor::configure(const SupervisionConfig& c) noexcept {
  c_ = c;
  locked_ = c.start_locked;
  reset_asked_ = false;
  bumper_down_ = false;
  both_since_ = -1.0;
  both_fired_ = false;
  middle_since_ = -1.0;
  middle_spoiled_ = false;
  taps_ = {{-1e9, -1e9, -1e9}};
}

void TouchSupervisor::set_locked(double now, bool locked, EventSink& sink) noexcept {
  if (locked == locked_) return;
  locked_ = locked;
  sink.raise(now, locked ? IntentEventType::locked : IntentEventType::unlocked, 0.0);
}

void TouchSupervisor::update(double now, const ContactSensors& s, EventSink& sink) noexcept {
  // Bumper: reported on the press; the safety layer latches the stop.
  reset_asked_ = false;
  bool any = false;
  int which = -1;
  for (int i = 0; i < kMaxBumpers; ++i) {
    if (s.bumpers[static_cast<std::size_t>(i)]) {
      any = true;
      if (which < 0) which = i;
    }
  }
  if (any && !bumper_down_) sink.raise(now, IntentEventType::bumper_pressed, which);
  bumper_down_ = any;

  // Lock toggle: front and rear held together for lock_hold, once per hold.
  const bool both = s.head_front && s.head_rear;
  if (both) {
    if (both_since_ < 0.0) both_since_ = now;
    if (!both_fired_ && now - both_since_ >= c_.lock_hold) {
      both_fired_ = true;
      set_locked(now, !locked_, sink);
    }
  } else if (!s.head_front && !s.head_rear) {
    both_since_ = -1.0;
    both_fired_ = false;
  } else {
    both_since_ = -1.0;  // one finger lifted: the hold restarts, but a fired hold stays fired
  }

  // Reset: three short taps on the middle sensor alone.
  if (s.head_middle) {
    if (middle_since_ < 0.0) {
      middle_since_ = now;
      middle_spoiled_ = false;
    }
    if (s.head_front || s.head_rear) middle_spoiled_ = true;
  } else if (middle_since_ >= 0.0) {
    const double d = now - middle_since_;
    middle_since_ = -1.0;
    if (middle_spoiled_ || d < c_.tap_min || d > c_.tap_max) {
      taps_ = {{-1e9, -1e9, -1e9}};  // not a tap: the sequence starts over
    } else {
      taps_[0] = taps_[1];
      taps_[1] = taps_[2];
      taps_[2] = now;
      if (taps_[2] - taps_[0] <= c_.triple_tap_window) {
        taps_ = {{-1e9, -1e9, -1e9}};
        if (!bumper_down_) {
          reset_asked_ = true;
          sink.raise(now, IntentEventType::latch_reset_asked, 0.0);
        }
      }
    }
  }
}

}  // namespace walkmate::intent::detail
