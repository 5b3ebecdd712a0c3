#include "core/improve/edge_flip.h"

#include "core/geometry/predicates.h"

namespace fm {

namespace {

// Points the neighbour across p-q (if any) at `to` instead of its old triangle.
void repointNeighbour(TriMesh& mesh, int neighbour, int p, int q, int to) {
  if (neighbour < 0) return;
  const int i = edgeIndex(mesh.triangle(neighbour), p, q);
  mesh.neighbours[static_cast<size_t>(neighbour)][static_cast<size_t>(i)] = to;
}

}  // namespace

std::optional<EdgeQuad> edgeQuad(const TriMesh& mesh, int t, int edge) {
  const int t1 = mesh.neighbours[static_cast<size_t>(t)][static_cast<size_t>(edge)];
  if (t1 < 0) return std::nullopt;
  const Triangle& tri0 = mesh.triangle(t);
  EdgeQuad q;
  q.t0 = t;
  q.t1 = t1;
  q.e0 = edge;
  q.c = tri0[edge];
  q.a = tri0[(edge + 1) % 3];
  q.b = tri0[(edge + 2) % 3];
  q.e1 = edgeIndex(mesh.triangle(t1), q.a, q.b);
  if (q.e1 < 0) return std::nullopt;  // inconsistent neighbour table
  q.d = mesh.triangle(t1)[q.e1];
  return q;
}

bool flipKeepsOrientation(const TriMesh& mesh, const EdgeQuad& q) {
  const Vec2& a = mesh.point(q.a);
  const Vec2& b = mesh.point(q.b);
  const Vec2& c = mesh.point(q.c);
  const Vec2& d = mesh.point(q.d);
  return orient2d(c, a, d) > 0 && orient2d(d, b, c) > 0;
}

EdgeFlip flipEdge(TriMesh& mesh, const EdgeQuad& q) {
  const size_t t0 = static_cast<size_t>(q.t0), t1 = static_cast<size_t>(q.t1);
  const auto n0 = mesh.neighbours[t0], n1 = mesh.neighbours[t1];
  const std::uint8_t c0 = mesh.constrainedEdges[t0], c1 = mesh.constrainedEdges[t1];
  auto bit = [](std::uint8_t flags, int i) { return static_cast<std::uint8_t>((flags >> i) & 1u); };
  // Old t0 = (c, a, b): across b-c is n0[e0+1], across c-a is n0[e0+2].
  // Old t1 = (d, b, a): across a-d is n1[e1+1], across d-b is n1[e1+2].
  const int i0a = (q.e0 + 1) % 3, i0b = (q.e0 + 2) % 3;
  const int i1b = (q.e1 + 1) % 3, i1a = (q.e1 + 2) % 3;
  const int acrossBC = n0[static_cast<size_t>(i0a)], acrossCA = n0[static_cast<size_t>(i0b)];
  const int acrossAD = n1[static_cast<size_t>(i1b)], acrossDB = n1[static_cast<size_t>(i1a)];

  mesh.triangles[t0] = {q.c, q.a, q.d};
  mesh.neighbours[t0] = {acrossAD, q.t1, acrossCA};
  mesh.constrainedEdges[t0] = static_cast<std::uint8_t>(bit(c1, i1b) | (bit(c0, i0b) << 2));
  mesh.triangles[t1] = {q.d, q.b, q.c};
  mesh.neighbours[t1] = {acrossBC, q.t0, acrossDB};
  mesh.constrainedEdges[t1] = static_cast<std::uint8_t>(bit(c0, i0a) | (bit(c1, i1a) << 2));

  repointNeighbour(mesh, acrossBC, q.b, q.c, q.t1);
  repointNeighbour(mesh, acrossAD, q.a, q.d, q.t0);
  return EdgeFlip{q.t0, q.t1, q.a, q.b, q.c, q.d};
}

}  // namespace fm
