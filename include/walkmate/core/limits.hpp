#pragma once
// Motion limits of the base. Defaults are the clinical trial's (docs/method.md section 4) and
// ALMotion's angular defaults (docs/pepper-platform.md section 2).
#include <string>

namespace walkmate {

struct MotionLimits {
  double max_speed = 0.35;      ///< planar speed (m/s); Pepper's API caps it at 0.55
  double max_accel = 0.3;       ///< planar acceleration (m/s^2)
  double max_omega = 1.0;       ///< yaw rate (rad/s)
  double max_alpha = 0.75;      ///< yaw acceleration (rad/s^2)
};

/// Empty when valid; else a message naming the field and value (fields as "limits.<name>").
std::string check(const MotionLimits& l);

}  // namespace walkmate
