#include "core/mesh/tri_mesh.h"

#include <algorithm>
#include <cstdint>

#include "core/geometry/vec2.h"
#include "core/mesh/edge_key.h"

namespace fm {

void TriMesh::buildAdjacency() {
  const size_t n = triangles.size();
  neighbours.assign(n, {-1, -1, -1});
  constrainedEdges.assign(n, 0);

  // Sort all half-edges by their undirected key; twins then sit next to each other.
  struct HalfEdge {
    std::uint64_t undirected;
    int triangle;
    int edge;
  };
  std::vector<HalfEdge> halfEdges;
  halfEdges.reserve(3 * n);
  for (size_t t = 0; t < n; ++t) {
    const Triangle& tri = triangles[t];
    for (int i = 0; i < 3; ++i) {
      const int a = tri[(i + 1) % 3], b = tri[(i + 2) % 3];
      halfEdges.push_back({undirectedEdgeKey(a, b), static_cast<int>(t), i});
    }
  }
  std::sort(halfEdges.begin(), halfEdges.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return x.undirected < y.undirected || (x.undirected == y.undirected && x.triangle < y.triangle);
  });
  for (size_t i = 0; i + 1 < halfEdges.size(); ++i) {
    const HalfEdge& x = halfEdges[i];
    const HalfEdge& y = halfEdges[i + 1];
    if (x.undirected != y.undirected) continue;
    // A non-manifold edge (three or more triangles) pairs its first two only;
    // verifyTopology reports it.
    if (i + 2 < halfEdges.size() && halfEdges[i + 2].undirected == x.undirected) continue;
    if (i > 0 && halfEdges[i - 1].undirected == x.undirected) continue;
    neighbours[static_cast<size_t>(x.triangle)][static_cast<size_t>(x.edge)] = y.triangle;
    neighbours[static_cast<size_t>(y.triangle)][static_cast<size_t>(y.edge)] = x.triangle;
  }

  std::vector<std::uint64_t> segmentKeys;
  segmentKeys.reserve(segments.size());
  for (const Segment& s : segments) segmentKeys.push_back(undirectedEdgeKey(s.a, s.b));
  std::sort(segmentKeys.begin(), segmentKeys.end());
  for (const HalfEdge& h : halfEdges) {
    if (std::binary_search(segmentKeys.begin(), segmentKeys.end(), h.undirected))
      constrainedEdges[static_cast<size_t>(h.triangle)] |= static_cast<std::uint8_t>(1u << h.edge);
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
