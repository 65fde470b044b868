#pragma once
// Where the base sensors sit and what they see. Another robot is another layout (a YAML file,
// see perception's load_sensor_layout()), not other code. Poses are base_T_sensor in the base
// frame (base_footprint: on the floor under the knee axis, REP-103). Heights are above the floor.
#include <string>
#include <vector>

#include "walkmate/core/geometry.hpp"

namespace walkmate {

/// A planar laser with beam_count beams spread evenly over fov, counter-clockwise (beam 0 is the
/// right-most), each beam at the centre of its angular slice.
struct LaserSpec {
  std::string name;
  Pose2 base_T_sensor;
  double height_m = 0.034;
  int beam_count = 15;
  double fov_rad = 60.0 * kPi / 180.0;
  double range_min_m = 0.1;
  double range_max_m = 3.0;
  double rate_hz = 6.66;
  double noise_std_m = 0.02;  ///< range noise, used by the simulator and the sensor model

  /// Beam direction in the sensor frame (rad).
  double beam_angle(int i) const noexcept { return -0.5 * fov_rad + (i + 0.5) * fov_rad / beam_count; }
};

struct SonarSpec {
  std::string name;
  Pose2 base_T_sensor;
  double height_m = 0.23;
  double cone_rad = 60.0 * kPi / 180.0;
  double range_min_m = 0.15;
  double range_max_m = 2.5;
  double rate_hz = 10.0;
  double noise_std_m = 0.03;
};

/// A binary infrared spot: true when something is within range_m along its axis.
struct InfraredSpec {
  std::string name;
  Pose2 base_T_sensor;
  double height_m = 0.1;
  double range_m = 0.5;
};

/// A bumper: a contact switch at a point of the shell, facing base_T_sensor.yaw.
struct BumperSpec {
  std::string name;
  Pose2 base_T_sensor;
  double height_m = 0.07;
};

struct SensorLayout {
  std::vector<LaserSpec> lasers;
  std::vector<SonarSpec> sonars;
  std::vector<InfraredSpec> infrared;
  std::vector<BumperSpec> bumpers;
  double band_min_z_m = 0.0;   ///< the height band that matters for the base
  double band_max_z_m = 0.4;
};

/// Pepper's base sensors (docs/pepper-platform.md sections 3 and 4): three horizontal lasers of 15
/// segments over 60 degrees aimed at 0 and +-100.7 degrees, two sonars, two infrared spots,
/// three bumpers.
SensorLayout pepper_sensor_layout();

/// Empty when the layout is usable; else a message naming "sensors.<list>[i].<field> = value".
/// Limits: at most kMaxLasers lasers with at most kMaxBeamsPerLaser beams, kMaxSonars sonars,
/// kMaxInfrared infrared spots and kMaxBumpers bumpers (the step's fixed capacity).
std::string check(const SensorLayout& layout);

}  // namespace walkmate
