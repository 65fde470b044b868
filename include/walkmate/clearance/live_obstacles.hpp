#pragma once
// A snapshot of the live obstacles the lasers see around the robot that the prior map does not
// hold (a chair left in a corridor, a person standing in the way): map-frame centres of the
// live-hit cells of the LocalClearanceMap's window. Fixed capacity and trivially copyable, so
// the control step can fill it and hand it to the planner's worker without allocating.
#include <array>
#include <type_traits>

#include "walkmate/core/geometry.hpp"

namespace walkmate {

struct LiveObstacles {
  /// A 6 x 6 m window at 5 cm holds 14400 cells; live hits off the prior's walls are a few
  /// hundred (the lasers' beams end on an object's near side only).
  static constexpr int kCapacity = 1024;
  std::array<Vec2, kCapacity> points{};  ///< map-frame cell centres, window row-major order
  int count = 0;                         ///< valid entries of points
  double cell_size = 0.0;                ///< side of each point's square cell (m)
  double stamp = 0.0;                    ///< time of the window update they come from (s)
  /// More live cells than kCapacity: only the ones nearest the robot (Chebyshev rings) are kept.
  bool truncated = false;
};
static_assert(std::is_trivially_copyable<LiveObstacles>::value, "handed over by plain copies");

}  // namespace walkmate
