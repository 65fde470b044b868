#pragma once
// The clearance rule on the footprint's predicted pose, rotation included: what the linear
// rule d + T (g . v) >= d_stop cannot say. The nearest obstacle is taken as the plane through
// its witness, normal n (base frame, toward it) at distance d from the footprint; the command
// (vx, vy, omega), held for the horizon T, carries the base along an arc to the pose exp(T u).
// Every footprint vertex at that pose must stay at least d_stop short of the plane:
//   n . (R(omega T) q_i + T M(omega T) v) <= (d + support(n)) - d_stop   for each vertex q_i
// with M(theta) = [[S, -C], [C, S]], S = sin(theta)/theta, C = (1 - cos(theta))/theta. One smooth
// constraint per vertex (their max, the footprint's support, has kinks). With omega = 0 the
// supporting vertex's constraint is the linear rule itself. Pepper's shell is not round: a turn
// beside a wall swings a corner toward it, and a forward push while turning curves into it.
#include <array>

#include "walkmate/core/geometry.hpp"

namespace walkmate::blending {

/// Footprint vertices the rule holds (Pepper's shell has 11).
inline constexpr int kMaxPoseVertices = 32;

struct PoseRule {
  bool active = false;
  Vec2 n;                  ///< unit, base frame, toward the obstacle
  double plane = 0.0;      ///< n . x of the obstacle's plane (base frame): support(n) + d
  double margin = 0.0;     ///< d_stop: the predicted clearance the rule keeps
  double horizon = 0.0;    ///< T (s)
  double radius = 1.0;     ///< r: the solver's third variable is r * omega
  const Vec2* vertices = nullptr;  ///< the footprint, base frame (the blender's configuration)
  int count = 0;

  /// Constraint i at the scaled command x = (vx, vy, r omega): n . q_i(T) - (plane - margin),
  /// <= 0 when vertex i keeps the margin. `grad` (3 values) receives its gradient when not null.
  double constraint(int i, const double x[3], double* grad) const noexcept;
  /// The predicted clearance: plane - max_i n . q_i(T) (m); +inf when the rule is off.
  double predicted_clearance(const double x[3]) const noexcept;
  /// The largest constraint value (<= 0: the rule holds); -inf when the rule is off.
  double max_violation(const double x[3]) const noexcept;
};

/// The support max_i n . q_i of the vertices in direction n.
double support(const Vec2* vertices, int count, Vec2 n) noexcept;

}  // namespace walkmate::blending
