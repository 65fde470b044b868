#include "walkmate/intent/intent_events.hpp"

namespace walkmate::intent {

const char* to_string(IntentEventType t) noexcept {
  switch (t) {
    case IntentEventType::push_started: return "push_started";
    case IntentEventType::push_ended: return "push_ended";
    case IntentEventType::locked: return "locked";
    case IntentEventType::unlocked: return "unlocked";
    case IntentEventType::bumper_pressed: return "bumper_pressed";
    case IntentEventType::latch_reset_asked: return "latch_reset_asked";
    case IntentEventType::thermal_warning: return "thermal_warning";
    case IntentEventType::thermal_critical: return "thermal_critical";
    case IntentEventType::thermal_recovered: return "thermal_recovered";
    case IntentEventType::reduce_load: return "reduce_load";
    case IntentEventType::load_normal: return "load_normal";
    case IntentEventType::calibration_done: return "calibration_done";
    case IntentEventType::calibration_failed: return "calibration_failed";
    case IntentEventType::recalibration_needed: return "recalibration_needed";
    case IntentEventType::invalid_input: return "invalid_input";
  }
  return "?";
}

}  // namespace walkmate::intent
