#pragma once
// The live world model behind the clearance window when local_clearance.world_model is octomap:
// every laser, sonar, infrared and bumper reading goes into one OctoMap (ray-cast clearing,
// log-odds per sensor), and OctoMap's change detection says which voxels changed state since
// the last frame. The window cares about columns of the base's height band: a column is an
// obstacle while any of its band voxels is occupied. finish_frame() turns the changed voxels and
// the frame's hits into column events, which are all the window needs to follow the tree.
//
// OctoMap allocates (node creation, change-detection entries): this runs on the step's thread
// of a simulation only through the window (see LocalClearanceMap), and the step's allocation
// test counts it. The evidence decays: a column no reading hit for forget_after_s is forgotten
// (its voxels deleted), and voxels outside the rolling bounds around the robot are deleted.
#include <cstdint>
#include <memory>
#include <vector>

#include "walkmate/core/geometry.hpp"
#include "walkmate/core/sensor_layout.hpp"

namespace walkmate::perception_detail {

struct OctomapWorldConfig {
  double resolution_m = 0.05;
  Vec2 anchor;                   // map point of the global cell lattice's (0, 0) corner
  double band_min_z_m = 0.0, band_max_z_m = 0.4;  // the height band of the base
  double laser_hit = 0.75, laser_miss = 0.35;
  double sonar_hit = 0.6, sonar_miss = 0.45;
  double infrared_hit = 0.6;
  double clamp_min = 0.35, clamp_max = 0.85;
  double forget_after_s = 10.0;  // a column no reading hit for this long is forgotten
  double rolling_half_extent_m = 3.5;  // voxels farther than this (per axis) from the robot go
};

/// One column's news from a frame: its state now, and whether a reading hit it.
struct ColumnEvent {
  std::int64_t gx = 0, gy = 0;  // global cell of the lattice
  bool occupied = false;        // some band voxel of the column is occupied now
  bool hit = false;             // a reading of this frame hit an occupied voxel of it
  bool laser = false;           // ... a laser's
  double stamp = 0.0;           // the hit's stamp
};

class OctomapWorld {
 public:
  OctomapWorld();
  ~OctomapWorld();
  OctomapWorld(const OctomapWorld&) = delete;
  OctomapWorld& operator=(const OctomapWorld&) = delete;

  void configure(const OctomapWorldConfig& config);

  // One frame: begin_frame(), the readings (validated by the caller), finish_frame().
  void begin_frame();
  /// A beam from the sensor to `end` (map frame, at the sensor's height): free cells up to it,
  /// the end cell occupied when hit.
  void laser_beam(Vec2 origin, Vec2 end, double height_m, bool hit, double stamp);
  /// Commits the beams given since the last commit (one laser frame: each cell updated once).
  void commit_laser();
  /// A sonar echo at range r (or no echo: r >= range_max) of the sensor at map_T_sensor.
  void sonar(const Pose2& map_T_sensor, const SonarSpec& spec, double r, double stamp);
  void infrared(const Pose2& map_T_sensor, const InfraredSpec& spec, bool fired, double stamp);
  /// A pressed bumper: the cell just outside the shell, at the bumper, is certainly occupied.
  void bumper(const Pose2& map_T_bumper, double height_m, double stamp);
  /// Collects the column events of the frame (changed state, hits on occupied voxels), forgets
  /// stale columns and applies the rolling bounds around robot_map. Resets change detection.
  void finish_frame(double now, Vec2 robot_map);
  const std::vector<ColumnEvent>& events() const noexcept;

  /// Voxels of the band changed by the last frame (what change detection reported).
  std::size_t changed_voxels() const noexcept;
  std::size_t leaf_count() const noexcept;
  /// P(occupied) of the voxel at a map point and height, or a negative number when unknown.
  double probability(Vec2 map_point, double z) const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace walkmate::perception_detail
