#pragma once
// The real-time obstacle picture around the robot: a preallocated robot-centred rolling window
// combining the prior occupancy grid with live laser and sonar hits, its distance field, and the
// exact footprint queries over it. configure() allocates; update() and every query are noexcept
// and allocation-free (an allocation-counting test proves it).
//
// Live hits are kept per map cell in a ring buffer indexed by the cell's global coordinates
// modulo the window size, so rolling the window moves nothing: a slot whose stored cell is not
// the one it now stands for is simply empty. Hits decay after hit_lifetime_s; a laser beam that
// passes through a cell erases its live hit (a person who walked away leaves it clear).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "walkmate/clearance/clearance_types.hpp"
#include "walkmate/clearance/distance_field.hpp"
#include "walkmate/clearance/footprint.hpp"
#include "walkmate/clearance/live_obstacles.hpp"
#include "walkmate/core/sensor_data.hpp"
#include "walkmate/core/sensor_layout.hpp"
#include "walkmate/core/status.hpp"
#include "walkmate/map/occupancy_grid.hpp"

namespace walkmate {

namespace clearance_detail {
class FclNarrowPhase;  // internal: FCL's objects for the footprint (src/clearance/fcl_narrow_phase.hpp)
}
namespace perception_detail {
class OctomapWorld;  // internal: the OctoMap world model (src/perception/octomap_world.hpp)
}

struct LocalClearanceConfig {
  double size_m = 6.0;           ///< window side (m), default 6; centred on the robot
  double resolution_m = 0.05;    ///< cell size (m), default 0.05 (the maps' resolution)
  double hit_lifetime_s = 2.0;   ///< a live hit counts for this long (s), default 2
  /// A laser hit where no laser looks now (Pepper's rear wedge, the gaps between its lasers, out
  /// of range) that stood still while seen counts this long instead (s), default 10: not seeing it again there is no
  /// evidence that it left, and what was seen facing one way must still be known when the base
  /// turns or reverses past it. Where a laser looks, its beams clear or renew the hit.
  double unseen_hit_lifetime_s = 10.0;
  /// ... for a hit the lasers saw in place for at least this long (s), default 0.5: what stood
  /// still is remembered, a passer-by's legs that swept through a cell are not.
  double unseen_min_seen_s = 0.5;
  bool clear_along_beams = true; ///< hits: laser beams erase live hits they pass through, default true (octomap: beams always carve, the model is ray casting)
  bool use_sonars = true;        ///< sonar echoes mark their arc (60 deg cone) at the range, default true
  bool use_bumpers = true;       ///< a pressed bumper marks a hit just outside the shell at the bumper, default true
  /// octomap only: the infrared spots go into the OctoMap, default false. A firing spot does not
  /// say where on its axis the obstacle is, so its evidence lies on the whole axis, the nearest
  /// cell a cell off the shell: beside every chair the base passes within the spot's range the
  /// window would hold an obstacle at the shell. (Pepper's spots are unconfirmed, sensor_layout.cpp.)
  bool use_infrared = false;
  bool unknown_is_obstacle = true; ///< unknown prior cells (and outside the prior) block, default true
  double field_max_distance_m = 2.0; ///< distance field saturation (m), default 2
  double query_range_m = 1.5;    ///< exact clearance range (m), default 1.5 (beyond: lower bound)
  /// The narrow phase of clearance(), default fcl (FCL's GJK; see ClearanceSolver).
  ClearanceSolver clearance_solver = ClearanceSolver::fcl;
  /// Laser hits closer than this (per axis) to a prior obstacle count as that obstacle, not as
  /// an unmapped one (localisation error, walls drawn thinner than they are), default 0.1 m.
  double unmapped_prior_gap_m = 0.1;
  /// An unmapped hit stops the base only while it is this recent (s), default 0.3 (two laser
  /// frames): the stop acts on what the lasers see now, so it lifts as soon as the way is
  /// clear; the clearance keeps every hit for hit_lifetime_s.
  double unmapped_recent_s = 0.3;
  /// Where the window's live hits come from, default hits (see WorldModel).
  WorldModel world_model = WorldModel::hits;
  /// The OctoMap's inverse sensor models, P(occupied) for a cell a reading ends in (hit) or
  /// passes through (miss). One laser hit turns a cell seen free occupied (hit beats clamp_min),
  /// a cell seen occupied for long clears after three beams through it.
  double octomap_laser_hit = 0.75;
  double octomap_laser_miss = 0.35;
  /// A sonar echo may come from anywhere on its 60 deg arc: weaker evidence both ways.
  double octomap_sonar_hit = 0.6;
  double octomap_sonar_miss = 0.45;
  /// A firing infrared spot says something is on its axis within range, not where.
  double octomap_infrared_hit = 0.6;
  /// Log-odds clamping: how sure a cell can get, so that it can still change within a few readings.
  double octomap_clamp_min = 0.35;
  double octomap_clamp_max = 0.85;
};

/// Empty when usable; else "local_clearance.<key> = value: rule". The window must hold the
/// query range around the footprint: size_m / 2 >= query_range_m + footprint radius (0.3 m) + 1 cell.
std::string check(const LocalClearanceConfig& config);

/// A beam passing through a live hit clears it; a hit there again within this time (s) keeps the
/// cell's hold (LocalClearanceMap::unmapped_held_s): range noise at an obstacle's edge flickers
/// from frame to frame, and a standing obstacle must still count as standing.
inline constexpr double kRehitGraceS = 0.5;

class LocalClearanceMap {
 public:
  LocalClearanceMap();
  ~LocalClearanceMap();
  LocalClearanceMap(LocalClearanceMap&&) noexcept;
  LocalClearanceMap& operator=(LocalClearanceMap&&) noexcept;
  /// prior may be null (live obstacles only) or a map in the same map frame (copied).
  /// Throws InputError when the configuration, the footprint or the layout is unusable.
  void configure(const LocalClearanceConfig& config, const Footprint& footprint, const SensorLayout& layout,
                 const OccupancyGrid* prior);
  bool configured() const noexcept { return configured_; }

