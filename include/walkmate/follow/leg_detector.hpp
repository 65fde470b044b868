#pragma once
// Leg detection in horizontal laser scans (Arras et al. style geometry, tuned for sparse data):
// ranges -> map-frame points (SensorLayout + robot pose) -> segments split at range jumps ->
// leg-sized segments that stand in front of their background -> pairs of legs or single legs /
// body-wide blobs as person candidates.
//
// Pepper's horizontal lasers have 15 beams over 60 degrees (about 4 degrees apart), so at 1-2 m
// a leg is hit by 1 or 2 beams. A segment's true width is therefore only bounded: it is at least
// the chord between its end points and at most that plus one beam gap on each side. The shape
// test accepts a segment when that interval meets the leg (or body) width range. Dense lasers
// (180-720 beams) give tight intervals and the same test becomes a plain width test.
//
// configure() may allocate and throws InputError; detect() is noexcept and allocation-free.
#include <array>
#include <string>
#include <vector>

#include "walkmate/core/geometry.hpp"
#include "walkmate/core/sensor_data.hpp"
#include "walkmate/core/sensor_layout.hpp"
#include "walkmate/core/status.hpp"
#include "walkmate/follow/detections.hpp"

namespace walkmate {

/// The most beams one laser may have for this detector (a 0.25-degree 180-degree scanner).
inline constexpr int kMaxDetectorBeams = 1440;

struct LegDetectorConfig {
  /// Consecutive points further apart than this start a new segment (m). Above Pepper's beam
  /// spacing on a facing wall at 2 m (0.14 m) plus noise; a leg closer than this to a wall
  /// merges with it and is not seen (the price of not cutting walls into leg-sized pieces).
  double jump_distance_m = 0.18;
  double leg_width_min_m = 0.05;  ///< a leg's width across the line of sight
  double leg_width_max_m = 0.25;
  double body_width_min_m = 0.25; ///< a blob of body width (legs together, a skirt, a body)
  double body_width_max_m = 0.70;
  /// Two legs closer than this (centre to centre) are one person (m).
  double pair_distance_max_m = 0.6;
  /// A segment is a leg only when the beam next to it on one side sees at least this much further
  /// (or nothing) and on the other side too, or something nearer that hides part of it (the
  /// other leg): it stands free in front of its background (m).
  double background_margin_m = 0.15;
  /// Ranges below this are ignored (the robot's own shell and the sensor's blind zone, m).
  double min_range_m = 0.15;
  /// Candidates further than this from the robot are ignored (m).
  double max_range_m = 8.0;
  /// Segments with more points than this are walls or furniture, whatever their width.
  int max_segment_points = 60;
  /// Track hints (see set_hints()): a leg within this distance of a tracked person pairs only
  /// with another leg near that same person, and legs near no one only with each other (m):
  /// people walking side by side, or a stranger's leg beside the person's one visible leg, would
  /// otherwise merge. A contour whose points lie near two tracked people is cut between them.
  double hint_radius_m = 0.4;
};

/// Empty when valid; else "follow.detector.<key> = value: rule".
std::string check(const LegDetectorConfig& c);

/// A segment that passed the leg or body shape test (diagnostics and tests).
struct LegSegment {
  Vec2 centre;              ///< estimated centre of the leg/body (map frame)
  double width_min_m = 0.0; ///< the width interval the beams allow
  double width_max_m = 0.0;
  double range_m = 0.0;
  int points = 0;
  int laser = 0;
  bool body_sized = false;  ///< true: body-wide blob; false: leg-sized
};

/// A read-only view of one laser's ranges (beam 0 first, as LaserFrame).
struct ScanView {
  const float* ranges = nullptr;
  int count = 0;
};

class LegDetector {
 public:
  /// Takes the lasers of the layout (every laser is treated as horizontal). Throws InputError
  /// for an invalid config or a laser with more than kMaxDetectorBeams beams.
  void configure(const SensorLayout& layout, const LegDetectorConfig& config);
  bool configured() const noexcept { return configured_; }
  const LegDetectorConfig& config() const noexcept { return config_; }

  /// One pass over the scans, scans[i] belonging to layout laser i (a laser whose view has
  /// count 0 is skipped). Candidates are written to out (nearest first when there are more than
  /// fit). Returns ok; input_invalid_laser for a wrong beam count or a NaN/negative range and
  /// input_invalid_odometry for a non-finite pose (out is then empty); not_configured before
  /// configure().
  Status detect(const Pose2& map_T_base, const ScanView* scans, int scan_count, PersonCandidates& out) noexcept;
  /// The same over a SensorFrame: lasers that are not fresh (older than timeout_s at now) are
  /// skipped; input_stale_laser when none is fresh.
  Status detect(const Pose2& map_T_base, const SensorFrame& frame, double now, double timeout_s,
                PersonCandidates& out) noexcept;

  /// Where tracked people are expected (map frame) for the next detect(): pairing does not join
  /// legs that belong to two different people, and one contour over two people is cut in two.
  /// At most kMaxHints; an empty set switches it off.
  static constexpr int kMaxHints = 32;
  void set_hints(const Vec2* positions, int count) noexcept;

  /// The segments of the last detect() that passed the shape test.
  int segment_count() const noexcept { return segment_count_; }
  const LegSegment& segment(int i) const noexcept { return segments_[static_cast<std::size_t>(i)]; }

 private:
  void scan_segments(int laser, const Pose2& map_T_base, const ScanView& scan) noexcept;
  // first..last are beam indices that may run past the end of a full ring (taken modulo).
  void consider_segment(int laser, int first, int last, const Pose2& map_T_sensor, double beam_gap, bool ring) noexcept;
  // The shape test of one contour (or piece of one) that stands free; adds it to segments_.
  void shape_segment(int laser, int first, int last, const Pose2& map_T_sensor, double beam_gap) noexcept;
  int nearest_hint(Vec2 p) const noexcept;  // -1: none within hint_radius_m
  void pair_segments(PersonCandidates& out) noexcept;

  LegDetectorConfig config_;
  std::vector<LaserSpec> lasers_;
  std::vector<Vec2> points_;       // map-frame points of the current laser (preallocated)
  std::vector<float> ranges_;      // cleaned ranges of the current laser (+inf = no return)
  std::vector<LegSegment> segments_;
  std::vector<bool> used_;                   // segment already paired (pair_segments)
  std::vector<int> owner_;                   // nearest hint per segment, -1 none
  std::vector<PersonCandidate> candidates_;  // all candidates before the nearest are kept
  int segment_count_ = 0;
  int candidate_count_ = 0;
  std::array<Vec2, kMaxHints> hints_{};
  int hint_count_ = 0;
  bool configured_ = false;
};

}  // namespace walkmate
