#pragma once
// The blend: one small convex problem per 20 ms cycle that merges the person's push with the
// corridor's suggestion, weighted by the compliance law R_c(d) (docs/method.md section 2).
//
// Hard constraints (all in the base frame, v = (vx, vy)):
//   speed        |v| <= max_speed * speed_factor,  |omega| <= max_omega * speed_factor
//   acceleration |v - v_prev| <= max_accel dt (or per axis), |omega - omega_prev| <= max_alpha dt
//   obstacle     n . v <= max(R_c(d) * max(0, n . v_h), n . v_prev - max_accel dt)  (the
//                study's directional reduction: never toward the obstacle more than the person
//                asks, R_c(d) times less, reached as fast as the deceleration limit allows)
//   clearance    d + T (g . v) >= d_stop  (linearised with the clearance gradient g); when
//                d < d_stop already: n . v <= 0 (no motion toward the obstacle at all)
//   pose         (solver slsqp, with a footprint) the footprint at its predicted pose after T,
//                the command held along its arc, rotation included, keeps d_stop from the
//                nearest obstacle's plane (src/blending/pose_clearance.hpp)
//   backward     vx >= 0 when backward motion is switched off
//   lateral      vy = 0 when east/west is mapped to turning
//
// The exact solver: the objective's Hessian is 2 (1 + w_s) W with W = diag(1, 1, r^2), so
// without the pose rule the problem is the W-weighted projection of
//   u* = (R u_h + (1 - R) u_c + w_s u_prev) / (1 + w_s)
// onto a convex set that separates into a planar part (a disc, a disc or box, half-planes)
// and an interval for omega. The planar projection is solved exactly by enumerating the
// candidate active sets (at most two constraints are active in the plane).
//
// The pose rule couples omega with the plane (it is not convex), which the projection cannot
// express: NLopt's SLSQP solves it (analytic gradients, warm-started from the last command,
// max_evaluations as the binding cap). SLSQP's problem is the exact one plus the pose rule, so
// where the exact answer keeps the rule it is SLSQP's optimum too, and NLopt is not asked.
// nlopt_optimize mallocs once per call (its work arrays, freed before it returns): the only
// allocation of the step (BlendOutput::slsqp_called says when).
//
// SLSQP's answer is checked against every constraint. On failure or violation the fallback is
// the exact projection of the best candidate (u*), and if the constraint set is empty (e.g. an
// obstacle appeared inside the stop distance while the base moves toward it faster than one
// cycle can undo), a safe stop that decelerates at the acceleration limit.
#include <memory>
#include <string>

#include "walkmate/blending/blend_config.hpp"
#include "walkmate/control/step_io.hpp"
#include "walkmate/core/compliance.hpp"
#include "walkmate/core/geometry.hpp"
#include "walkmate/core/status.hpp"

namespace walkmate {

struct BlendInput {
  Twist2 intent;              ///< u_h: the person's intended motion (or the follow target's)
  Twist2 corridor;            ///< u_c: the corridor's suggested motion
  bool corridor_valid = false;///< false: u_c is "stand still" whatever `corridor` holds
  Twist2 previous;            ///< u_prev: the command of the previous cycle
  double dt = 0.02;           ///< cycle time (s), in (0, 1]
  /// d (m): exact footprint clearance; +inf when no obstacle is known. Negative = contact.
  double clearance_m = 1e9;
  Vec2 obstacle_direction;    ///< n: unit vector toward the nearest obstacle; (0,0) if unknown
  Vec2 clearance_gradient;    ///< g: d(d)/d(position), base frame (away from the obstacle);
                              ///< (0,0) means "use -n"
  double speed_factor = 1.0;  ///< guard factor in [0, 1] (thermal guard), scales the speed limits
  /// Follow mode's proxemic rule as a hard constraint: the command's component along this unit
  /// vector (base frame, toward the followed person) is at most keep_off_speed_mps. (0,0): none.
  /// Without it the blend's slide along an obstacle could carry the base toward the person.
  Vec2 keep_off_direction;
  double keep_off_speed_mps = 0.0;
};

struct BlendOutput {
  Twist2 command;             ///< within every limit (see Blender)
  Twist2 target;              ///< u*: the unconstrained minimiser of the blend objective
  double compliance = 1.0;    ///< R_c(d)
  ActiveConstraint active_constraint = ActiveConstraint::none;
  Fallback fallback = Fallback::none;
  int evaluations = 0;        ///< objective evaluations (SLSQP) or candidates tested (exact)
  bool slsqp_called = false;  ///< NLopt's SLSQP was asked this blend (nlopt_optimize's one malloc)
  double objective = 0.0;     ///< value of the blend objective at `command`
};

class Blender {
 public:
  Blender();
  ~Blender();
  Blender(Blender&&) noexcept;
  Blender& operator=(Blender&&) noexcept;
  Blender(const Blender&) = delete;
  Blender& operator=(const Blender&) = delete;

  /// Allocates the solver; returns check(config)'s message (and stays unconfigured) on error.
  std::string configure(const BlendConfig& config);
  bool configured() const noexcept;
  const BlendConfig& config() const noexcept;

  /// One blend. noexcept; allocates only inside nlopt_optimize (one malloc when slsqp_called).
  /// Returns
  ///   ok, limited (the guard's speed limit shaped the command), collision_predicted (no
  ///   command satisfies the clearance rules: safe stop), optimisation_failed (non-finite
  ///   input or no admissible command: safe stop), not_configured.
  Status blend(const BlendInput& in, BlendOutput& out) noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace walkmate
