#include "blending/pose_clearance.hpp"

#include <cmath>
#include <limits>

namespace walkmate::blending {

namespace {
// Below this turn angle S, C and their derivatives come from their Taylor series (the closed
// forms divide by theta^2); the series' error there is below 1e-12.
constexpr double kSmallAngle = 0.05;

struct ArcTerms {
  double s, c, ds, dc;  // S(theta), C(theta) and their derivatives in theta
};

ArcTerms arc_terms(double t) {
  if (std::fabs(t) < kSmallAngle) {
    const double t2 = t * t;
    return {1.0 - t2 / 6.0 + t2 * t2 / 120.0, t / 2.0 - t * t2 / 24.0 + t * t2 * t2 / 720.0,
            -t / 3.0 + t * t2 / 30.0, 0.5 - t2 / 8.0 + t2 * t2 / 144.0};
  }
  const double sn = std::sin(t), cs = std::cos(t);
  return {sn / t, (1.0 - cs) / t, (t * cs - sn) / (t * t), (t * sn - (1.0 - cs)) / (t * t)};
}
}  // namespace

double support(const Vec2* vertices, int count, Vec2 n) noexcept {
  double best = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < count; ++i) best = std::fmax(best, dot(n, vertices[i]));
  return best;
}

double PoseRule::constraint(int i, const double x[3], double* grad) const noexcept {
  const double h = horizon, theta = x[2] / radius * h;
  const ArcTerms a = arc_terms(theta);
  const double sn = std::sin(theta), cs = std::cos(theta);
  const Vec2 q = vertices[i];
  const Vec2 rq{cs * q.x - sn * q.y, sn * q.x + cs * q.y};  // R(theta) q
  const Vec2 t{h * (a.s * x[0] - a.c * x[1]), h * (a.c * x[0] + a.s * x[1])};  // T M(theta) v
  if (grad != nullptr) {
    grad[0] = h * (a.s * n.x + a.c * n.y);
    grad[1] = h * (-a.c * n.x + a.s * n.y);
    // d/dtheta: R'(theta) q = perp(R q), and T M'(theta) v; theta = x2 T / r.
    const Vec2 drq{-rq.y, rq.x};
    const Vec2 dt{h * (a.ds * x[0] - a.dc * x[1]), h * (a.dc * x[0] + a.ds * x[1])};
    grad[2] = (dot(n, drq) + dot(n, dt)) * h / radius;
  }
  return dot(n, rq + t) - (plane - margin);
}

double PoseRule::max_violation(const double x[3]) const noexcept {
  double worst = -std::numeric_limits<double>::infinity();
  if (!active) return worst;
  for (int i = 0; i < count; ++i) {
    const double g = constraint(i, x, nullptr);
    if (!(g <= worst)) worst = g;  // NaN counts as a violation
  }
  return worst;
}

double PoseRule::predicted_clearance(const double x[3]) const noexcept {
  if (!active) return std::numeric_limits<double>::infinity();
  return margin - max_violation(x);
}

}  // namespace walkmate::blending
