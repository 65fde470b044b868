#pragma once
// The fields of the safety layer's configuration (see core/config_schema.hpp).
#include <string>

#include "core/config_schema.hpp"
#include "core/core_fields.hpp"
#include "walkmate/safety/safety_config.hpp"

namespace walkmate {

template <class V>
void fields(V& v, SourceTimeouts& c) {
  using schema::in;
  v.number("odometry_s", c.odometry_s, in(0.001, 10.0), "s",
           "Odometry older than this (or never received, or stamped in the future) is stale: the robot stops.");
  v.number("laser_s", c.laser_s, in(0.001, 10.0), "s", "A laser frame likewise (Pepper's lasers: 6.66 Hz).");
  v.number("sonar_s", c.sonar_s, in(0.001, 10.0), "s", "A sonar echo likewise (about 10 Hz).");
  v.number("joints_s", c.joints_s, in(0.001, 10.0), "s", "The joint signals likewise (50 Hz).");
  v.number("touch_s", c.touch_s, in(0.001, 10.0), "s", "The touch sensors likewise.");
  v.number("person_s", c.person_s, in(0.001, 10.0), "s", "The external person pose, when require_person.");
}

template <class V>
void fields(V& v, ThermalConfig& c) {
  using schema::in;
  v.flags("guarded", c.guarded, "Guarded joints by JointId (knee pitch, hip pitch, hip roll, head yaw, head pitch).");
  v.number("warn_c", c.warn_c, in(0.0, 200.0), "deg C", "The speed factor starts falling above this temperature.");
  v.number("stop_c", c.stop_c, in(0.0, 200.0), "deg C", "thermal_stop at or above this temperature.");
  v.rule(c.stop_c > c.warn_c, "stop_c", c.stop_c, "must be > warn_c");
  v.number("hysteresis_c", c.hysteresis_c, in(0.0, 200.0), "deg C",
           "The stop holds until every guarded joint is below stop_c - this.");
  v.rule(c.hysteresis_c <= c.stop_c - c.warn_c, "hysteresis_c", c.hysteresis_c, "must be in [0, stop_c - warn_c]");
  v.number("min_factor", c.min_factor, in(0.0, 1.0), "", "Speed factor just below stop_c (linear from 1 at warn_c).");
  v.numbers("status_factor", c.status_factor, in(0.0, 1.0), "",
            "Speed factor per ALMemory temperature status 0..3; 0 means thermal_stop.");
}

template <class V>
void fields(V& v, JointRange& c, schema::Range r, const char* unit) {
  v.number("lower", c.lower, r, unit, "");
  v.number("upper", c.upper, r, unit, "");
  v.rule(c.lower < c.upper, "lower", c.lower, "must be < upper");
}

template <class V>
void fields(V& v, SafetySettings& c) {
  using schema::in;
  v.section("timeouts", "Freshness of every source (about three missed updates at Pepper's rates).",
            [&](auto& s) { fields(s, c.timeouts); });
  v.flag("require_person", c.require_person, "The external person pose must be fresh (follow mode).");
  v.number("max_plausible_speed", c.max_plausible_speed, in(0.1, 10.0), "m/s", "Odometry faster than this is invalid.");
  v.number("max_plausible_omega", c.max_plausible_omega, in(0.1, 20.0), "rad/s",
           "An odometry yaw rate above this is invalid.");
  v.section("joint_angles", "Joint angle ranges: Pepper's URDF limits (docs/pepper-platform.md section 5).", [&](auto& s) {
    for (int j = 0; j < kJointCount; ++j) {
      s.section(to_string(static_cast<JointId>(j)), "",
                [&](auto& sj) { fields(sj, c.joint_angles[static_cast<std::size_t>(j)], schema::in(-7.0, 7.0), "rad"); });
    }
  });
  v.number("angle_margin_rad", c.angle_margin_rad, in(0.0, 1.0), "rad", "Encoder overshoot allowed beyond the URDF limits.");
  v.number("max_current_a", c.max_current_a, in(0.1, 100.0), "A", "A joint current above this is invalid: above every leg motor's current at its torque limit "
           "(the knee: 12.8 A), which a strong push reaches.");
  v.section("temperature_c", "Plausible motor temperatures.",
            [&](auto& s) { fields(s, c.temperature_c, schema::in(-100.0, 300.0), "deg C"); });
  v.number("frozen_after_s", c.frozen_after_s, in(0.05, 60.0), "s",
           "A watched joint whose angle and current repeat bit for bit this long is frozen.");
  v.flags("frozen_watch", c.frozen_watch, "Joints watched for freezing, by JointId (the legs are held stiff).");
  v.section("thermal", "The thermal guard on the leg joints (finding 6: the knee overheated).",
            [&](auto& s) { fields(s, c.thermal); });
  v.number("max_dt_s", c.max_dt_s, in(0.001, 1.0), "s", "The stop decelerates over at most this per step.");
}

/// The safety layer's whole configuration (standalone use and check()).
template <class V>
void fields(V& v, SafetyConfig& c) {
  using schema::in;
  v.section("limits", "", [&](auto& s) { fields(s, c.limits); });
  fields(v, static_cast<SafetySettings&>(c));
  for (std::size_t i = 0; i < c.laser_beams.size(); ++i) {
    v.rule(c.laser_beams[i] >= 0 && c.laser_beams[i] <= kMaxBeamsPerLaser, "laser_beams[" + std::to_string(i) + "]",
           c.laser_beams[i], "must be in [0, " + std::to_string(kMaxBeamsPerLaser) + "]");
  }
  v.integer("sonar_count", c.sonar_count, 0, kMaxSonars, "Sonars in use.");
  v.number("stop_distance_m", c.stop_distance_m, in(0.0, 2.0), "m", "Closer than this, motion toward the obstacle stops.");
  v.number("nominal_dt_s", c.nominal_dt_s, in(0.001, 1.0), "s", "Used when the clock cannot be trusted.");
  v.rule(c.nominal_dt_s <= c.max_dt_s, "nominal_dt_s", c.nominal_dt_s, "must be <= max_dt_s");
}

}  // namespace walkmate
