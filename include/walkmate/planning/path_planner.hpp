#pragma once
// One planning query: start pose to goal pose over a distance field, with OMPL in SE(2) under a
// hard time budget (the OMPL types stay behind a pimpl). Not thread-safe: one owner (the
// CorridorPlanner's worker, or a benchmark) calls it.
#include <memory>
#include <vector>

#include "walkmate/clearance/distance_field.hpp"
#include "walkmate/clearance/live_obstacles.hpp"
#include "walkmate/core/geometry.hpp"
#include "walkmate/core/status.hpp"
#include "walkmate/map/occupancy_grid.hpp"
#include "walkmate/planning/planning_config.hpp"

namespace walkmate {

/// Which stage of PathPlanner::plan() produced a path (cheapest first).
enum class PathSource {
  none,         ///< no path
  straight,     ///< the straight motion start-goal is valid
  coarse_grid,  ///< coarse-grid route, shortened by OMPL's PathSimplifier
  grid,         ///< full-resolution grid route (circumscribed disc clear), shortened
  band_grid,    ///< grid route through the ambiguous band (footprint polygon checked), shortened
  sampling,     ///< the OMPL sampling planner (RRTConnect / Informed RRT*), shortened
};
const char* to_string(PathSource s) noexcept;

struct PlannedPath {
  /// ok, planning_no_path (nothing within the budget, fallback included) or
  /// planning_goal_invalid (no yaw of the footprint fits at the goal, or the start is blocked).
  Status status = Status::planning_no_path;
  std::vector<Pose2> poses;     ///< map frame, start first; yaw follows the path where it fits
  double length = 0.0;          ///< planar length (m)
  double min_clearance = 0.0;   ///< lower bound of the footprint's clearance along the path (m)
  double planning_time = 0.0;   ///< wall-clock time of the call (s)
  double solve_time = 0.0;      ///< of which until a route source found the route, before shortening (s)
  PathSource source = PathSource::none;  ///< which stage produced the path
  bool start_invalid = false;   ///< the start pose itself violates the margin
};

class PathPlanner {
 public:
  PathPlanner();
  ~PathPlanner();
  PathPlanner(const PathPlanner&) = delete;
  PathPlanner& operator=(const PathPlanner&) = delete;

  /// Throws std::invalid_argument with check()'s message when the config is invalid.
  void configure(const PlanningConfig& config);
  /// The map the field was built from (its geometry bounds the search) and the field. Both are
  /// shared, immutable snapshots: a changed map comes as a new pair.
  void set_map(std::shared_ptr<const OccupancyGrid> grid, std::shared_ptr<const DistanceField> field);

  /// Live obstacles on top of the map (laser hits the map does not hold), replacing the previous
  /// snapshot; an empty one drops them. Builds a small overlay around the points and patches the
  /// grid searches' cells there (about a millisecond for a 6 x 6 m window; allocates). They stay
  /// across set_map() until replaced.
  void set_live_obstacles(const LiveObstacles& obstacles);

  PlannedPath plan(const Pose2& start, const Pose2& goal);
  /// From now on time_budget is counted in footprint checks of config().inline_check_cost each,
  /// not on the wall clock: a simulated run then plans the same however busy the machine is.
  void measure_budget_in_work() noexcept;

  /// Distance from p to the nearest obstacle of the map or the live snapshot (a lower bound, m):
  /// what validity, goal selection and the corridor's free radii read.
  double distance(Vec2 p) const noexcept;
  /// Cell size of the map's field (m).
  double resolution() const noexcept;

  /// Whether the footprint keeps the margin at a pose / along the straight motions of a path.
  bool valid(const Pose2& pose) const noexcept;
  bool path_valid(const std::vector<Pose2>& poses) const;
  /// Lower bound of the footprint's clearance at a pose (m).
  double clearance(const Pose2& pose) const noexcept;
  /// Lower bound of the footprint's clearance along a path, sampled at a quarter cell (m).
  double path_clearance(const std::vector<Pose2>& poses) const noexcept;

  const PlanningConfig& config() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace walkmate
