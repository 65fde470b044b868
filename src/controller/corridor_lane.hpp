#pragma once
// Whether the corridor's lead has its way clear: the footprint's lane along u_c, as long as the
// base needs to react for the blend's horizon and brake (stopping_zone_m) at the speed the person
// pushes for (not the lead's or the command's: a held base must not creep on into a zone that
// shrinks with its own speed), holds nothing in the local clearance map. Near an obstacle whose nearest point lies ahead (the mouth of a gap, a
// corner the corridor bends round) every forward motion points partly at it; the blend may then
// keep the corridor's share of that motion (BlendInput::corridor_lane_clear) only when this lane
// shows that going along the corridor does not run into it.
#include "walkmate/clearance/local_clearance_map.hpp"
#include "walkmate/core/geometry.hpp"

namespace walkmate {

/// noexcept and allocation-free (one footprint sweep); false for a standing lead or T <= 0.
/// pushed_speed_mps: the speed of the person's push u_h (the lane is at least u_c's own).
bool corridor_lane_clear(const LocalClearanceMap& clearance, const Pose2& map_T_base, const Twist2& u_c,
                         double pushed_speed_mps, double T, double stop_distance_m, double max_accel_mps2) noexcept;

}  // namespace walkmate
