#pragma once
// The fields of the motion limits and the compliance law (see core/config_schema.hpp).
#include "core/config_schema.hpp"
#include "walkmate/core/compliance.hpp"
#include "walkmate/core/limits.hpp"

namespace walkmate {

template <class V>
void fields(V& v, MotionLimits& c) {
  using schema::above;
  v.number("max_speed", c.max_speed, above(0.0, 0.83), "m/s",
           "Planar speed: the clinical trial's 0.35 m/s (Pepper's API caps it at 0.55).");
  v.number("max_accel", c.max_accel, above(0.0, 3.0), "m/s^2", "Planar acceleration: the trial's 0.3 m/s^2.");
  v.number("max_omega", c.max_omega, above(0.0, 2.0), "rad/s", "Yaw rate: ALMotion's default.");
  v.number("max_alpha", c.max_alpha, above(0.0, 3.0), "rad/s^2", "Yaw acceleration: ALMotion's default.");
}

template <class V>
void fields(V& v, ComplianceParams& c) {
  using schema::above;
  using schema::finite;
  v.number("lower", c.lower, finite(), "", "A: compliance far inside obstacles (lower asymptote).");
  v.number("upper", c.upper, finite(), "", "K: compliance far from obstacles (upper asymptote when C = 1).");
  v.number("c", c.c, above(0.0), "", "C of eq. 4.");
  v.number("v", c.v, above(0.0), "", "v of eq. 4: which asymptote the growth is nearer to.");
  v.number("midpoint_m", c.midpoint_m, finite(), "m",
           "M: distance of the steepest fall, the study's 1 m (the pushed modes; follow mode uses "
           "follow.compliance_midpoint_m).");
  v.number("growth", c.growth, above(0.0), "1/m", "B: R_c = 0.95 at 1.5 m and 0.05 at 0.5 m with 6/m.");
  v.rule(c.upper >= c.lower, "upper", c.upper, "must be >= lower (K >= A)");
}

}  // namespace walkmate
