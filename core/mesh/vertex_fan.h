#pragma once

#include <vector>

#include "core/mesh/tri_mesh.h"

namespace fm {

// The corner of triangle t at vertex v (0, 1 or 2), or -1 when v is not one of its corners.
int cornerOf(const Triangle& t, int v);

// The triangles around vertex v in counter-clockwise order, found from one of them (`start`,
// which has v as a corner) through the neighbour table (the mesh must have its adjacency): an
// open fan (v on the boundary) from its clockwise-most triangle, a closed one from `start`.
void collectVertexFan(const TriMesh& mesh, int v, int start, std::vector<int>& fan);

}  // namespace fm
