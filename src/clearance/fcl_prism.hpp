#pragma once
// The footprint as FCL sees it: the polygon extruded over the shell's height band. Internal (FCL
// types stay out of the public headers); the step's narrow phase and the octree oracle share it.
#include <memory>

#include <fcl/geometry/shape/convex.h>

#include "walkmate/clearance/footprint.hpp"

namespace walkmate::clearance_detail {

/// The footprint extruded over [z_min, z_max] as an fcl::Convex (2n vertices, n + 2 faces), in
/// the base frame. Allocates.
std::shared_ptr<fcl::Convexd> make_prism(const Footprint& fp);

}  // namespace walkmate::clearance_detail
