#pragma once
// The two concepts every part of the product names: how the robot is used, and where the
// person's hands are. One enum each, for the controller, the scenario contract, the simulated
// body and the session summary alike (docs/scenarios.md `mode`, `user.contact`).
#include <cstdint>
#include <optional>
#include <string_view>

namespace walkmate {

/// The study's loops: assisted (the push blended with the corridor), non_assisted (the push,
/// limited, nothing else), follow (walking beside a person who does not push).
enum class ControlMode : std::uint8_t { assisted = 0, non_assisted, follow };
/// "assisted", "non_assisted", "follow": the names in the configuration and the scenarios.
constexpr const char* to_string(ControlMode m) noexcept {
  switch (m) {
    case ControlMode::assisted: return "assisted";
    case ControlMode::non_assisted: return "non_assisted";
    case ControlMode::follow: return "follow";
  }
  return "?";
}
std::optional<ControlMode> control_mode_from_string(std::string_view name) noexcept;

/// Where the person's hands are: the back (the base's front leads), the front shoulders (the
/// base's back leads) or the neck.
enum class ContactPoint : std::uint8_t { back = 0, front_shoulders, neck, count };
inline constexpr int kContactPointCount = static_cast<int>(ContactPoint::count);
/// "back", "front_shoulders", "neck".
constexpr const char* to_string(ContactPoint c) noexcept {
  switch (c) {
    case ContactPoint::back: return "back";
    case ContactPoint::front_shoulders: return "front_shoulders";
    case ContactPoint::neck: return "neck";
    case ContactPoint::count: break;
  }
  return "?";
}
std::optional<ContactPoint> contact_from_string(std::string_view name) noexcept;

}  // namespace walkmate
