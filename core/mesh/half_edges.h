#pragma once

#include <cstdint>
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace fm {

// Edge `edge` of `triangle`: from its corner (edge + 1) % 3 to its corner (edge + 2) % 3, the
// side opposite corner `edge`; `key` its undirected key (undirectedEdgeKey).
struct HalfEdge {
  std::uint64_t key;
  int triangle;
  int edge;
};

// Every half-edge of the triangles, ordered by key, then triangle, then edge: the two sides of an
// inner edge sit next to each other. Linear in the triangles (bucketed by the edge's lower
// vertex, then each bucket sorted) where the vertex ids are a dense non-negative range, as in a
// mesh; sorted otherwise.
std::vector<HalfEdge> sortedHalfEdges(const std::vector<Triangle>& triangles);

}  // namespace fm
