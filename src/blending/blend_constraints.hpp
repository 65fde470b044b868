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
/// the obstacle-direction, clearance and proxemic constraints are left out (used to tell
/// whether the obstacle rules alone made the problem infeasible).
void build_problem(const BlendConfig& c, const BlendInput& in, double R, bool with_obstacle_rules,
                   BlendProblem& p) noexcept;

/// Follow mode's proxemic plane is a comfort rule and yields to the obstacle rules: where both
/// cannot hold within the acceleration limits (an obstacle ahead, the person beside), its bound
/// is raised to the least motion toward the person that the other constraints leave (found by
/// bisection over exact projections, to 1/256 of the gap), instead of the whole blend falling
/// back to a stop along the old direction. No-op without that plane or when the set is feasible.
void yield_keep_off(PlanarSet& s, Vec2 target, double tol) noexcept;

/// The unconstrained minimiser x* of the blend objective.
void blend_target(const BlendProblem& p, double x[3]) noexcept;

/// Decelerates `previous` toward zero as fast as the acceleration limits allow in dt.
Twist2 safe_stop(const BlendConfig& c, const Twist2& previous, double dt) noexcept;

}  // namespace walkmate::blending
