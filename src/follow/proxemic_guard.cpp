#include "walkmate/follow/proxemic_guard.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace walkmate {

namespace {

// Inside the proxemic minimum already, the half-plane asks to be out again within this time
// (s): a step's worth would ask for more speed than the base has.
constexpr double kRecoverS = 1.0;
// A velocity changed by less than this (m/s) counts as kept (rounding in the linear program).
constexpr double kKeptMps = 0.01;
constexpr double kEps = 1e-9;
// A person walks at the robot when their velocity toward it is at least this (m/s): a slow
// crutch user's pace is 0.2.
constexpr double kApproachingMps = 0.1;

// Admissible velocities v lie on the left of the directed line: cross(direction, point - v) <= 0.
struct Line {
  Vec2 point;
  Vec2 direction;  // unit
};
using Lines = std::array<Line, ProxemicGuard::kMaxPeople + 1>;  // the people and the wall

Line keep_off_line(const KeepOff& k) noexcept {
  const Vec2 n = normalized(k.toward);
  return Line{n * k.allowed_mps, Vec2{-n.y, n.x}};
}

// The ORCA half-plane of one person for a robot that takes the whole avoidance on itself.
// other_side: pass the person on the other side than the relative velocity points to (only
// where the meeting is decided by the cone's legs; `sided` tells whether it is).
Line orca_line(Vec2 rel_pos, Vec2 rel_vel, double radius, double horizon, Vec2 now_velocity, bool other_side,
               bool& sided) noexcept {
  sided = false;
  const double dist_sq = squared_norm(rel_pos);
  const double r_sq = radius * radius;
  Line line;
  Vec2 u;
  if (dist_sq > r_sq) {
    // Not yet too close: the velocity obstacle is the cone to the disc, cut off at the horizon.
    const Vec2 w = rel_vel - rel_pos / horizon;
    const double w_sq = squared_norm(w);
    const double along = dot(w, rel_pos);
    if (along < 0.0 && along * along > r_sq * w_sq) {
      const Vec2 unit_w = w / std::sqrt(w_sq);
      line.direction = Vec2{unit_w.y, -unit_w.x};
      u = unit_w * (radius / horizon - std::sqrt(w_sq));
    } else {
      const double leg = std::sqrt(dist_sq - r_sq);
      sided = true;
      if ((cross(rel_pos, w) > 0.0) != other_side) {
        line.direction = Vec2{rel_pos.x * leg - rel_pos.y * radius, rel_pos.x * radius + rel_pos.y * leg} / dist_sq;
      } else {
        line.direction = -Vec2{rel_pos.x * leg + rel_pos.y * radius, -rel_pos.x * radius + rel_pos.y * leg} / dist_sq;
      }
      u = line.direction * dot(rel_vel, line.direction) - rel_vel;
    }
  } else {
    // Too close already: out again within kRecoverS.
    const Vec2 w = rel_vel - rel_pos / kRecoverS;
    const double w_len = norm(w);
    const Vec2 unit_w = w_len > kEps ? w / w_len : Vec2{-rel_pos.x, -rel_pos.y} / std::max(std::sqrt(dist_sq), kEps);
    line.direction = Vec2{unit_w.y, -unit_w.x};
    u = unit_w * (radius / kRecoverS - w_len);
  }
  line.point = now_velocity + u;
  return line;
}

// One person's meeting, kept to recompute its half-plane passing on the other side.
struct Meeting {
  Vec2 rel_pos, rel_vel;
  double radius = 0.0;
  bool sided = false;
};

bool violates(const Line& l, Vec2 v) noexcept { return cross(l.direction, l.point - v) > 0.0; }

// The best point on line `i` within the speed disc and lines [0, i). direction_opt: `opt` is a
// direction to go as far as possible in, else a point to come nearest to.
bool solve_on_line(const Line* lines, int i, double radius, Vec2 opt, bool direction_opt, Vec2& result) noexcept {
  const Line& l = lines[i];
  const double along = dot(l.point, l.direction);
  const double disc = along * along + radius * radius - squared_norm(l.point);
  if (disc < 0.0) return false;  // the line misses the speed disc
  const double root = std::sqrt(disc);
  double t_left = -along - root, t_right = -along + root;
  for (int j = 0; j < i; ++j) {
    const double denominator = cross(l.direction, lines[j].direction);
    const double numerator = cross(lines[j].direction, l.point - lines[j].point);
    if (std::fabs(denominator) <= kEps) {
      if (numerator < 0.0) return false;  // parallel and on the wrong side
      continue;
    }
    const double t = numerator / denominator;
    if (denominator >= 0.0) {
      t_right = std::min(t_right, t);
    } else {
      t_left = std::max(t_left, t);
    }
    if (t_left > t_right) return false;
  }
  if (direction_opt) {
    result = l.point + l.direction * (dot(opt, l.direction) > 0.0 ? t_right : t_left);
  } else {
    result = l.point + l.direction * std::clamp(dot(l.direction, opt - l.point), t_left, t_right);
  }
  return true;
}

// The admissible velocity nearest opt (or furthest along it): the number of lines it satisfies
// (count when all).
int solve(const Line* lines, int count, double radius, Vec2 opt, bool direction_opt, Vec2& result) noexcept {
  if (direction_opt) {
    result = opt * radius;
  } else if (squared_norm(opt) > radius * radius) {
    result = normalized(opt) * radius;
  } else {
    result = opt;
  }
  for (int i = 0; i < count; ++i) {
    if (!violates(lines[i], result)) continue;
    const Vec2 before = result;
    if (!solve_on_line(lines, i, radius, opt, direction_opt, result)) {
      result = before;
      return i;
    }
  }
  return count;
}

// Infeasible from line `first` on: the velocity that violates the worst line least, keeping
// the first `hard` lines (which alone are feasible).
void least_violating(const Line* lines, int count, int hard, int first, double radius, Vec2& result) noexcept {
  double worst = 0.0;
  Lines projected{};
  for (int i = first; i < count; ++i) {
    if (cross(lines[i].direction, lines[i].point - result) <= worst) continue;
    int n = 0;
    for (int j = 0; j < hard; ++j) projected[static_cast<std::size_t>(n++)] = lines[j];
    for (int j = hard; j < i; ++j) {
      Line p;
      const double determinant = cross(lines[i].direction, lines[j].direction);
      if (std::fabs(determinant) <= kEps) {
        if (dot(lines[i].direction, lines[j].direction) > 0.0) continue;
        p.point = (lines[i].point + lines[j].point) * 0.5;
      } else {
        p.point = lines[i].point +
                  lines[i].direction * (cross(lines[j].direction, lines[i].point - lines[j].point) / determinant);
      }
      p.direction = normalized(lines[j].direction - lines[i].direction);
      projected[static_cast<std::size_t>(n++)] = p;
    }
    const Vec2 before = result;
    if (solve(projected.data(), n, radius, Vec2{-lines[i].direction.y, lines[i].direction.x}, true, result) < n) {
      result = before;
    }
    worst = cross(lines[i].direction, lines[i].point - result);
  }
}

}  // namespace

