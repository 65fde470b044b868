#pragma once
// Planar geometry in SI units and REP-103 frames (x forward, y left, z up, yaw counter-clockwise
// from +x). Names carry their frames where it matters: map_T_base maps base coordinates into the
// map frame.
#include <cmath>

namespace walkmate {

inline constexpr double kPi = 3.14159265358979323846;

/// Wraps an angle into (-pi, pi].
inline double wrap_angle(double a) noexcept {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;
}

struct Vec2 {
  double x = 0.0;
  double y = 0.0;

  constexpr Vec2() = default;
  constexpr Vec2(double x_, double y_) : x(x_), y(y_) {}
  constexpr Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
  constexpr Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
  constexpr Vec2 operator-() const { return {-x, -y}; }
  constexpr Vec2 operator*(double s) const { return {x * s, y * s}; }
  constexpr Vec2 operator/(double s) const { return {x / s, y / s}; }
  Vec2& operator+=(Vec2 o) { x += o.x; y += o.y; return *this; }
  Vec2& operator-=(Vec2 o) { x -= o.x; y -= o.y; return *this; }
  Vec2& operator*=(double s) { x *= s; y *= s; return *this; }
  constexpr bool operator==(Vec2 o) const { return x == o.x && y == o.y; }
  constexpr bool operator!=(Vec2 o) const { return !(*this == o); }
};
inline constexpr Vec2 operator*(double s, Vec2 v) { return v * s; }
inline constexpr double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline constexpr double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double norm(Vec2 v) { return std::hypot(v.x, v.y); }
inline constexpr double squared_norm(Vec2 v) { return v.x * v.x + v.y * v.y; }
inline Vec2 rotate(Vec2 v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}
/// Unit vector of v, or (0, 0) when v is shorter than eps.
inline Vec2 normalized(Vec2 v, double eps = 1e-12) {
  const double n = norm(v);
  return n > eps ? v / n : Vec2{};
}
inline bool is_finite(Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }

/// A planar pose: position and heading. As a transform a_T_b it maps b coordinates into a.
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;

  constexpr Pose2() = default;
  constexpr Pose2(double x_, double y_, double yaw_) : x(x_), y(y_), yaw(yaw_) {}
  constexpr Vec2 position() const { return {x, y}; }
  /// Point given in this pose's frame, expressed in the parent frame.
  Vec2 transform(Vec2 p) const { return rotate(p, yaw) + position(); }
  /// Direction given in this pose's frame, expressed in the parent frame (no translation).
  Vec2 rotate_vector(Vec2 v) const { return rotate(v, yaw); }
  /// Point given in the parent frame, expressed in this pose's frame.
  Vec2 inverse_transform(Vec2 p) const { return rotate(p - position(), -yaw); }
  /// a_T_b * b_T_c = a_T_c.
  Pose2 operator*(const Pose2& b_T_c) const {
    const Vec2 p = transform(b_T_c.position());
    return {p.x, p.y, wrap_angle(yaw + b_T_c.yaw)};
  }
  Pose2 inverse() const {
    const Vec2 p = rotate(-position(), -yaw);
    return {p.x, p.y, wrap_angle(-yaw)};
  }
};
inline bool is_finite(const Pose2& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.yaw);
}

/// A planar velocity of the base, in the base frame: vx forward, vy left (m/s), omega
/// counter-clockwise (rad/s).
struct Twist2 {
  double vx = 0.0;
  double vy = 0.0;
  double omega = 0.0;

  constexpr Twist2() = default;
  constexpr Twist2(double vx_, double vy_, double omega_) : vx(vx_), vy(vy_), omega(omega_) {}
  constexpr Vec2 linear() const { return {vx, vy}; }
  double speed() const { return std::hypot(vx, vy); }
  constexpr bool is_zero() const { return vx == 0.0 && vy == 0.0 && omega == 0.0; }
};
inline bool is_finite(const Twist2& t) {
  return std::isfinite(t.vx) && std::isfinite(t.vy) && std::isfinite(t.omega);
}

/// Integrates a body-frame twist held for dt seconds (exact for constant twist).
inline Pose2 integrate(const Pose2& map_T_base, const Twist2& v, double dt) {
  const double dyaw = v.omega * dt;
  Vec2 d;
  if (std::fabs(dyaw) < 1e-9) {
    d = Vec2{v.vx, v.vy} * dt;
  } else {
    // Closed form of integrating a rotating body-frame velocity over the step.
    const double s = std::sin(dyaw) / v.omega, c = (1.0 - std::cos(dyaw)) / v.omega;
    d = {s * v.vx - c * v.vy, c * v.vx + s * v.vy};
  }
  const Vec2 p = map_T_base.transform(d);
  return {p.x, p.y, wrap_angle(map_T_base.yaw + dyaw)};
}

}  // namespace walkmate
