#pragma once
// What the intent estimator reports besides the twist: discrete events (the therapist's gestures,
// the bumper, heat, calibration) in a fixed ring buffer that never allocates.
#include <array>
#include <cstddef>
#include <cstdint>

namespace walkmate::intent {

enum class IntentEventType : std::uint8_t {
  push_started,        ///< the push passed the threshold K (value: force, N)
  push_ended,          ///< the push fell below the off level
  locked,              ///< the therapist locked motion (head front + rear held)
  unlocked,            ///< the therapist enabled motion
  bumper_pressed,      ///< a bumper was pressed (value: bumper index); the safety layer latches
  latch_reset_asked,   ///< the therapist asked to reset the bumper latch (triple tap on the head middle)
  thermal_warning,     ///< a leg joint is warm or heating fast (value: deg C)
  thermal_critical,    ///< Pepper's own protection is active (status >= 2)
  thermal_recovered,   ///< temperatures back below the warning
  reduce_load,         ///< the knee carries too much load: ask the person to lean less (value: A rms)
  load_normal,         ///< the knee load is back to normal
  calibration_done,    ///< holding torques calibrated (value: knee holding torque, N m)
  calibration_failed,  ///< someone touched during calibration: previous values kept (value: N m std)
  recalibration_needed,///< the commanded pose moved away from the calibrated one
  invalid_input,       ///< a joint signal or the time was invalid (the output is a stop)
};
const char* to_string(IntentEventType t) noexcept;

struct IntentEvent {
  double time = 0.0;
  IntentEventType type = IntentEventType::push_started;
  double value = 0.0;
};

/// A fixed-capacity ring: push() overwrites the oldest entry when full and counts it as dropped.
template <std::size_t N>
class EventRing {
 public:
  void push(const IntentEvent& e) noexcept {
    if (size_ == N) {
      head_ = (head_ + 1) % N;
      --size_;
      ++dropped_;
    }
    items_[(head_ + size_) % N] = e;
    ++size_;
  }
  /// Oldest first; false when empty.
  bool pop(IntentEvent& out) noexcept {
    if (size_ == 0) return false;
    out = items_[head_];
    head_ = (head_ + 1) % N;
    --size_;
    return true;
  }
  std::size_t size() const noexcept { return size_; }
  bool empty() const noexcept { return size_ == 0; }
  std::size_t dropped() const noexcept { return dropped_; }
  static constexpr std::size_t capacity() noexcept { return N; }
  void clear() noexcept { head_ = size_ = 0; }

 private:
  std::array<IntentEvent, N> items_{};
  std::size_t head_ = 0, size_ = 0, dropped_ = 0;
};

}  // namespace walkmate::intent
