#include "walkmate/core/modes.hpp"

namespace walkmate {

std::optional<ControlMode> control_mode_from_string(std::string_view name) noexcept {
  for (ControlMode m : {ControlMode::assisted, ControlMode::non_assisted, ControlMode::follow})
    if (name == to_string(m)) return m;
  return std::nullopt;
}

std::optional<ContactPoint> contact_from_string(std::string_view name) noexcept {
  for (int i = 0; i < kContactPointCount; ++i) {
    const auto c = static_cast<ContactPoint>(i);
    if (name == to_string(c)) return c;
  }
  return std::nullopt;
}

}  // namespace walkmate
