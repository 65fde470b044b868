#pragma once
// Deleting one leaf of an OcTree safely (LiveMap's maintenance, the window's world model).
#include <octomap/OcTree.h>

namespace walkmate::perception_detail {

// OcTree::deleteNode() leaves an emptied parent with an allocated (all-null) children array and
// then deletes that parent with plain `delete`, which OctoMap 1.9.7's node destructor asserts
// against (and otherwise leaks). This walk removes a leaf the same way but first gives an
// emptied node back its "leaf" form: eight fresh equal children, which pruneNode() then frees
// together with the array.
inline bool erase_below(octomap::OcTree& tree, octomap::OcTreeNode* node, unsigned depth, unsigned target,
                        const octomap::OcTreeKey& key) {
  if (depth == target) return true;
  const unsigned pos = octomap::computeChildIdx(key, static_cast<int>(tree.getTreeDepth() - 1 - depth));
  if (!tree.nodeChildExists(node, pos)) return false;
  octomap::OcTreeNode* child = tree.getNodeChild(node, pos);
  if (!erase_below(tree, child, depth + 1, target, key)) return false;
  if (depth + 1 < target) {
    // child lost its last child below: it holds an empty children array.
    for (unsigned i = 0; i < 8; ++i) tree.createNodeChild(child, i);
    tree.pruneNode(child);
  }
  tree.deleteNodeChild(node, pos);
  return !tree.nodeHasChildren(node);
}

/// Deletes the leaf of `key` at `depth` (the tree's depth for a full-resolution cell).
inline void erase_leaf(octomap::OcTree& tree, const octomap::OcTreeKey& key, unsigned depth) {
  if (tree.getRoot() == nullptr || depth == 0) return;
  erase_below(tree, tree.getRoot(), 0, depth, key);
}

}  // namespace walkmate::perception_detail
