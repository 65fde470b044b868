#pragma once
// Finding an OcTree leaf at full depth fast (LiveMap's scans, the window's world model).
// OcTree::updateNode() walks the tree twice (a search for its early abort, then the update); a
// cell that already exists at full depth is found once and updated in place instead, which is
// most cells in steady state. Successive cells of a reading are neighbours, so the walk
// remembers the node 4 levels above the leaves (a 16^3-cell block) and starts there when the
// next key is in the same block. Valid while no node is deleted: forget() before any deletion.
#include <octomap/OcTree.h>

namespace walkmate::perception_detail {

class OctreeLeafFinder {
 public:
  /// The leaf of k at full depth, or nullptr when it does not exist there (missing or pruned).
  octomap::OcTreeNode* find(octomap::OcTree& tree, const octomap::OcTreeKey& k) {
    const unsigned depth = tree.getTreeDepth(), block_depth = depth - kCacheLevels;
    const octomap::OcTreeKey bk(static_cast<octomap::key_type>(k[0] >> kCacheLevels),
                                static_cast<octomap::key_type>(k[1] >> kCacheLevels),
                                static_cast<octomap::key_type>(k[2] >> kCacheLevels));
    octomap::OcTreeNode* node = tree.getRoot();
    unsigned d = 0;
    if (block_ && bk == block_key_) {
      node = block_;
      d = block_depth;
    }
    for (; node && d < depth; ++d) {
      const unsigned pos = octomap::computeChildIdx(k, static_cast<int>(depth - 1 - d));
      if (!tree.nodeChildExists(node, pos)) return nullptr;
      node = tree.getNodeChild(node, pos);
      if (d + 1 == block_depth) {
        block_ = node;
        block_key_ = bk;
      }
    }
    return node;
  }
  void forget() noexcept { block_ = nullptr; }

 private:
  static constexpr unsigned kCacheLevels = 4;
  octomap::OcTreeNode* block_ = nullptr;
  octomap::OcTreeKey block_key_;
};

}  // namespace walkmate::perception_detail
