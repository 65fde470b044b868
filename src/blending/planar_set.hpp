#pragma once
// The planar (vx, vy) part of the blend's constraint set: half-planes a . v <= b and discs
// |v - c| <= r, each tagged with the constraint it stands for, and the exact Euclidean
// projection onto their intersection. Fixed capacity: no allocation.
#include <array>

#include "walkmate/control/step_io.hpp"
#include "walkmate/core/geometry.hpp"

namespace walkmate::blending {

struct HalfPlane {
  Vec2 a;      ///< unit outward normal
  double b = 0.0;
  ActiveConstraint kind = ActiveConstraint::none;
};

struct Disc {
  Vec2 centre;
  double radius = 0.0;  ///< >= 0 (0: a single point)
  ActiveConstraint kind = ActiveConstraint::none;
};

// obstacle, clearance (with the leave cone inside the stop distance: three), backward, lateral
// (two opposite half-planes), acceleration box (four), follow mode's proxemic plane.
inline constexpr int kMaxPlanes = 12;
// speed, acceleration (norm mode), "no linear motion" (inside the stop distance, direction
// unknown). build_problem() never adds more than these; an add beyond capacity is refused and
// makes the set report itself invalid (overflowed()), which the blender treats as a failure.
inline constexpr int kMaxDiscs = 3;

struct PlanarSet {
  std::array<HalfPlane, kMaxPlanes> planes{};
  std::array<Disc, kMaxDiscs> discs{};
  int plane_count = 0;
  int disc_count = 0;

  /// Adds a . v <= b; `a` need not be unit (it is normalised); ignored when a is ~zero.
  void add_plane(Vec2 a, double b, ActiveConstraint kind) noexcept;
  void add_disc(Vec2 centre, double radius, ActiveConstraint kind) noexcept;
  bool overflow = false;

  int size() const noexcept { return plane_count + disc_count; }
  /// The largest constraint violation at v (<= 0 inside).
  double max_violation(Vec2 v) const noexcept;
  /// Violation of constraint i (planes first, then discs).
  double violation(int i, Vec2 v) const noexcept;
  ActiveConstraint kind(int i) const noexcept;
  /// Outward unit normal of constraint i at boundary point v ((0,0) for a point disc).
  Vec2 normal(int i, Vec2 v) const noexcept;
};

struct Projection {
  Vec2 point;
  int first = -1;   ///< constraint indices defining the point (-1: none)
  int second = -1;
  int candidates = 0;  ///< candidate points tested
};

/// The exact projection of `target` onto the set (within tol). False when the set is empty
/// (no candidate point satisfies every constraint within tol).
bool project(const PlanarSet& set, Vec2 target, double tol, Projection& out) noexcept;

/// The constraint that shaped the projection most: the larger Lagrange multiplier of the
/// (at most two) defining constraints; none when the target was feasible. `lambda` receives
/// that multiplier (m/s, the length of target - point it accounts for).
ActiveConstraint dominant_constraint(const PlanarSet& set, Vec2 target, const Projection& p,
                                     double& lambda) noexcept;

}  // namespace walkmate::blending
