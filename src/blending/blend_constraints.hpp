#pragma once
// Turns one cycle's blend input into the convex problem the solvers work on (scaled variables
// x = (vx, vy, r * omega)), and the safe stop used when that problem has no solution.
#include "blending/slsqp_solver.hpp"
#include "walkmate/blending/blend_config.hpp"
#include "walkmate/blending/blender.hpp"

namespace walkmate::blending {

/// True when every field the blend reads is usable (finite, dt in (0, 1], factor in [0, 1],
/// clearance not NaN and not -inf).
bool valid_input(const BlendInput& in) noexcept;

/// Fills p from a valid input. R is the compliance R_c(d). When `with_obstacle_rules` is false
/// the obstacle-direction and clearance constraints are left out (used to tell whether the
/// obstacle rules alone made the problem infeasible).
void build_problem(const BlendConfig& c, const BlendInput& in, double R, bool with_obstacle_rules,
                   BlendProblem& p) noexcept;

/// The unconstrained minimiser x* of the blend objective.
void blend_target(const BlendProblem& p, double x[3]) noexcept;

/// Decelerates `previous` toward zero as fast as the acceleration limits allow in dt.
Twist2 safe_stop(const BlendConfig& c, const Twist2& previous, double dt) noexcept;

}  // namespace walkmate::blending
