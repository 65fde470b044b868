#pragma once
// Driving into what no laser sees (docs/method.md finding 3). Pushed at the front shoulders the
// base drives reversed, its back leading, and Pepper has no laser there: the rear wedge (about
// 131-229 deg) holds only the back sonar, and the live map behind holds nothing else (a laser
// hit seen earlier has decayed, and a close sonar arc overlaps the shell, so the clearance's
// direction to it means little). Boxes and people behind were crept into. For each sonar that
// faces a direction no laser's field of view covers, the command's component along the sonar's
// axis is held to the speed whose stopping zone,
//   stop_distance + v T + v^2 / (2 max_accel),
// fits the free range the echo reports beyond the shell (no echo: the sonar's range). The other
// components stay the blend's: a base stopped short of a box can still slide or turn round it.
#include "walkmate/clearance/footprint.hpp"
#include "walkmate/core/geometry.hpp"
#include "walkmate/core/sensor_data.hpp"
#include "walkmate/core/sensor_layout.hpp"

namespace walkmate {

/// What the limit did this step.
struct BlindLeadResult {
  bool limited = false;  ///< the command's component into a blind direction was reduced
  bool blocked = false;  ///< ... to nothing: the echo lies within the stop distance of the shell
};

/// True when no laser of the layout has the direction (base frame, rad) in its field of view.
bool unseen_by_lasers(const SensorLayout& layout, double direction_rad) noexcept;

/// Scales the linear part of `proposed` (base frame) in place. T <= 0 switches it off. A sonar
/// never heard from leaves no room. noexcept and allocation-free.
BlindLeadResult blind_lead_limited(Twist2& proposed, const SensorLayout& layout, const SensorFrame& sensors,
                                   const Footprint& footprint, double T, double stop_distance_m,
                                   double max_accel_mps2) noexcept;

}  // namespace walkmate
