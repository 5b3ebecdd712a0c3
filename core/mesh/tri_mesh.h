#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/domain/domain.h"
#include "core/geometry/bbox.h"
#include "core/geometry/vec2.h"

namespace fm {

using Triangle = std::array<int, 3>;

// In a triangle, the index of the edge joining p and q (edge i is opposite corner i), or -1.
inline int edgeIndex(const Triangle& tri, int p, int q) {
  for (int i = 0; i < 3; ++i) {
    const int u = tri[(i + 1) % 3], w = tri[(i + 2) % 3];
    if ((u == p && w == q) || (u == q && w == p)) return i;
  }
  return -1;
}

// An index-based triangle mesh.
//
// Conventions, used everywhere in the core:
// - triangles are counter-clockwise;
// - edge i of a triangle joins corners (i + 1) % 3 and (i + 2) % 3, i.e. it is opposite corner i;
// - neighbours[t][i] is the triangle across edge i of t, or -1 on the mesh boundary;
// - segments are the mesh edges that lie on domain segments (boundary and interior constraints),
//   each carrying the marker of the domain segment it lies on; an edge that is one of them is
//   constrained, flagged in constrainedEdges[t] bit i, and never flipped.
// The per-edge tables (neighbours, constrainedEdges) are derived: buildAdjacency() rebuilds them
// from triangles and segments, and operations that change the mesh keep them up to date.
class TriMesh {
 public:
  std::vector<Vec2> points;
  std::vector<Triangle> triangles;
  std::vector<int> tags;  // one per triangle: the partition node or region that made it
  std::vector<Segment> segments;

  std::vector<std::array<int, 3>> neighbours;
  std::vector<std::uint8_t> constrainedEdges;

  int numPoints() const { return static_cast<int>(points.size()); }
  int numTriangles() const { return static_cast<int>(triangles.size()); }
  bool hasPoint(int v) const { return v >= 0 && v < numPoints(); }

  int addPoint(const Vec2& p) {
    points.push_back(p);
    return numPoints() - 1;
  }
  int addTriangle(int a, int b, int c, int tag = 0) {
    triangles.push_back({a, b, c});
    tags.push_back(tag);
    return numTriangles() - 1;
  }

  const Vec2& point(int v) const { return points[static_cast<size_t>(v)]; }
  const Triangle& triangle(int t) const { return triangles[static_cast<size_t>(t)]; }
  bool isConstrained(int t, int edge) const {
    return (constrainedEdges[static_cast<size_t>(t)] >> edge) & 1u;
  }

  // Rebuilds neighbours and constrainedEdges from triangles and segments in O(n)
  // (HalfEdgeBuckets).
  void buildAdjacency();
  bool hasAdjacency() const { return neighbours.size() == triangles.size(); }

  BBox bounds() const;
  double area() const;  // sum of the triangles' signed areas
  void clear();
};

}  // namespace fm
