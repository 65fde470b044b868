#pragma once
// Configuration of the blend (shared control between the person's push and the corridor).
// The blend chooses u = (vx, vy, omega) in the base frame every cycle by minimising
//   R_c(d) |u - u_h|^2 + (1 - R_c(d)) |u - u_c|^2 + w_s |u - u_prev|^2
// with the angular part weighted by angular_radius_m^2 (omega * radius is a rim speed, m/s),
// subject to the hard constraints documented on Blender (blender.hpp).
#include <cstdint>
#include <string>
#include <vector>

#include "walkmate/core/compliance.hpp"
#include "walkmate/core/geometry.hpp"
#include "walkmate/core/limits.hpp"

namespace walkmate {

/// How the acceleration limit bounds the change of the linear velocity in one cycle.
enum class AccelMode : std::uint8_t {
  norm,      ///< |v - v_prev| <= max_accel * dt (a disc; the platform's planar limit)
  per_axis,  ///< |vx - vx_prev| and |vy - vy_prev| each <= max_accel * dt (a box)
};

/// Which solver computes the blend (see Blender). exact is the default: on the campaigns the
/// rotation-aware rule kept more clearance but lost more walks (follow mode falling behind).
enum class BlendSolver : std::uint8_t {
  /// closed-form active-set projection: allocation-free, deterministic cost; the linear
  /// clearance rule only (it separates omega from the plane)
  exact,
  /// the exact problem plus the rotation-aware pose rule (rotation_clearance): the exact answer
  /// where it keeps that rule, else NLopt LD_SLSQP (analytic gradients, warm-started from the
  /// last command), the exact answer as its fallback; nlopt_optimize mallocs once per call
  slsqp,
};

/// The blend's own settings (the controller's configuration tree holds these).
struct BlendSettings {
  double smoothing_weight = 0.2;  ///< w_s >= 0: weight of |u - u_prev|^2 (damps jerk)
  double angular_radius_m = 0.25; ///< > 0: omega is weighted as omega * radius (Pepper's
                                  ///< base radius, so a turn costs like the rim's speed)
  double horizon_s = 1.2;         ///< T > 0: clearance prediction horizon (s). When the rule
                                  ///< d + T (g . v) >= d_stop is active the admissible speed
                                  ///< toward the obstacle, (d - d_stop) / T, falls at v / T per
                                  ///< second; the base can follow that only if v / T <= max_accel,
                                  ///< so check() requires T >= max_speed / max_accel (1.17 s for
                                  ///< the trial's limits). Then the braking distance is covered too.
  /// Inside d_stop, the command must also point at least this far (rad, in [0, pi/2)) off the
  /// obstacle's tangent, away from it: 0 lets the base slide along it (the pushed mode: the
  /// person slides along a wall). The shared controller's follow mode uses its own value
  /// (FollowerConfig::stop_leave_angle_rad): a tangent is only tangent to the estimate, and
  /// Pepper's shell is not round.
  double stop_leave_angle_rad = 0.0;
  AccelMode accel_mode = AccelMode::norm;
  /// With allow_lateral false, the robot may still slide sideways this much on its own (m/s,
  /// >= 0, default 0: none) to keep clear of a wall it passes; the person's sideways push never
  /// translates the base (the intent maps it to turning). Without it a wall whose nearest point
  /// lies slightly ahead caps the forward speed near zero (the directional rule) in corridors.
  double lateral_correction_mps = 0.0;
  BlendSolver solver = BlendSolver::exact;
  /// slsqp: also keep the footprint at its predicted pose after horizon_s, rotation included,
  /// d_stop clear of the nearest obstacle's plane (BlendConfig::footprint; pose_clearance.hpp).
  bool rotation_clearance = true;
  int max_evaluations = 60;       ///< SLSQP hard budget (objective evaluations), >= 1: the cap
                                  ///< that binds (a run's result must not depend on the clock)
  double max_time_s = 0.005;      ///< SLSQP wall-clock safety net (s), > 0: far above what
                                  ///< max_evaluations take, so it binds only on a stalled machine
  double tolerance = 1e-9;        ///< feasibility tolerance (m/s) of the final check, > 0
};

/// The blend's whole configuration: its settings plus the quantities it shares with the rest of
/// the controller (limits, compliance, stop distance, the patient's options), which the shared
/// controller fills from the one place each is set.
struct BlendConfig : BlendSettings {
  MotionLimits limits{};          ///< speed/acceleration limits (the trial's by default)
  ComplianceParams compliance{};  ///< R_c(d), the study's eq. 5 with B = 6/m by default
  double stop_distance_m = 0.10;  ///< d_stop >= 0: no motion toward an obstacle closer than this
  bool allow_backward = true;     ///< false: no motion toward the person (finding 2): vx >= 0,
                                  ///< or vx <= 0 when `reversed`
  bool reversed = false;          ///< the person pushes the front shoulders: the base drives
                                  ///< reversed (finding 3), so "backward" is base +x
  bool allow_lateral = true;      ///< false: |vy| <= lateral_correction_mps (east/west mapped to
                                  ///< turning, finding 1)
  /// The footprint polygon (base frame, inflated) the rotation-aware rule predicts; empty: no
  /// such rule. At most 32 vertices. The shared controller fills it from its footprint.
  std::vector<Vec2> footprint;
};

/// Empty when valid; else "blend.<key> = value: rule" (limits.* and compliance.* as theirs).
std::string check(const BlendConfig& c);

}  // namespace walkmate