  /// One cycle at time now (s): rolls the window to map_T_base, inserts the laser frames and
  /// sonar readings (and pressed bumpers) whose stamps are new (at map_T_base: the latency of one frame is neglected),
  /// drops decayed hits, rebuilds the window's obstacles and distance field. With world_model
  /// octomap the readings (infrared too) go into the OctoMap instead, and the window's hits
  /// follow the columns it reports changed or hit: that allocates (OctoMap's nodes). Returns ok,
  /// not_configured, input_invalid_time, input_invalid_odometry, input_invalid_laser (a beam
  /// count different from the layout or a NaN / negative range: that frame is skipped, the rest
  /// still updates) or input_invalid_sonar.
  Status update(double now, const Pose2& map_T_base, const SensorFrame& frame) noexcept;

  ClearanceResult clearance(const Pose2& map_T_base) const noexcept;
  bool in_collision(const Pose2& map_T_base) const noexcept;
  /// max_distance_m is capped at what the window holds (size_m / 2 - footprint radius).
  SweepResult sweep(const Pose2& map_T_base, Vec2 direction, DirectionFrame frame, double max_distance_m) const noexcept;
  /// The same sweep against the unmapped obstacles only: laser hits at most unmapped_recent_s
  /// old that are not a prior obstacle and lie farther than unmapped_prior_gap_m from one (a
  /// person, a chair).
  /// The stop zone ahead of the base asks it: the mapped walls are the planner's and the
  /// blend's business, something new standing in the way is the stop's.
  SweepResult sweep_unmapped(const Pose2& map_T_base, Vec2 direction, DirectionFrame frame,
                             double max_distance_m) const noexcept;
  /// How long (s) the unmapped obstacle around a map point has been seen: the oldest first
  /// sighting among the live laser hits (not prior obstacles) within radius_m, continuously
  /// held since (a hit is held while re-seen within hit_lifetime_s and not passed through by
  /// a beam). 0 when there is none. A person stepping in is seconds younger than a chair seen
  /// from afar. Allocation-free.
  double unmapped_age(Vec2 map_point, double radius_m) const noexcept;
  /// The same, but a beam's pass hit again within kRehitGraceS does not break the hold: how long
  /// something has stood there (whether it proved static), where unmapped_age() says whether it
  /// just appeared. Allocation-free.
  double unmapped_held_s(Vec2 map_point, double radius_m) const noexcept;
  /// Whether a map point lies in a laser's field of view and range at the last update.
  bool in_laser_view(Vec2 map_point) const noexcept { return seen_by_a_laser(map_point); }
  /// Window cells holding an unmapped obstacle after the last update.
  int unmapped_cells() const noexcept { return unmapped_count_; }
  double distance(Vec2 map_point) const noexcept { return field_.distance(map_point); }
  double distance_and_gradient(Vec2 map_point, Vec2& gradient) const noexcept {
    return field_.distance_and_gradient(map_point, gradient);
  }

  const DistanceField& field() const noexcept { return field_; }
  const LocalClearanceConfig& config() const noexcept { return config_; }
  int cells_per_side() const noexcept { return n_; }
  /// Lower-left corner of the window in the map frame (the window is axis-aligned).
  Vec2 window_origin() const noexcept { return origin_; }
  /// Window cell (col, row): obstacle after the last update (outside the window: true).
  bool is_obstacle(int col, int row) const noexcept;
  /// Obstacle at a map point after the last update (outside the window: true).
  bool is_obstacle_at(Vec2 map_point) const noexcept;
  /// Window cells holding a live (undecayed) hit after the last update.
  int live_cells() const noexcept { return live_count_; }
  /// Fills `out` with the window cells holding an undecayed laser hit that is not a prior
  /// obstacle and lies farther than prior_gap_m (per axis) from one: what the planner must
  /// learn beyond its map. Laser hits only: a sonar echo marks its whole 60 deg arc and a bumper
  /// hit lies on the shell, both right for the real-time clearance but they would wall off free
  /// corridor (or the robot's own pose) for the planner. The gap drops the prior's own walls seen
  /// a cell or two off (localisation error, walls drawn thinner than they are). Nearest rings first when more than the capacity.
  void live_obstacles(LiveObstacles& out, double prior_gap_m) const noexcept;
  /// world_model octomap: the OctoMap the window follows (tests, diagnostics); else null.
  const perception_detail::OctomapWorld* world_model() const noexcept { return world_.get(); }

