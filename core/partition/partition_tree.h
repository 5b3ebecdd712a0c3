#pragma once

#include <array>
#include <vector>

#include "core/domain/domain.h"
#include "core/domain/domain_topology.h"
#include "core/geometry/bbox.h"
#include "core/operation/step_event.h"
#include "core/partition/partition_options.h"
#include "core/sizing/size_field.h"

namespace fm {

// One node of the divide-and-conquer cut tree (seed 000, slides 22-24). A leaf meshes its part of
// the domain with the advancing front restricted to its wall; an inner node merges what its two
// children exposed, under its own wall; the root has no wall and closes the mesh.
struct PartitionNode {
  int id = -1;      // 1 = the root, numbered breadth first; the tag of the triangles it makes
  int parent = -1;  // -1 for the root
  std::array<int, 2> children{-1, -1};  // inner nodes: the low and the high side of the cut
  int depth = 0;
  int height = 0;  // 0 for a leaf, else one more than its higher child
  // Every vertex of its triangles lies strictly inside its box (the walls: so siblings never
  // touch), and farther than zone[i] local sizes from side i (x min, x max, y min, y max): the
  // empty zone, options.emptyZone beside a cut, 0 on the sides of the root's box.
  BBox box;
  std::array<double, 4> zone{0.0, 0.0, 0.0, 0.0};
  bool walled = true;  // false for the root only: it has no wall and closes the mesh
  // The box less its empty zones at the mean size along each side: where its triangles go, to
  // draw (exact for a uniform size).
  BBox wall;
  int axis = -1;  // inner nodes: the cut is the line x = cut (axis 0) or y = cut (axis 1)
  double cut = 0.0;
  double zoneWidth = 0.0;  // inner nodes: the empty zone beside the cut, at the mean size along it
  double expectedTriangles = 0.0;  // in its box: the area inside the domain over sqrt(3)/4 h^2

  // Its own start, besides what its children hand up. An edge or an isolated vertex belongs to
  // the deepest node whose box holds it strictly inside; it is an obstacle for the deeper nodes
  // whose boxes it passes through.
  std::vector<DirectedEdge> edges;      // domain front edges (meshed region on the left)
  std::vector<int> freeVertices;        // isolated domain vertices
  std::vector<DirectedEdge> obstacles;  // edges of its ancestors that pass through its wall
  bool seeded = false;  // a leaf inside the domain with no front: it starts from one triangle

  bool leaf() const { return children[0] < 0; }
};

struct PartitionTree {
  std::vector<PartitionNode> nodes;  // nodes[id - 1]
  double expectedTriangles = 0.0;    // the whole domain's

  int size() const { return static_cast<int>(nodes.size()); }
  const PartitionNode& node(int id) const { return nodes[static_cast<size_t>(id - 1)]; }
  PartitionNode& node(int id) { return nodes[static_cast<size_t>(id - 1)]; }
  const PartitionNode& root() const { return nodes.front(); }
  // The leaves from the low side to the high side of every cut (depth first).
  std::vector<int> leavesInOrder() const;
  int leafCount() const;
  int maxDepth() const;
};

// Cuts the domain's box (slightly enlarged, so that every vertex is strictly inside): alternately
// along x and y (first across the longer side), at the median of the front nodes in the box
// clamped to its middle half, until a box should hold at most options.leafTriangles triangles or
// is too small for two children and their empty zones. Then hands out the domain's front edges
// and isolated vertices, finds the obstacles, and marks the leaves to seed. Expects a domain that
// validate() accepts.
PartitionTree buildPartitionTree(const Domain& domain, const DomainTopology& topology,
                                 const SizeField& size, const PartitionOptions& options);

// The area of the meshed region inside a box, by Green's theorem over the region's boundary
// clipped to the box. O(boundary edges).
double regionAreaInBox(const Domain& domain, const DomainTopology& topology, const BBox& box);

// Whether p lies in the meshed region (winding number of its boundary; a point on the boundary
// may go either way). O(boundary edges).
bool insideRegion(const Domain& domain, const DomainTopology& topology, const Vec2& p);

}  // namespace fm
