#pragma once
// The "raw FCL octree" reference: the footprint as an fcl::Convex prism against an fcl::OcTree
// built from the grid's obstacle cells (columns of voxels over the height band). Internal (FCL
// and OctoMap types stay out of the public headers); the tests prove the analytic queries
// equal to it and the benchmark measures it side by side. Not real-time: FCL allocates.
#include <memory>

#include <fcl/fcl.h>
#include <octomap/OcTree.h>

#include "clearance/fcl_prism.hpp"
#include "walkmate/clearance/clearance_types.hpp"
#include "walkmate/clearance/footprint.hpp"
#include "walkmate/map/occupancy_grid.hpp"

namespace walkmate::clearance_detail {

struct OctreeBuildOptions {
  bool unknown_is_obstacle = true;
  /// Insert with OctoMap's lazy evaluation (inner nodes not updated while inserting).
  bool lazy = true;
  /// Call updateInnerOccupancy() after a lazy insertion. false reproduces the docs/ARCHITECTURE.md pitfall:
  /// stale inner nodes (log-odds 0) that FCL reads as free, hiding every obstacle.
  bool update_inner = true;
  /// Voxel columns span [z_min - pad, z_max + pad] so the vertical penetration depth is never
  /// smaller than the horizontal one (FCL's EPA reports the smallest in 3D).
  double vertical_pad_m = 0.3;
  /// Merge full octants after building (fewer, larger boxes: faster, same union). Keep false
  /// when comparing penetration depths per cell (a merged box has a larger depth).
  bool prune = true;
};

class FclOctreeReference {
 public:
  /// Builds the octree in the grid frame (voxels aligned with the grid cells).
  void build(const OccupancyGrid& grid, const Footprint& fp, const OctreeBuildOptions& options = {});

  /// Signed distance with witness points (nearest points sorted by which one lies on the
  /// footprint, because FCL can return them swapped). In contact FCL's own signed distance for an
  /// octree is the depth of the *first* contact its collide() finds (num_max_contacts = 1), not
  /// the deepest: the wrapper asks collide() for every contact and reports minus the largest
  /// penetration depth, the same definition as walkmate's per-cell result. FCL computes each
  /// contact's depth with libccd's MPR, which is not the minimal translation: it can only be
  /// deeper than the exact value (measured up to about 0.05 m on the Intel lab; GST_INDEP
  /// returns no depth for convex-box at all).
  ClearanceResult distance(const Pose2& map_T_base) const;
  bool collide(const Pose2& map_T_base) const;

  const octomap::OcTree& octree() const { return *octree_; }
  const fcl::CollisionObjectd& tree_object() const { return *tree_object_; }
  /// The footprint placed at map_T_base, in the octree's (grid) frame.
  fcl::CollisionObjectd robot_object(const Pose2& map_T_base) const;

 private:
  Footprint footprint_;
  Pose2 map_T_grid_;
  std::shared_ptr<octomap::OcTree> octree_;
  std::shared_ptr<fcl::OcTreed> fcl_tree_;
  std::shared_ptr<fcl::Convexd> prism_;
  std::unique_ptr<fcl::CollisionObjectd> tree_object_;
};

}  // namespace walkmate::clearance_detail