 private:
  void mark_hit(Vec2 map_point, double stamp, bool laser) noexcept;
  void mark_hit_cell(std::int64_t gx, std::int64_t gy, double stamp, bool laser) noexcept;
  bool insert_readings(const Pose2& map_T_base, const SensorFrame& frame, Status& status) noexcept;
  void follow_world(double now, const Pose2& map_T_base) noexcept;
  bool prior_obstacle_cell(std::int64_t gx, std::int64_t gy) const noexcept;
  // The slot holds a laser hit of global cell (gx, gy) at most max_age_s old (now_ set).
  bool laser_hit(std::size_t slot, std::int64_t gx, std::int64_t gy, double max_age_s) const noexcept;
  // A prior obstacle within `gap` cells (per axis) of the global cell, itself included.
  bool near_prior_obstacle(std::int64_t gx, std::int64_t gy, int gap) const noexcept;
  void clear_ray(Vec2 from, Vec2 to) noexcept;
  void clear_hit(std::size_t slot) noexcept;  // a beam passed through the slot's hit
  double oldest_unmapped(const std::vector<double>& since, Vec2 map_point, double radius_m) const noexcept;
  SweepResult sweep_over(const std::vector<std::uint8_t>& mask, const Pose2& map_T_base, Vec2 direction,
                         DirectionFrame frame, double max_distance_m) const noexcept;
  std::size_t slot_of(std::int64_t gx, std::int64_t gy) const noexcept;
  bool prior_obstacle(Vec2 map_point) const noexcept;

  bool configured_ = false;
  LocalClearanceConfig config_;
  Footprint footprint_;
  SensorLayout layout_;
  bool has_prior_ = false;
  bool prior_aligned_ = false;  // axis-aligned prior at the window's resolution: same cell lattice
  OccupancyGrid prior_;
  double prior_cos_ = 1.0, prior_sin_ = 0.0;
  int n_ = 0;
  double res_ = 0.05;
  Vec2 anchor_;                      // map point of the global cell lattice's (0, 0) corner
  std::int64_t gx0_ = 0, gy0_ = 0;   // global cell of the window's (0, 0)
  Vec2 origin_;
  double now_ = 0.0;
  int live_count_ = 0;
  int unmapped_count_ = 0;
  std::vector<std::uint8_t> unmapped_mask_;  // window cells, as mask_: unmapped laser hits only
  std::vector<double> hit_time_;     // per slot: stamp of the live hit, or -inf
  std::vector<std::int64_t> hit_key_;// per slot: which global cell the slot holds
  std::vector<std::uint8_t> hit_laser_;// per slot: a laser beam (not only a sonar / bumper) marked it
  std::vector<double> first_seen_;   // per slot: stamp of the first hit since the cell was last free
  std::vector<double> cleared_at_;   // per slot: when a beam last passed through its live hit, or -inf
  std::vector<double> held_since_;   // per slot: as first_seen_, kept over a pass re-hit within kRehitGraceS
  std::vector<std::uint8_t> mask_;   // window cells, row-major, row 0 = min y
  // The prior's part of the window, redone only when the window rolls to other cells: per window
  // cell the prior obstacle, and the Chebyshev distance (cells) to the nearest prior obstacle
  // capped at kPriorReach + 1 (what near_prior_obstacle() asks, for gaps up to kPriorReach).
  static constexpr int kPriorReach = 20;
  void roll_prior() noexcept;
  // prior_window_ and prior_near_ of window cells [i0, i1] x [j0, j1] (of gx0_, gy0_).
  void redo_prior_cells(int i0, int j0, int i1, int j1) noexcept;
  std::vector<std::uint8_t> prior_window_, prior_near_, prior_padded_;
  std::int64_t prior_gx0_ = 0, prior_gy0_ = 0;
  bool prior_window_valid_ = false;
  std::vector<double> last_laser_stamp_, last_sonar_stamp_;
  // Where each laser looks this update (map frame), for unseen_hit_lifetime_s.
  struct LaserView {
    Vec2 origin, axis;
    double cos_half_fov = 1.0, range_m = 0.0;
  };
  std::vector<LaserView> views_;
  bool seen_by_a_laser(Vec2 map_point) const noexcept;
  double last_contact_stamp_ = 0.0;
  DistanceField field_;
  // Made at configure() when clearance_solver is fcl; immutable after, so copies may share it.
  std::shared_ptr<const clearance_detail::FclNarrowPhase> fcl_;
  // world_model octomap: the OctoMap the ring follows (null with hits).
  std::unique_ptr<perception_detail::OctomapWorld> world_;
};

}  // namespace walkmate
