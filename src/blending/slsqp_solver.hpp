#pragma once
// NLopt LD_SLSQP on the blend problem, with analytic gradients. The nlopt_opt is created once
// in configure() and reused; bounds and data change per call. NLopt stays in src/.
// Measured (tests/blending/test_allocation.cpp): nlopt_optimize with LD_SLSQP mallocs its work
// arrays on every call and frees them before it returns; nothing else here allocates per call.
#include <memory>

#include "blending/planar_set.hpp"
#include "blending/pose_clearance.hpp"

namespace walkmate::blending {

/// The blend objective in scaled variables x = (vx, vy, r * omega) (all m/s):
///   f(x) = R |x - xh|^2 + (1 - R) |x - xc|^2 + w |x - xp|^2
struct BlendProblem {
  double compliance = 1.0;
  double smoothing = 0.0;
  double xh[3]{}, xc[3]{}, xp[3]{};
  PlanarSet planar;           ///< constraints on (x0, x1)
  double x2_lo = 0.0, x2_hi = 0.0;  ///< the scaled angular interval
  PoseRule pose;              ///< couples (x0, x1, x2): SLSQP only (the exact solver separates them)

  double objective(const double x[3]) const noexcept;
};

class SlsqpSolver {
 public:
  SlsqpSolver();
  ~SlsqpSolver();
  SlsqpSolver(const SlsqpSolver&) = delete;
  SlsqpSolver& operator=(const SlsqpSolver&) = delete;

  /// Creates the optimiser with hard budgets, room for the pose rule on `pose_vertices`
  /// footprint vertices (0: none). False when NLopt refuses.
  bool configure(int max_evaluations, double max_time_s, double constraint_tol, int pose_vertices);

  /// Minimises from x (in: start, clamped to the bounds; out: NLopt's answer). Returns the
  /// nlopt_result as an int; `evaluations` counts objective calls.
  int solve(const BlendProblem& p, double x[3], int& evaluations) noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// NLopt results that mean "converged" (not a budget stop, not a failure).
bool slsqp_converged(int nlopt_result) noexcept;

}  // namespace walkmate::blending