const char* to_string(ProxemicVerdict v) noexcept {
  switch (v) {
    case ProxemicVerdict::clear: return "clear";
    case ProxemicVerdict::giving_way: return "giving_way";
    case ProxemicVerdict::cornered: return "cornered";
  }
  return "unknown";
}

ProxemicVerdict ProxemicGuard::guard(Vec2 base, Vec2 now_velocity, Vec2 wanted, const GuardedPerson* people, int count,
                                     const KeepOff& wall, Vec2& guarded) const noexcept {
  guarded = wanted;
  const ProxemicGuardSettings& s = settings_;
  Lines lines{};
  int n = 0;
  const bool has_wall = is_finite(wall.toward) && norm(wall.toward) > 1e-6 && std::isfinite(wall.allowed_mps);
  // The wall's line only counts where it keeps the speed disc non-empty (allowed >= 0 does).
  if (has_wall) lines[static_cast<std::size_t>(n++)] = keep_off_line(KeepOff{wall.toward, std::max(0.0, wall.allowed_mps)});
  const int hard = n;
  std::array<Meeting, ProxemicGuard::kMaxPeople + 1> meetings{};
  for (int i = 0; i < std::min(count, kMaxPeople); ++i) {
    const GuardedPerson& p = people[i];
    if (!is_finite(p.position) || !is_finite(p.velocity) || !std::isfinite(p.footprint_reach_m)) continue;
    const Vec2 rel_pos = p.position - base;
    const double radius = std::max(0.0, p.footprint_reach_m) + std::max(s.min_distance_m, p.min_distance_m) + s.margin_m;
    // Far beyond any meeting within the horizon at both speeds: no constraint.
    if (!could_meet_within_horizon(norm(rel_pos) - radius, norm(p.velocity), s)) continue;
    // Only people who walk at the robot: someone standing or walking past is an obstacle the
    // blend already keeps its distance from.
    if (dot(p.velocity, -normalized(rel_pos)) < std::max(kApproachingMps, p.approach_min_mps)) continue;
    Meeting& m = meetings[static_cast<std::size_t>(n)];
    m = Meeting{rel_pos, now_velocity - p.velocity, radius, false};
    lines[static_cast<std::size_t>(n++)] = orca_line(rel_pos, m.rel_vel, radius, s.horizon_s, now_velocity, false, m.sided);
  }
  if (n == hard) return ProxemicVerdict::clear;  // nobody near: the wall is the blend's
  Vec2 result;
  int met = solve(lines.data(), n, s.max_speed_mps, wanted, false, result);
  // Each half-plane alone picks the side the person is passed on; together they can leave no
  // way (a passer-by met head-on, passed on the followed person's side). Pass one person on
  // the other side where that opens a way, one person at a time.
  for (int i = hard; i < n && met < n; ++i) {
    Meeting& m = meetings[static_cast<std::size_t>(i)];
    if (!m.sided) continue;
    const Line kept = lines[static_cast<std::size_t>(i)];
    bool sided = false;
    lines[static_cast<std::size_t>(i)] = orca_line(m.rel_pos, m.rel_vel, m.radius, s.horizon_s, now_velocity, true, sided);
    Vec2 other;
    const int other_met = solve(lines.data(), n, s.max_speed_mps, wanted, false, other);
    if (other_met == n) {
      result = other;
      met = n;
    } else {
      lines[static_cast<std::size_t>(i)] = kept;
    }
  }
  if (met < n) met = solve(lines.data(), n, s.max_speed_mps, wanted, false, result);
  ProxemicVerdict verdict = ProxemicVerdict::giving_way;
  if (met < n) {
    least_violating(lines.data(), n, hard, met, s.max_speed_mps, result);
    verdict = ProxemicVerdict::cornered;
  }
  if (!is_finite(result)) return ProxemicVerdict::cornered;  // keep `wanted`; the blend made it safe
  guarded = result;
  if (verdict == ProxemicVerdict::giving_way && norm(result - wanted) <= kKeptMps) verdict = ProxemicVerdict::clear;
  return verdict;
}

}  // namespace walkmate
