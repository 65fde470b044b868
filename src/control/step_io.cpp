#include "walkmate/control/step_io.hpp"

namespace walkmate {

const char* to_string(ActiveConstraint c) noexcept {
  switch (c) {
    case ActiveConstraint::none: return "none";
    case ActiveConstraint::speed: return "speed";
    case ActiveConstraint::acceleration: return "acceleration";
    case ActiveConstraint::obstacle_direction: return "obstacle_direction";
    case ActiveConstraint::clearance: return "clearance";
    case ActiveConstraint::backward: return "backward";
    case ActiveConstraint::lateral: return "lateral";
    case ActiveConstraint::stop: return "stop";
    case ActiveConstraint::stop_zone: return "stop_zone";
    case ActiveConstraint::proxemics: return "proxemics";
    case ActiveConstraint::approach: return "approach";
    case ActiveConstraint::blind_lead: return "blind_lead";
  }
  return "?";
}

const char* to_string(Fallback f) noexcept {
  switch (f) {
    case Fallback::none: return "none";
    case Fallback::projection: return "projection";
    case Fallback::safe_stop: return "safe_stop";
  }
  return "?";
}

}  // namespace walkmate
