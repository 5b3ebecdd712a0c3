#pragma once

#include <QColor>
#include <vector>

#include "core/mesh/tri_mesh.h"
#include "core/partition/partition_tree.h"

namespace fm::ui {

// The colours of a mesh coloured by partition (seed 000, slide 25: colour denotes membership in
// a common partition). Leaves take the qualitative palette, coloured greedily so that leaves whose
// boxes touch (sides or corners) never share a colour; merge zones take neutral greys, one per
// depth (darkest at the root), so a merge never looks like a leaf and nodes that share triangle
// edges (a node and its ancestors or descendants) always differ. Without a cut tree every tag
// takes a palette colour by its value.
struct PartitionPalette {
  std::vector<QColor> colours;  // leaf colours first, then one grey per merge depth
  int leafColours = 0;          // colours[0, leafColours) are the leaves'
  std::vector<int> ofTag;       // tag -> index into colours; -1 for a tag of no node
  bool fromTree = false;
  // Nodes (or tags without a tree) that made triangles of the mesh.
  int leaves = 0;
  std::vector<int> mergesAtDepth;  // inner nodes with triangles, by depth
  // With a tree: its leaves and inner nodes by depth, and which nodes (by id) made triangles, so
  // a growing mesh is counted by its new triangles only (addMade).
  int treeLeaves = 0;
  std::vector<int> treeMergesAtDepth;
  std::vector<char> made;

  // The index of a triangle's colour; -1 when its tag is unknown.
  int indexOfTag(int tag) const {
    return tag >= 0 && tag < static_cast<int>(ofTag.size()) ? ofTag[static_cast<size_t>(tag)]
                                                            : (fromTree ? -1 : tagFallback(tag));
  }
  int tagFallback(int tag) const { return ((tag % leafColours) + leafColours) % leafColours; }
};

PartitionPalette partitionPalette(const TriMesh& mesh, const PartitionTree* tree);

// Counts the nodes of the triangles from firstTriangle on that were not counted yet (a mesh
// that grew by these triangles). Only for a palette made from a tree.
void addMade(PartitionPalette& palette, const TriMesh& mesh, const PartitionTree* tree,
             int firstTriangle);

// Leaves whose boxes touch along a side or at a corner: the partitions a viewer sees as
// neighbours (leaves never share triangle edges: merge zones lie between them).
bool leafBoxesTouch(const BBox& a, const BBox& b, double tolerance);

}  // namespace fm::ui
