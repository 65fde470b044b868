#pragma once
// The fields of the blend's configuration (see core/config_schema.hpp).
#include "core/config_schema.hpp"
#include "core/core_fields.hpp"
#include "walkmate/blending/blend_config.hpp"

namespace walkmate {

inline constexpr schema::Option<AccelMode> kAccelModeNames[] = {{"norm", AccelMode::norm},
                                                                {"per_axis", AccelMode::per_axis}};
inline constexpr schema::Option<BlendSolver> kBlendSolverNames[] = {{"exact", BlendSolver::exact},
                                                                    {"slsqp", BlendSolver::slsqp}};

template <class V>
void fields(V& v, BlendSettings& c) {
  using schema::in;
  v.number("smoothing_weight", c.smoothing_weight, in(0.0, 100.0), "", "w_s: weight of |u - u_prev|^2 (damps jerk).");
  v.number("angular_radius_m", c.angular_radius_m, in(0.001, 2.0), "m",
           "omega is weighted as omega * radius (a turn costs like the rim's speed).");
  v.number("horizon_s", c.horizon_s, in(0.001, 10.0), "s",
           "T: clearance prediction horizon; at least max_speed / max_accel, so that the clearance rule "
           "stays reachable when braking.");
  v.number("stop_leave_angle_rad", c.stop_leave_angle_rad, in(0.0, 1.5), "rad",
           "Inside the stop distance the command points at least this far off the obstacle's tangent, away "
           "from it (the pushed modes; follow mode uses follow.stop_leave_angle_rad).");
  v.choice("accel_mode", c.accel_mode, kAccelModeNames,
           "How max_accel bounds the change of the linear velocity: a disc (norm) or a box.");
  v.number("lateral_correction_mps", c.lateral_correction_mps, in(0.0, 0.2), "m/s",
           "With east/west mapped to turning, the robot may still slide this much sideways on its own to keep "
           "clear of a wall it passes.");
  v.choice("solver", c.solver, kBlendSolverNames,
           "exact: the closed-form active-set projection (allocation-free, linear clearance rule; the "
           "default); slsqp: also the rotation-aware clearance rule: where the exact answer breaks it "
           "NLopt's SLSQP solves the blend (one malloc per call), checked, the exact answer as fallback.");
  v.flag("rotation_clearance", c.rotation_clearance,
         "slsqp: keep the footprint at its predicted pose after horizon_s, rotation included, stop_distance_m "
         "clear of the nearest obstacle's plane.");
  v.integer("max_evaluations", c.max_evaluations, 1, 100000,
            "SLSQP's hard budget of objective evaluations (the cap that binds; beyond it: the exact fallback).");
  v.number("max_time_s", c.max_time_s, in(1e-6, 1.0), "s",
           "SLSQP's wall-clock safety net, far above what max_evaluations take (a clock limit would make "
           "simulated runs nondeterministic).");
  v.number("tolerance", c.tolerance, in(1e-15, 1e-3), "m/s", "Feasibility tolerance of the final check.");
}

/// The blend's whole configuration (standalone use and check()).
template <class V>
void fields(V& v, BlendConfig& c) {
  using schema::in;
  v.section("limits", "", [&](auto& s) { fields(s, c.limits); });
  v.section("compliance", "", [&](auto& s) { fields(s, c.compliance); });
  fields(v, static_cast<BlendSettings&>(c));
  // While the clearance rule is active its bound (d - d_stop) / T falls at v / T per second;
  // the deceleration limit can follow it only if max_speed / T <= max_accel.
  const double needed = c.limits.max_speed / c.limits.max_accel;
  v.rule(c.horizon_s >= needed, "horizon_s", c.horizon_s,
         "must be >= max_speed / max_accel = " + schema::format_number(needed) +
             " s so that the clearance rule stays reachable when braking");
  v.number("stop_distance_m", c.stop_distance_m, in(0.0, 2.0), "m", "No motion toward an obstacle closer than this.");
  v.flag("allow_backward", c.allow_backward, "Motion toward the person allowed.");
  v.flag("reversed", c.reversed, "The base drives reversed (the person pushes the front shoulders).");
  v.flag("allow_lateral", c.allow_lateral, "Sideways translation allowed.");
}

}  // namespace walkmate
