#include "walkmate/core/modes.hpp"

namespace walkmate {

const char* to_string(ControlMode m) noexcept {
  switch (m) {
    case ControlMode::assisted: return "assisted";
    case ControlMode::non_assisted: return "non_assisted";
    case ControlMode::follow: return "follow";
  }
  return "?";
}

std::optional<ControlMode> control_mode_from_string(std::string_view name) noexcept {
  for (ControlMode m : {ControlMode::assisted, ControlMode::non_assisted, ControlMode::follow})
    if (name == to_string(m)) return m;
  return std::nullopt;
}

const char* to_string(ContactPoint c) noexcept {
  switch (c) {
    case ContactPoint::back: return "back";
    case ContactPoint::front_shoulders: return "front_shoulders";
    case ContactPoint::neck: return "neck";
    case ContactPoint::count: break;
  }
  return "?";
}

std::optional<ContactPoint> contact_from_string(std::string_view name) noexcept {
  for (int i = 0; i < kContactPointCount; ++i) {
    const auto c = static_cast<ContactPoint>(i);
    if (name == to_string(c)) return c;
  }
  return std::nullopt;
}

}  // namespace walkmate
