#pragma once
// The exact footprint queries over a mask of obstacle cells, shared by FootprintClearance (the
// prior map) and LocalClearanceMap (the live window). Cells outside the mask are obstacles.
#include <cstdint>

#include "walkmate/clearance/clearance_types.hpp"
#include "walkmate/clearance/distance_field.hpp"
#include "walkmate/clearance/footprint.hpp"
#include "clearance/fcl_narrow_phase.hpp"
#include "clearance/polygon_box.hpp"

namespace walkmate::clearance_detail {

struct CellMask {
  const std::uint8_t* data = nullptr;  ///< width x height, row-major, non-zero = obstacle
  int width = 0, height = 0;
  double resolution = 0.0;
  Pose2 map_T_grid;

  bool obstacle(int c, int r) const noexcept {
    return c < 0 || r < 0 || c >= width || r >= height ||
           data[static_cast<std::size_t>(r) * static_cast<std::size_t>(width) + static_cast<std::size_t>(c)] != 0;
  }
  Box box(int c, int r) const noexcept {
    return {c * resolution, r * resolution, (c + 1) * resolution, (r + 1) * resolution};
  }
};

/// Exact signed clearance. The field (built over the same cells) bounds the search: the true
/// clearance is at most the field distance at the base origin plus one cell, so only cells within
/// that distance plus the circumscribed radius are examined; none beyond `range_m`.
ClearanceResult query_clearance(const CellMask& m, const DistanceField& field, const Footprint& fp,
                                const Pose2& map_T_base, double range_m) noexcept;

/// The same query with FCL as the narrow phase: the distance field and the cheap bounds pick the
/// candidate cells, FCL's GJK / EPA (libccd) computes their signed distances. counts (optional)
/// receives what FCL did.
ClearanceResult query_clearance_fcl(const CellMask& m, const DistanceField& field, const Footprint& fp,
                                    const FclNarrowPhase& narrow, const Pose2& map_T_base, double range_m,
                                    NarrowPhaseCounts* counts = nullptr) noexcept;

/// Exact contact test (touching counts as contact).
bool query_collision(const CellMask& m, const DistanceField& field, const Footprint& fp,
                     const Pose2& map_T_base) noexcept;

/// Exact swept-polygon query along a direction (unit or not; zero gives distance 0, no hit).
SweepResult query_sweep(const CellMask& m, const Footprint& fp, const Pose2& map_T_base, Vec2 direction,
                        DirectionFrame frame, double max_distance_m) noexcept;

}  // namespace walkmate::clearance_detail
