#pragma once
// The live 3D occupancy map of the robot's surroundings (an OctoMap behind a pimpl) plus the
// static prior map of the building, projected into the base's height band as a 2D grid for
// clearance and planning.
//
// Threading: OctoMap allocates nodes on every update, so LiveMap is NOT real-time safe. It runs
// on a mapping thread (sensor callbacks at 6.66-10 Hz, maintain() at 1-2 Hz, project() when the
// planner wants a new grid); the 50 Hz control step reads only the last projected grid or
// distance field, handed over through a double buffer. LiveMap itself is not thread-safe: one
// thread owns it.
//
// Evidence model: log-odds per cell, OctoMap style. The prior is kept apart from the live tree:
// live evidence decays back to unknown (a person who walked away leaves no ghost), the prior
// never does. project() combines them: a prior obstacle always stays an obstacle (sensor noise
// or glass never erases a wall); a live obstacle wins over prior free space; live free space
// wins over prior unknown.
#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "walkmate/core/geometry.hpp"
#include "walkmate/core/sensor_data.hpp"
#include "walkmate/core/sensor_layout.hpp"
#include "walkmate/core/stamped.hpp"
#include "walkmate/core/status.hpp"
#include "walkmate/map/occupancy_grid.hpp"
#include "walkmate/perception/perception_config.hpp"

namespace walkmate {

/// Why an input was rejected (each is counted; a rejected input never touches the map).
enum class RejectReason : std::uint8_t {
  range_nan = 0,       ///< a laser range is NaN
  range_negative,      ///< a laser range is negative or -inf
  beam_count,          ///< a laser frame's beam count differs from its layout entry
  time_backwards,      ///< a source's stamp is older than its previous one
  time_not_finite,     ///< a stamp is +-inf
  pose_not_finite,     ///< the robot (sensor) pose is not finite
  sonar_invalid,       ///< a sonar range is NaN, negative or -inf
  sensor_index,        ///< no such sensor in the layout
  count
};
inline constexpr int kRejectReasonCount = static_cast<int>(RejectReason::count);
const char* to_string(RejectReason r) noexcept;

struct RejectCounts {
  std::array<std::uint64_t, kRejectReasonCount> by_reason{};
  std::uint64_t operator[](RejectReason r) const { return by_reason[static_cast<std::size_t>(r)]; }
  std::uint64_t total() const;
};

/// A planar scan with arbitrary, evenly spaced beams (e.g. a CARMEN FLASER record): beam i
/// points at angle_min + i * angle_increment in the sensor frame.
struct ScanView {
  Pose2 map_T_sensor;
  double height_m = 0.3;
  double angle_min = -0.5 * kPi;
  double angle_increment = kPi / 180.0;
  const float* ranges = nullptr;
  int count = 0;
  double range_min_m = 0.0;   ///< readings below: no information, skipped
  double range_max_m = 80.0;  ///< readings at or beyond (or +inf): no return
  /// Whether a no-return reading carves free space up to the usable range. Off for logs whose
  /// "no return" mostly means a window or glass door: carving would free the outside.
  bool carve_no_return = true;
};

class LiveMap {
 public:
  LiveMap();
  ~LiveMap();
  LiveMap(LiveMap&&) noexcept;
  LiveMap& operator=(LiveMap&&) noexcept;
  LiveMap(const LiveMap&) = delete;
  LiveMap& operator=(const LiveMap&) = delete;

  /// Sets parameters and sensors; clears the live map and the per-source time stamps (keeps
  /// the prior if the resolution is unchanged). Throws InputError when check() fails.
  void configure(const PerceptionConfig& config, const SensorLayout& layout);
  bool configured() const noexcept;
  const PerceptionConfig& config() const noexcept;
  const SensorLayout& layout() const noexcept;

  // --- static prior ----------------------------------------------------------------------
  /// The building's map (map_server), sampled at cell centres in project().
  void set_prior(const OccupancyGrid& prior);
  /// An OctoMap file (.bt binary or .ot full) as prior. Throws InputError naming the file.
  void load_octomap_file(const std::string& path);
  void clear_prior();
  bool has_prior() const noexcept;

  // --- sensor insertion (mapping thread; see the header comment) --------------------------
  /// Inserts one laser frame measured at map_T_base. Beams are carved free up to the reading
  /// and their end marked occupied; a reading at or beyond range_max (or +inf) carves to
  /// range_max and marks nothing; a reading below range_min says nothing and is skipped.
  /// A frame with the stamp of the previous one is a repeat and is skipped (Status::ok).
  /// Rejected (map untouched, counted): NaN or negative ranges, wrong beam count
  /// (input_invalid_laser), stamp going backwards or infinite (input_invalid_time), pose not
  /// finite (input_invalid_odometry).
  Status insert_laser(int laser_index, const Stamped<LaserFrame>& frame, const Pose2& map_T_base);
  /// Sonar echo: free inside the cone up to the echo, a weak obstacle arc at the echo. No echo
  /// (at or beyond range_max, +inf): free up to range_max. Invalid: input_invalid_sonar.
  Status insert_sonar(int sonar_index, const Stamped<SonarReading>& reading, const Pose2& map_T_base);
  /// Bumpers: a pressed bumper is a certain obstacle just outside the shell at the bumper.
  /// Infrared: a spot that fires is an obstacle somewhere on its axis within range (evidence on
  /// the whole axis); a silent spot carves its axis free.
  Status insert_contacts(const Stamped<ContactSensors>& contacts, const Pose2& map_T_base);
  /// Every source of the frame whose stamp is new (repeats of earlier cycles are skipped).
  /// Returns the first rejection, or ok; the valid sources are inserted regardless.
  Status insert(const SensorFrame& frame, const Pose2& map_T_base);
  /// A generic scan (its own time source). Same rules as insert_laser; readings beyond
  /// config().max_scan_range_m count as no return.
  Status insert_scan(const ScanView& scan, double stamp);

  // --- periodic maintenance (bounded; call at 1-2 Hz, never per scan) ----------------------
  /// Decays live evidence for the time since the last call, deletes cells outside the rolling
  /// bounds around robot_map, then updates inner nodes and prunes.
  void maintain(double now, Vec2 robot_map);

  // --- output -------------------------------------------------------------------------------
  /// Projects the height band (prior + live) into grid. An empty grid is first sized to cover
  /// the live map and the prior, aligned with the map's cells; otherwise its geometry is kept.
  void project(OccupancyGrid& grid) const;
  /// Live evidence only, at a 3D point of the map frame.
  Cell live_cell(Vec2 p, double z) const;
  /// Live occupancy probability at a 3D point, or a negative number when never seen.
  double live_probability(Vec2 p, double z) const;
  /// Writes the live map to an OctoMap .bt file (inner nodes updated first). Throws InputError.
  void write_bt(const std::string& path);

  std::size_t leaf_count() const noexcept;
  /// Bytes used by the live OctoMap (OctoMap's own estimate).
  std::size_t memory_bytes() const noexcept;
  const RejectCounts& rejected_counts() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace walkmate
