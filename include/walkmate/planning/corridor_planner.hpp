#pragma once
// The corridor planner (issue 8): a worker thread that keeps a corridor from the base towards
// the therapist's route (when one is set), towards a goal the step gives (follow mode's place)
// or towards a look-ahead point in the direction of the person's push, replanning when the map changes across the corridor, when the corridor becomes
// invalid, when the base leaves it or nears its end, or when the push turns away from it.
//
// Live obstacles (laser hits the map lacks: a chair, a person standing) come from the step too,
// as fixed-capacity snapshots the worker lays over the map; it replans when they change across
// the corridor's tube, like a map change.
//
// Threads: request(), set_live_obstacles() and latest() are the control step's side: noexcept,
// lock-free and allocation-free, never waiting for the worker (one step thread calls all three). configure(),
// set_map(), set_route(), start() and stop() are setup-side calls from other threads.
#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "walkmate/clearance/distance_field.hpp"
#include "walkmate/clearance/live_obstacles.hpp"
#include "walkmate/core/geometry.hpp"
#include "walkmate/core/status.hpp"
#include "walkmate/map/occupancy_grid.hpp"
#include "walkmate/planning/corridor.hpp"
#include "walkmate/planning/planning_config.hpp"

namespace walkmate {

/// What the step tells the planner each cycle.
struct PlanRequest {
  Pose2 map_T_base;         ///< current base pose (map frame)
  Vec2 intent_velocity;     ///< the person's push as a planar velocity in the map frame (m/s)
  double stamp = 0.0;       ///< step time (s)
  /// Goal mode (before any route): the corridor leads to this pose instead of along the push, and
  /// is replanned when it moves by goal_replan_distance. Follow mode asks for its place beside
  /// the walking person, which moves with them.
  bool has_goal = false;
  Pose2 goal{};
};

/// Counters of the worker, for diagnostics and tests.
struct PlannerStats {
  std::uint64_t plans = 0;         ///< planning attempts
  std::uint64_t failures = 0;      ///< attempts without a corridor
  std::uint64_t map_replans = 0;   ///< replans triggered by a map change across the corridor
  std::uint64_t invalid_replans = 0;///< replans because the corridor became invalid
  std::uint64_t intent_replans = 0;///< replans because the push turned away
  std::uint64_t live_updates = 0;  ///< live-obstacle snapshots the worker took
  std::uint64_t live_replans = 0;  ///< replans triggered by live obstacles across the corridor
  double last_planning_time = 0.0; ///< s
};

class CorridorPlanner {
 public:
  CorridorPlanner();
  ~CorridorPlanner();  ///< stops the worker
  CorridorPlanner(const CorridorPlanner&) = delete;
  CorridorPlanner& operator=(const CorridorPlanner&) = delete;

  /// Throws std::invalid_argument with check()'s message. Call before start().
  void configure(const PlanningConfig& config);
  /// A new map snapshot. changed_lo/changed_hi bound the cells that changed since the last one
  /// (map frame); the worker replans when that box crosses the corridor's tube or the corridor
  /// is no longer valid. The first map (or an empty box lo > hi) counts as changed everywhere.
  void set_map(std::shared_ptr<const OccupancyGrid> grid, std::shared_ptr<const DistanceField> field,
               Vec2 changed_lo = {1.0, 1.0}, Vec2 changed_hi = {0.0, 0.0});
  /// The therapist's walking course (map frame); empty = follow the person's push.
  void set_route(std::vector<Pose2> route);

  /// Prepares the map given before it (its per-map masks: up to a few hundred ms on a big map)
  /// on the calling thread, so the first request is served without that delay, then starts the
  /// worker.
  void start();
  void stop();
  /// Simulation and tests only: the worker's job without its thread, so that a simulated run
  /// does not depend on how fast the wall clock runs against simulated time. start_inline()
  /// prepares the map like start(); plan_now() serves the newest request on the calling thread
  /// (it blocks for the planning time and allocates: never call it from the robot's step).
  void start_inline();
  void plan_now();
  bool running() const noexcept { return running_.load(); }

  /// Step side: the newest base pose and push. Lock-free; never waits.
  void request(const PlanRequest& r) noexcept;
  /// Step side: the live obstacles after the cycle's window update. Passed on when they differ
  /// from the last ones passed and planning.live_period has elapsed since (a first sighting at
  /// once). Lock-free; never waits; allocation-free (the copy it compares with is preallocated).
  void set_live_obstacles(const LiveObstacles& obstacles) noexcept;
  /// Step side: copies the newest corridor; false when there is none (no path, goal invalid,
  /// route finished, nothing planned yet). Lock-free; never waits; allocation-free.
  bool latest(Corridor& out) const noexcept;
  /// Status of the newest planning outcome (ok, finished, planning_no_path,
  /// planning_goal_invalid, perception_no_map, not_configured).
  Status status() const noexcept { return static_cast<Status>(status_.load()); }
  /// Worker counters (a consistent copy; setup side).
  PlannerStats stats() const;
  /// Index of the next route point the corridor leads to.
  std::size_t route_index() const noexcept { return route_index_.load(); }

 private:
  void prepare_first_map();
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::atomic<bool> running_{false};
  std::atomic<std::int16_t> status_{static_cast<std::int16_t>(Status::not_configured)};
  std::atomic<std::size_t> route_index_{0};
};

}  // namespace walkmate
