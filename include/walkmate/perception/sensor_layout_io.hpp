#pragma once
// Reading a robot's sensor layout from YAML (config/pepper_sensors.yaml is Pepper's). Another
// robot is another file, not other code.
#include <string>

#include "walkmate/core/sensor_layout.hpp"

namespace walkmate {

/// Reads a sensor layout file strictly: unknown keys, wrong types and values outside their
/// range throw InputError naming the file, the dotted key (e.g. "lasers[1].range_max") and the
/// value; the result must also pass check(const SensorLayout&). Missing optional fields take the
/// defaults of LaserSpec/SonarSpec/InfraredSpec/BumperSpec. Angles are in radians, lengths in m.
///
/// Format:
///   band: {min_z: 0.0, max_z: 0.4}
///   lasers:   [{name, pose: {x, y, yaw}, height, beam_count, fov, range_min, range_max, rate_hz, noise_std}]
///   sonars:   [{name, pose, height, cone, range_min, range_max, rate_hz, noise_std}]
///   infrared: [{name, pose, height, range}]
///   bumpers:  [{name, pose, height}]
SensorLayout load_sensor_layout(const std::string& yaml_path);

}  // namespace walkmate
