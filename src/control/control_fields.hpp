#pragma once
// The fields of the control loop and of PlannerConfig (see core/config_schema.hpp).
#include "core/config_schema.hpp"
#include "core/core_fields.hpp"
#include "walkmate/control/planner_config.hpp"

namespace walkmate {

template <class V>
void fields(V& v, ControlLoopConfig& c) {
  using schema::in;
  v.number("rate_hz", c.rate_hz, in(1.0, 1000.0), "Hz", "The control cycle (Pepper's motion loop: 50 Hz).");
  v.number("stop_distance_m", c.stop_distance_m, in(0.0, 1.0), "m",
           "No motion toward an obstacle closer than this (ALMotion's tangential security distance).");
  v.number("stop_zone_time_s", c.stop_zone_time_s, in(0.0, 10.0), "s",
           "Stop zone ahead (after Nav2's collision monitor): unmapped obstacles within stop_distance + v T + "
           "braking stop the base until the lane is clear; 0 = off.");
  v.number("blind_lead_reaction_s", c.blind_lead_reaction_s, in(0.0, 10.0), "s",
           "Driving toward where no laser sees (the back, in reversed driving): the motion that way is held to "
           "what the sonar facing there can stop for, stop_distance + v T + braking within its echo; 0 = off.");
}

template <class V>
void fields(V& v, PlannerConfig& c) {
  v.section("compliance", "", [&](auto& s) { fields(s, c.compliance); });
  v.section("limits", "", [&](auto& s) { fields(s, c.limits); });
  v.section("control", "", [&](auto& s) { fields(s, c.control); });
  v.text("sensor_layout", c.sensor_layout, "");
  v.text("patient_profile", c.patient_profile, "");
}

}  // namespace walkmate
