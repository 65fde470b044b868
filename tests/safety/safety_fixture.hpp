#pragma once
// A complete, valid StepInput for Pepper's default safety configuration at time `now`: every
// source stamped `now`, joint currents carrying a little noise (as a real shunt does).
#include <cmath>

#include "walkmate/control/step_io.hpp"
#include "walkmate/safety/safety_config.hpp"

namespace walkmate::test {

inline StepInput valid_input(double now, int cycle = 0) {
  StepInput in;
  in.now = now;
  in.map_T_base = stamped(now, Pose2{1.0, 2.0, 0.3});
  in.base_velocity = stamped(now, Twist2{0.1, 0.0, 0.0});
  for (int l = 0; l < 3; ++l) {
    LaserFrame f;
    f.beam_count = 15;
    for (int b = 0; b < 15; ++b) f.ranges[static_cast<std::size_t>(b)] = 2.0F;
    in.sensors.lasers[static_cast<std::size_t>(l)] = stamped(now, f);
  }
  for (int s = 0; s < 2; ++s) in.sensors.sonars[static_cast<std::size_t>(s)] = stamped(now, SonarReading{1.5F});
  in.sensors.contacts = stamped(now, ContactSensors{});
  JointSignals j;
  for (std::size_t i = 0; i < j.joints.size(); ++i) {
    j.joints[i].current = 0.5 + 0.01 * std::sin(0.7 * cycle + static_cast<double>(i));
    j.joints[i].sensed = 0.001 * std::cos(0.3 * cycle + static_cast<double>(i));
    j.joints[i].temperature = 40.0;
  }
  in.joints = stamped(now, j);
  in.person = stamped(now, PersonObservation{});
  return in;
}

}  // namespace walkmate::test
