#pragma once
// Results of the exact footprint queries (FootprintClearance, LocalClearanceMap). Plain values:
// the real-time step copies them into its diagnostics.
#include "walkmate/core/geometry.hpp"

namespace walkmate {

/// Which frame a planar direction is given in.
enum class DirectionFrame { base, map };

/// Who computes the exact footprint clearance over the cells the distance field picks.
enum class ClearanceSolver {
  /// FCL's GJK (libccd), the shell prism against each candidate cell's column: contact or
  /// distance and witnesses; a contact's depth from the closed form (allocation-free).
  fcl,
  /// As fcl, with FCL's EPA for a contact's depth: allocates in contact (about 100 per cell).
  fcl_epa,
  /// walkmate's closed-form convex polygon to square distance (the test oracle).
  analytic,
};

/// Where the live window's hits come from.
enum class WorldModel {
  /// The window's own ring of raw hits: a laser beam erases what it passes through, a hit
  /// counts at once.
  hits,
  /// An OctoMap of every laser, sonar, infrared and bumper reading (ray-cast clearing, log-odds
  /// per sensor, a 2.5D height band); the window follows the columns whose state it changes.
  octomap,
};

/// Exact distance from the footprint at a pose to the nearest obstacle cell square.
struct ClearanceResult {
  /// Signed distance (m): > 0 separation; <= 0 in contact, minus the deepest penetration depth
  /// over the touching cells (how far the base must move to clear that cell). When
  /// beyond_range, a lower bound (no obstacle within the query range).
  double distance = 0.0;
  bool in_collision = false;  ///< distance <= 0
  bool beyond_range = false;  ///< nothing within range: no witness points
  Vec2 robot_point;           ///< map frame, on the footprint's boundary
  Vec2 obstacle_point;        ///< map frame, on the obstacle square's boundary
  /// Unit vector (map frame) from the robot toward the obstacle: (obstacle_point - robot_point)
  /// normalised when separated; in contact the penetration axis (moving the base by
  /// -direction * |distance| clears the cell).
  Vec2 direction;
  int cell_col = -1, cell_row = -1;  ///< the obstacle cell (may lie outside the grid: the outside is an obstacle)
};

/// How far the base can translate along a direction before it touches an obstacle.
struct SweepResult {
  /// Free travel (m) along the direction, capped at the query's max_distance.
  double distance = 0.0;
  bool hit = false;            ///< an obstacle is met within max_distance
  Vec2 robot_point;            ///< map frame: the point of the footprint (at the current pose) that touches first
  Vec2 obstacle_point;         ///< map frame: where it touches the obstacle
  Vec2 normal;                 ///< map frame unit contact normal, from the obstacle toward the robot
  Vec2 direction;              ///< the unit direction in the map frame that was swept
  int cell_col = -1, cell_row = -1;
};

}  // namespace walkmate
