#include "walkmate/core/sensor_data.hpp"

namespace walkmate {

const char* to_string(JointId j) noexcept {
  switch (j) {
    case JointId::knee_pitch: return "KneePitch";
    case JointId::hip_pitch: return "HipPitch";
    case JointId::hip_roll: return "HipRoll";
    case JointId::head_yaw: return "HeadYaw";
    case JointId::head_pitch: return "HeadPitch";
    case JointId::count: break;
  }
  return "?";
}

}  // namespace walkmate
