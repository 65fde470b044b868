#pragma once
// The configuration tree's fields (see core/config_schema.hpp): the order and documentation of
// config/walkmate.yaml.
#include "blending/blend_fields.hpp"
#include "clearance/clearance_fields.hpp"
#include "control/control_fields.hpp"
#include "core/config_schema.hpp"
#include "core/core_fields.hpp"
#include "follow/follow_fields.hpp"
#include "intent/intent_fields.hpp"
#include "planning/planning_fields.hpp"
#include "safety/safety_fields.hpp"
#include "walkmate/controller/controller_config.hpp"

namespace walkmate {

inline constexpr schema::Option<ControlMode> kControlModeNames[] = {
    {to_string(ControlMode::assisted), ControlMode::assisted},
    {to_string(ControlMode::non_assisted), ControlMode::non_assisted},
    {to_string(ControlMode::follow), ControlMode::follow}};

template <class V>
void fields(V& v, SharedControllerConfig& c) {
  using schema::above;
  v.choice("mode", c.mode, kControlModeNames,
           "assisted: a command only while the push exceeds the threshold K, blended with the planner's "
           "corridor; non_assisted: the push within the limits, nothing else; follow: walk beside a crutch user.");
  v.section("compliance",
            "Compliance law (docs/method.md eq. 4): f(d) = A + (K - A) / (C + e^(-B (d - M)))^(1/v). With lower 0, "
            "upper 1, c 1, v 1 and midpoint_m 1 it is the study's R_c(d) = 1/(1+e^(-B(d-1))).",
            [&](auto& s) { fields(s, c.planner.compliance); });
  v.section("limits", "Motion limits of the base; every part of the controller keeps to these.",
            [&](auto& s) { fields(s, c.planner.limits); });
  v.section("control", "The control loop.", [&](auto& s) {
    fields(s, c.planner.control);
    s.rule(1.0 / c.planner.control.rate_hz <= c.safety.max_dt_s, "rate_hz", c.planner.control.rate_hz,
           "must be >= 1 / safety.max_dt_s (the cycle is the safety layer's nominal step)");
    s.flag("use_planner", c.use_planner, "false: no corridor planner (the corridor suggests the push's safe part).");
    s.flag("inline_planning", c.inline_planning,
           "Simulation only: plan on the step's thread at a fixed rate of step time (deterministic runs). "
           "Never on the robot: there the step must not block.");
    s.number("inline_planning_period_s", c.inline_planning_period_s, above(0.0, 10.0), "s",
             "inline_planning: the planning period in step time.");
  });
  v.text("sensor_layout", c.planner.sensor_layout,
         "The sensor layout file (relative to this file); empty = Pepper's built-in layout.");
  v.text("patient_profile", c.planner.patient_profile,
         "The patient's profile (input joints and gains, reversed orientation for front-shoulder pushing, "
         "backward motion, rotation or lateral for east/west; relative to this file); empty = the default.");
  v.section("footprint", "The base's shell, for the clearance and the planner.", [&](auto& s) { fields(s, c.footprint); });
  v.section("clearance", "The live clearance window (prior map plus laser, sonar and bumper hits).",
            [&](auto& s) { fields(s, c.clearance); });
  v.section("intent", "The intent estimator (joint signals -> the person's push).", [&](auto& s) { fields(s, c.intent); });
  v.section("blend", "The blend of the push and the corridor (R_c(d) weighted, hard limits and clearance rules).",
            [&](auto& s) { fields(s, c.blend); });
  v.section("safety", "The safety layer: freshness and validity of every input, frozen joints, heat.",
            [&](auto& s) { fields(s, c.safety); });
  v.section("planning", "The corridor planner (grid routes, then OMPL's RRTConnect).",
            [&](auto& s) { fields(s, c.planning); });
  v.section("follow", "Follow mode: leg detection, tracking, the followed person and the follow law.",
            [&](auto& s) { fields(s, c.follower); });
}

}  // namespace walkmate
