#pragma once
// The corridor the planner hands to the blend: a path in the map frame with the free radius
// around it, and the carrot-following suggestion u_c at the person's own pace. Fixed capacity,
// trivially copyable: it crosses threads by value through a lock-free buffer.
#include <array>
#include <cstddef>
#include <cstdint>

#include "walkmate/core/geometry.hpp"
#include "walkmate/core/status.hpp"

namespace walkmate {

struct CorridorPoint {
  Pose2 pose;                     ///< map frame; yaw = the base's heading there
  double s = 0.0;                 ///< arc length from the corridor's start (m)
  double free_radius = 0.0;       ///< field distance at the centre line: the tube's radius (m)
  /// How far the base's origin may drift sideways from here before the footprint's clearance
  /// falls below the safety margin: free_radius - circumscribed radius - margin, >= 0 (m).
  double lateral_tolerance = 0.0;
};

struct Corridor {
  static constexpr std::size_t kCapacity = 256;

  std::array<CorridorPoint, kCapacity> points{};
  std::size_t size = 0;            ///< 0: no corridor (see status)
  Status status = Status::planning_no_path;
  std::uint64_t sequence = 0;      ///< increments with every published corridor
  Pose2 goal;                      ///< map frame: the route point or look-ahead goal planned to
  bool goal_is_final = false;      ///< the goal is the route's last point (slow down at the end)
  double length = 0.0;             ///< arc length (m)
  double min_clearance = 0.0;      ///< lower bound of the footprint clearance along the path (m)
  double planning_time = 0.0;      ///< time the planner spent on it (s)

  // suggest() parameters, copied from PlanningConfig so the step needs nothing else.
  double carrot_distance = 0.8;
  double yaw_gain = 1.5;
  double max_yaw_rate = 1.0;
  double slow_down_distance = 1.0;

  bool empty() const noexcept { return size == 0; }
};

/// Where the base's origin projects onto the corridor's centre line.
struct CorridorProjection {
  std::size_t segment = 0;        ///< index i of the segment points[i] -> points[i + 1]
  double s = 0.0;                 ///< arc length of the projection (m)
  Vec2 point;                     ///< the projection (map frame)
  double lateral = 0.0;           ///< signed distance, left of the path positive (m)
  double lateral_tolerance = 0.0; ///< interpolated at the projection (m)
};

/// Projection of a map point on the corridor; false for an empty corridor. Allocation-free.
bool project(const Corridor& c, Vec2 map_p, CorridorProjection& out) noexcept;
/// The pose at arc length s (clamped to the corridor), interpolated. Allocation-free.
Pose2 pose_at(const Corridor& c, double s) noexcept;
/// The carrot: the corridor's pose carrot_distance ahead of the projection, at most its end.
Pose2 carrot(const Corridor& c, const CorridorProjection& pr) noexcept;

/// The suggested motion u_c (base frame): towards a carrot carrot_distance ahead of the base's
/// projection, at the person's pace (m/s, clamped >= 0), slowing to a stop over the last
/// slow_down_distance (the worker replans before a non-final corridor's end, so that only bites
/// when planning lags or the goal is final); yaw towards the path heading at the carrot. A zero
/// twist for an empty corridor or a non-finite input.
Twist2 suggest(const Corridor& c, const Pose2& map_T_base, double pace) noexcept;
/// The same from the base's projection pr onto c, when the caller has it already.
Twist2 suggest(const Corridor& c, const CorridorProjection& pr, const Pose2& map_T_base, double pace) noexcept;

/// Whether a suggestion u_c leads along a push u_h (both base frame): not more than 90 deg off it.
/// The person leads the direction; a corridor whose carrot lies back against the push (a detour
/// behind the base, or a stretch the base has passed) does not lead: following it would turn the
/// base round, after which the push reads backward and nothing moves again.
bool leads_along(const Twist2& u_c, const Twist2& u_h) noexcept;

}  // namespace walkmate
