#pragma once
// FCL as the narrow phase of the footprint clearance: Pepper's shell prism (an fcl::Convex made
// once) against an obstacle cell's column (one fcl::Box made once, placed per candidate), through
// FCL's libccd GJK (contact or separation; separated: distance and witness points) and, with
// epa_depth, EPA (the penetration depth in contact). The distance field's broad phase picks the
// candidates (cell_queries.cpp). Internal: the FCL types stay in the .cpp.
//
// Allocations: none when separated or without epa_depth. EPA allocates in contact (about 100
// operator new per contacting cell in FCL's std::unordered_set bookkeeping, plus libccd's
// polytope): the real-time default leaves the depth of a contact FCL found to the closed form.
#include <memory>

#include "clearance/polygon_box.hpp"
#include "walkmate/clearance/footprint.hpp"

namespace walkmate::clearance_detail {

/// An obstacle cell the broad phase kept, with a lower bound of its signed distance.
struct CellCandidate {
  double lower_bound = 0.0;
  Box box{};
  int col = 0, row = 0;
};

/// The nearest cell so far. Only a signed distance <= distance's start value counts (the caller's
/// limit: beyond it the scan proves nothing); ties keep the first.
struct NearestCell {
  double distance = 0.0;
  bool found = false;
  PairResult pair;
  int col = -1, row = -1;
};

/// What FCL said about a pair.
enum class FclAnswer {
  separated,  ///< GJK's distance and witnesses
  contact,    ///< with epa_depth: EPA's depth (negative) and witnesses; without: no depth (libccd's -1)
  none,       ///< no answer (EPA failed: its -1, an exception; or a bare touch without a direction)
};

/// What the narrow phase did, for the benchmark and the tests.
struct NarrowPhaseCounts {
  int fcl_calls = 0;
  /// Contacts GJK found whose depth the closed form gave (no epa_depth).
  int analytic_depths = 0;
  /// FCL gave no answer (EPA failed: its -1, an exception, or no direction at a bare touch): the
  /// analytic pair answered for that cell.
  int fallbacks = 0;
};

class FclNarrowPhase {
 public:
  /// The prism of fp and a column of cell_size_m x cell_size_m (the cells' side) for distances
  /// up to max_distance_m. The column reaches twice that (plus the shell's diameter) above and
  /// below the shell's band: EPA's smallest 3D translation is then horizontal, and libccd's GJK
  /// distance does not stop early (its progress test compares the new support point's norm, not
  /// its projection, with the distance: against a column only as tall as the band, 28 % of the
  /// pairs out to 1.5 m come out up to 0.14 m too far, measured). Allocates; throws what FCL throws for an invalid prism.
  FclNarrowPhase(const Footprint& fp, double cell_size_m, double max_distance_m, bool epa_depth);
  ~FclNarrowPhase();
  FclNarrowPhase(const FclNarrowPhase&) = delete;
  FclNarrowPhase& operator=(const FclNarrowPhase&) = delete;

  double cell_size() const noexcept;
  /// Half the height of the cell's column, centred on the shell's band.
  double column_half_height() const noexcept;

  /// Runs FCL on candidates [0, n) in their order (sorted by lower bound) until the next lower
  /// bound exceeds best.distance, keeping the nearest in best. poly is the footprint placed at
  /// grid_T_base (the closed form's input, for a contact's depth without epa_depth and when FCL
  /// gives no answer). Witnesses in the grid frame.
  void nearest(const PlacedPolygon& poly, const Pose2& grid_T_base, const CellCandidate* candidates, int n,
               NearestCell& best, NarrowPhaseCounts* counts) const noexcept;

  /// One pair through FCL alone; out is set when the answer carries a distance.
  FclAnswer pair(const Pose2& grid_T_base, const Box& b, PairResult& out) const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace walkmate::clearance_detail
