#include "core/mesh/tri_mesh.h"

#include <algorithm>
#include <cstdint>

#include "core/geometry/vec2.h"
#include "core/mesh/edge_key.h"
#include "core/mesh/half_edges.h"

namespace fm {

void TriMesh::buildAdjacency() {
  const size_t n = triangles.size();
  neighbours.assign(n, {-1, -1, -1});
  constrainedEdges.assign(n, 0);

  // All half-edges by their undirected key; twins then sit next to each other.
  const std::vector<HalfEdge> halfEdges = sortedHalfEdges(triangles);
  for (size_t i = 0; i + 1 < halfEdges.size(); ++i) {
    const HalfEdge& x = halfEdges[i];
    const HalfEdge& y = halfEdges[i + 1];
    if (x.key != y.key) continue;
    // A non-manifold edge (three or more triangles) pairs its first two only;
    // verifyTopology reports it.
    if (i + 2 < halfEdges.size() && halfEdges[i + 2].key == x.key) continue;
    if (i > 0 && halfEdges[i - 1].key == x.key) continue;
    neighbours[static_cast<size_t>(x.triangle)][static_cast<size_t>(x.edge)] = y.triangle;
    neighbours[static_cast<size_t>(y.triangle)][static_cast<size_t>(y.edge)] = x.triangle;
  }

  // The half-edges along each segment (found by key among the sorted ones) are constrained.
  for (const Segment& seg : segments) {
    const HalfEdge probe{undirectedEdgeKey(seg.a, seg.b), 0, 0};
    auto range =
        std::equal_range(halfEdges.begin(), halfEdges.end(), probe,
                         [](const HalfEdge& x, const HalfEdge& y) { return x.key < y.key; });
    for (auto h = range.first; h != range.second; ++h)
      constrainedEdges[static_cast<size_t>(h->triangle)] |=
          static_cast<std::uint8_t>(1u << h->edge);
  }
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
