#pragma once
// What the robot's sensors report in one control cycle, as plain fixed-capacity structs so that
// the control step never allocates. Geometry (sensor poses, beam directions, ranges) lives in
// the sensor layout configuration, not here: a laser frame is just ranges along known beams.
#include <array>
#include <cstdint>
#include <limits>

#include "walkmate/core/geometry.hpp"
#include "walkmate/core/stamped.hpp"

namespace walkmate {

inline constexpr int kMaxLasers = 4;
inline constexpr int kMaxBeamsPerLaser = 64;
inline constexpr int kMaxSonars = 4;
inline constexpr int kMaxInfrared = 4;
inline constexpr int kMaxBumpers = 4;

/// One laser's ranges (m) along the beams of its layout entry, beam 0 first. A range at or
/// beyond the sensor's max range (or +inf) means "no return"; NaN, negative or -inf values are
/// invalid and make the whole frame rejected.
struct LaserFrame {
  int beam_count = 0;
  std::array<float, kMaxBeamsPerLaser> ranges{};
};

/// A sonar's echo distance (m); at or beyond max range (or +inf) means no echo.
struct SonarReading {
  float range = std::numeric_limits<float>::infinity();
};

/// Binary contact-type sensors: bumpers, infrared spots, head touch sensors.
struct ContactSensors {
  std::array<bool, kMaxBumpers> bumpers{};    ///< per layout order (Pepper: front-left, front-right, back)
  std::array<bool, kMaxInfrared> infrared{};  ///< per layout order (Pepper: left, right)
  bool head_front = false;
  bool head_middle = false;
  bool head_rear = false;
};

/// The base sensors, each source stamped on its own (they run at different rates).
struct SensorFrame {
  std::array<Stamped<LaserFrame>, kMaxLasers> lasers{};
  std::array<Stamped<SonarReading>, kMaxSonars> sonars{};
  Stamped<ContactSensors> contacts{};
};

/// Pepper's joints whose signals carry the person's push (docs/method.md section 1).
enum class JointId : std::uint8_t { knee_pitch = 0, hip_pitch, hip_roll, head_yaw, head_pitch, count };
inline constexpr int kJointCount = static_cast<int>(JointId::count);
const char* to_string(JointId j) noexcept;

/// One joint as Pepper's ALMemory reports it: commanded and sensed angle (rad), motor current
/// (A, absolute value, as the shunt measures it), motor temperature (deg C) and its status 0..3.
struct JointState {
  double commanded = 0.0;
  double sensed = 0.0;
  double current = 0.0;
  double temperature = 30.0;
  int temperature_status = 0;
};

struct JointSignals {
  std::array<JointState, kJointCount> joints{};
  JointState& operator[](JointId j) { return joints[static_cast<std::size_t>(j)]; }
  const JointState& operator[](JointId j) const { return joints[static_cast<std::size_t>(j)]; }
};

/// A person seen by an external tracker (e.g. camera-based), in the map frame.
struct PersonObservation {
  Vec2 position;
  Vec2 velocity;
  double confidence = 1.0;
};

}  // namespace walkmate
