#include "walkmate/blending/blender.hpp"

#include <algorithm>
#include <cmath>

#include "blending/blend_constraints.hpp"
#include "blending/planar_set.hpp"
#include "blending/slsqp_solver.hpp"

namespace walkmate {

using blending::BlendProblem;
using blending::Projection;

namespace {
// Used for the safe stop when the input's own dt is unusable: one nominal 50 Hz cycle.
constexpr double kNominalDt = 0.02;
}  // namespace

struct Blender::Impl {
  BlendConfig config;
  ComplianceLaw law;
  blending::SlsqpSolver slsqp;
  BlendProblem problem;    // preallocated scratch, rebuilt every cycle
  BlendProblem relaxed;    // the same without the obstacle rules (diagnosis only)

  // The safe stop, with the status saying whether the obstacle rules caused it.
  Status stop(const BlendInput& in, double dt, bool diagnose, BlendOutput& out) noexcept {
    const Twist2 prev = is_finite(in.previous) ? in.previous : Twist2{};
    out.command = blending::safe_stop(config, prev, dt);
    out.fallback = Fallback::safe_stop;
    out.active_constraint = ActiveConstraint::stop;
    if (!diagnose) return Status::optimisation_failed;
    blending::build_problem(config, in, out.compliance, false, relaxed);
    Projection p;
    const bool feasible_without_obstacles = blending::project(relaxed.planar, {0.0, 0.0}, config.tolerance, p) &&
                                            relaxed.x2_lo <= relaxed.x2_hi + config.tolerance;
    return feasible_without_obstacles ? Status::collision_predicted : Status::optimisation_failed;
  }
};

Blender::Blender() = default;
Blender::~Blender() = default;
Blender::Blender(Blender&&) noexcept = default;
Blender& Blender::operator=(Blender&&) noexcept = default;

std::string Blender::configure(const BlendConfig& config) {
  if (std::string problem = check(config); !problem.empty()) return problem;
  auto impl = std::make_unique<Impl>();
  impl->config = config;
  impl->law = ComplianceLaw(config.compliance);
  const int vertices = static_cast<int>(config.footprint.size());
  if (vertices > blending::kMaxPoseVertices) {
    return "blend.footprint: " + std::to_string(vertices) + " vertices, at most " +
           std::to_string(blending::kMaxPoseVertices);
  }
  const int pose_vertices = config.solver == BlendSolver::slsqp && config.rotation_clearance ? vertices : 0;
  if (!impl->slsqp.configure(config.max_evaluations, config.max_time_s, config.tolerance * 1e-2, pose_vertices)) {
    return "blend.solver = slsqp: NLopt could not create an LD_SLSQP optimiser";
  }
  impl_ = std::move(impl);
  return {};
}

bool Blender::configured() const noexcept { return impl_ != nullptr; }

const BlendConfig& Blender::config() const noexcept {
  static const BlendConfig defaults{};
  return impl_ ? impl_->config : defaults;
}

Status Blender::blend(const BlendInput& in, BlendOutput& out) noexcept {
  out = BlendOutput{};
  if (!impl_) {
    out.active_constraint = ActiveConstraint::stop;
    return Status::not_configured;
  }
  Impl& m = *impl_;
  const BlendConfig& c = m.config;
  if (!blending::valid_input(in)) {
    const bool dt_ok = std::isfinite(in.dt) && in.dt > 0.0 && in.dt <= 1.0;
    return m.stop(in, dt_ok ? in.dt : kNominalDt, false, out);
  }
  const double r = c.angular_radius_m, tol = c.tolerance;
  out.compliance = m.law.value(in.clearance_m);
  BlendProblem& p = m.problem;
  blending::build_problem(c, in, out.compliance, true, p);
  double target[3];
  blending::blend_target(p, target);
  blending::yield_keep_off(p.planar, {target[0], target[1]}, tol);
  out.target = {target[0], target[1], target[2] / r};

  // The angular part is an interval (separable from the plane); empty when omega_prev is
  // beyond a freshly reduced limit: then omega decelerates at max_alpha.
  bool angular_stop = false;
  double x2 = std::clamp(target[2], p.x2_lo, p.x2_hi);
  if (p.x2_lo > p.x2_hi) {
    angular_stop = true;
    x2 = r * blending::safe_stop(c, in.previous, in.dt).omega;
    p.x2_lo = p.x2_hi = x2;
  }

  // The exact projection of the best candidate u* (for this objective, the optimum itself):
  // the answer of the exact solver, SLSQP's start and fallback, and the diagnostics' source.
  Projection proj;
  const bool projected = blending::project(p.planar, {target[0], target[1]}, tol, proj);
  const double separate[3] = {proj.point.x, proj.point.y, x2};
  Vec2 v = proj.point;
  bool solved = false;
  // SLSQP's problem is the exact one plus the pose rule: where the exact optimum keeps the rule
  // it is SLSQP's optimum too (the optimum of a larger set, inside the smaller one), so NLopt is
  // asked only where the rule cuts it off (or the exact set is empty).
  if (c.solver == BlendSolver::slsqp && (!projected || p.pose.max_violation(separate) > tol)) {
    // Warm start: the last command (it kept the rule a cycle ago).
    double x[3] = {in.previous.vx, in.previous.vy, r * in.previous.omega};
    int evaluations = 0;
    const int result = m.slsqp.solve(p, x, evaluations);
    out.slsqp_called = true;
    out.evaluations = evaluations;
    // SLSQP can report success on an infeasible point: judge the answer ourselves.
    const Vec2 xs{x[0], x[1]};
    if (blending::slsqp_converged(result) && is_finite(xs) && std::isfinite(x[2]) &&
        p.planar.max_violation(xs) <= tol && x[2] >= p.x2_lo - tol && x[2] <= p.x2_hi + tol &&
        p.pose.max_violation(x) <= tol) {
      v = xs;
      x2 = std::clamp(x[2], p.x2_lo, p.x2_hi);
      solved = true;
    } else {
      out.fallback = Fallback::projection;
    }
  }
  if (!solved) {
    if (!projected) return m.stop(in, in.dt, true, out);
    out.evaluations += proj.candidates;
  }

  out.command = {v.x, v.y, x2 / r};
  // The more severe fallback is the one reported: the yaw rate is being stopped.
  if (angular_stop) out.fallback = Fallback::safe_stop;
  const double x[3] = {v.x, v.y, x2};
  out.objective = p.objective(x);

  // Diagnostics: the constraint with the largest multiplier, planar or angular.
  double lambda_lin = 0.0;
  ActiveConstraint lin = ActiveConstraint::none;
  // Where the pose rule moved SLSQP's answer off the exact one, the pose rule shaped the command.
  const bool pose_shaped = solved && projected && p.pose.max_violation(separate) > tol;
  if (projected) lin = blending::dominant_constraint(p.planar, {target[0], target[1]}, proj, lambda_lin);
  const double lambda_ang = std::fabs(target[2] - x2);
  ActiveConstraint ang = ActiveConstraint::none;
  if (angular_stop) {
    ang = ActiveConstraint::stop;
  } else if (lambda_ang > 0.0) {
    const double w0 = r * c.limits.max_omega * in.speed_factor;
    ang = std::fabs(std::fabs(x2) - w0) <= tol ? ActiveConstraint::speed : ActiveConstraint::acceleration;
  }
  out.active_constraint = pose_shaped ? ActiveConstraint::clearance : lambda_ang > lambda_lin ? ang : lin;
  if (out.active_constraint == ActiveConstraint::none && angular_stop) out.active_constraint = ang;
  if (angular_stop) return Status::limited;
  return in.speed_factor < 1.0 && out.active_constraint == ActiveConstraint::speed ? Status::limited : Status::ok;
}

}  // namespace walkmate
