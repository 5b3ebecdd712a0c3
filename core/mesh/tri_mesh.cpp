#include "core/mesh/tri_mesh.h"

#include <algorithm>
#include <cstdint>

#include "core/geometry/vec2.h"
#include "core/mesh/half_edge_buckets.h"

namespace fm {

void TriMesh::buildAdjacency() {
  const size_t n = triangles.size();
  neighbours.assign(n, {-1, -1, -1});
  constrainedEdges.assign(n, 0);
  const HalfEdgeBuckets buckets(triangles, numPoints());
  buckets.forEachEdge([&](std::span<const int> edge) {
    // A non-manifold edge (three or more triangles) pairs none; verifyTopology reports it.
    if (edge.size() != 2) return;
    const int g = edge[0], h = edge[1];
    neighbours[static_cast<size_t>(g / 3)][static_cast<size_t>(g % 3)] = h / 3;
    neighbours[static_cast<size_t>(h / 3)][static_cast<size_t>(h % 3)] = g / 3;
  });
  for (const Segment& s : segments)
    for (int h : buckets.edge(s.a, s.b))
      constrainedEdges[static_cast<size_t>(h / 3)] |= static_cast<std::uint8_t>(1u << (h % 3));
}

BBox TriMesh::bounds() const {
  BBox box;
  for (const Vec2& p : points) box.extend(p);
  return box;
}

double TriMesh::area() const {
  double sum = 0;
  for (const Triangle& t : triangles) sum += 0.5 * cross(point(t[0]), point(t[1]), point(t[2]));
  return sum;
}

void TriMesh::clear() {
  points.clear();
  triangles.clear();
  tags.clear();
  segments.clear();
  neighbours.clear();
  constrainedEdges.clear();
}

}  // namespace fm
