#include "blending/slsqp_solver.hpp"

#include <nlopt.h>

#include <algorithm>
#include <cmath>

namespace walkmate::blending {

namespace {
// Every constraint slot is always present (unused ones are the constant -1 <= 0), so the
// constraint count never changes after configure() and nothing is re-added per call: the
// planar slots, then one per footprint vertex for the pose rule.
constexpr unsigned kPlanarConstraints = kMaxPlanes + kMaxDiscs;
constexpr unsigned kMaxConstraints = kPlanarConstraints + kMaxPoseVertices;
constexpr double kFreeBound = 10.0;  // m/s, far beyond any admissible speed
// Stop when a step moves the command less than this (m/s): a tenth of a millimetre per second
// is far below what the base can execute, and tighter steps mostly spend the evaluation budget.
constexpr double kStepTolerance = 1e-7;

struct CallData {
  const BlendProblem* problem = nullptr;
  int evaluations = 0;
};

double objective_cb(unsigned n, const double* x, double* grad, void* data) {
  auto* d = static_cast<CallData*>(data);
  ++d->evaluations;
  const BlendProblem& p = *d->problem;
  // Scaled so that the objective's Hessian is the identity, SLSQP's first quasi-Newton guess:
  // the first subproblem is then the blend itself (with the constraints linearised).
  const double scale = 1.0 / (2.0 * (1.0 + p.smoothing));
  if (grad != nullptr) {
    for (unsigned i = 0; i < n; ++i) {
      grad[i] = 2.0 * scale *
                (p.compliance * (x[i] - p.xh[i]) + (1.0 - p.compliance) * (x[i] - p.xc[i]) + p.smoothing * (x[i] - p.xp[i]));
    }
  }
  return scale * p.objective(x);
}

void constraints_cb(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  const BlendProblem& p = *static_cast<CallData*>(data)->problem;
  const PlanarSet& s = p.planar;
  if (grad != nullptr) std::fill(grad, grad + m * n, 0.0);
  const Vec2 v{x[0], x[1]};
  for (unsigned i = 0; i < m; ++i) {
    const int k = static_cast<int>(i);
    if (i >= kPlanarConstraints) {
      const int j = static_cast<int>(i - kPlanarConstraints);
      result[i] = p.pose.active && j < p.pose.count ? p.pose.constraint(j, x, grad != nullptr ? grad + i * n : nullptr)
                                                     : -1.0;
    } else if (k < s.plane_count) {
      const HalfPlane& h = s.planes[i];
      result[i] = dot(h.a, v) - h.b;
      if (grad != nullptr) {
        grad[i * n] = h.a.x;
        grad[i * n + 1] = h.a.y;
      }
    } else if (k >= kMaxPlanes && k - kMaxPlanes < s.disc_count) {
      // Smooth form |v - c|^2 - r^2 <= 0 (the norm is not differentiable at the centre).
      const Disc& c = s.discs[i - kMaxPlanes];
      const Vec2 r = v - c.centre;
      result[i] = squared_norm(r) - c.radius * c.radius;
      if (grad != nullptr) {
        grad[i * n] = 2.0 * r.x;
        grad[i * n + 1] = 2.0 * r.y;
      }
    } else {
      result[i] = -1.0;
    }
  }
}
}  // namespace

double BlendProblem::objective(const double x[3]) const noexcept {
  double f = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double eh = x[i] - xh[i], ec = x[i] - xc[i], ep = x[i] - xp[i];
    f += compliance * eh * eh + (1.0 - compliance) * ec * ec + smoothing * ep * ep;
  }
  return f;
}

struct SlsqpSolver::Impl {
  nlopt_opt opt = nullptr;
  CallData data;
  ~Impl() {
    if (opt != nullptr) nlopt_destroy(opt);
  }
};

SlsqpSolver::SlsqpSolver() : impl_(std::make_unique<Impl>()) {}
SlsqpSolver::~SlsqpSolver() = default;

bool SlsqpSolver::configure(int max_evaluations, double max_time_s, double constraint_tol, int pose_vertices) {
  if (impl_->opt != nullptr) nlopt_destroy(impl_->opt);
  impl_->opt = nullptr;
  if (pose_vertices < 0 || pose_vertices > kMaxPoseVertices) return false;
  impl_->opt = nlopt_create(NLOPT_LD_SLSQP, 3);
  nlopt_opt o = impl_->opt;
  if (o == nullptr) return false;
  const unsigned constraints = kPlanarConstraints + static_cast<unsigned>(pose_vertices);
  double tol[kMaxConstraints];
  std::fill(tol, tol + kMaxConstraints, constraint_tol);
  const double lo[3] = {-kFreeBound, -kFreeBound, -kFreeBound};
  const double hi[3] = {kFreeBound, kFreeBound, kFreeBound};
  return nlopt_set_min_objective(o, objective_cb, &impl_->data) == NLOPT_SUCCESS &&
         nlopt_add_inequality_mconstraint(o, constraints, constraints_cb, &impl_->data, tol) == NLOPT_SUCCESS &&
         nlopt_set_lower_bounds(o, lo) == NLOPT_SUCCESS && nlopt_set_upper_bounds(o, hi) == NLOPT_SUCCESS &&
         nlopt_set_maxeval(o, max_evaluations) == NLOPT_SUCCESS && nlopt_set_maxtime(o, max_time_s) == NLOPT_SUCCESS &&
         nlopt_set_xtol_abs1(o, kStepTolerance) == NLOPT_SUCCESS;
}

int SlsqpSolver::solve(const BlendProblem& p, double x[3], int& evaluations) noexcept {
  evaluations = 0;
  nlopt_opt o = impl_->opt;
  if (o == nullptr) return NLOPT_INVALID_ARGS;
  impl_->data.problem = &p;
  impl_->data.evaluations = 0;
  // Only the angular interval is a bound: the planar constraints are kept as constraints so
  // that NLopt's answer is judged exactly like the projection's.
  const double lo[3] = {-kFreeBound, -kFreeBound, p.x2_lo};
  const double hi[3] = {kFreeBound, kFreeBound, p.x2_hi};
  nlopt_set_lower_bounds(o, lo);
  nlopt_set_upper_bounds(o, hi);
  for (int i = 0; i < 3; ++i) x[i] = std::clamp(x[i], lo[i], hi[i]);  // SLSQP rejects x0 outside
  double f = 0.0;
  const nlopt_result r = nlopt_optimize(o, x, &f);
  evaluations = impl_->data.evaluations;
  return static_cast<int>(r);
}

bool slsqp_converged(int r) noexcept {
  return r == NLOPT_SUCCESS || r == NLOPT_STOPVAL_REACHED || r == NLOPT_FTOL_REACHED ||
         r == NLOPT_XTOL_REACHED;
}

}  // namespace walkmate::blending
