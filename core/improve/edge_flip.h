#pragma once

#include <optional>

#include "core/mesh/tri_mesh.h"
#include "core/operation/step_event.h"

namespace fm {

// The two triangles on either side of an interior edge a-b: t0 = (c, a, b) and t1 = (d, b, a),
// both counter-clockwise, with the edge opposite c in t0 (index e0) and opposite d in t1 (e1).
struct EdgeQuad {
  int t0 = -1, t1 = -1;
  int e0 = -1, e1 = -1;
  int a = -1, b = -1, c = -1, d = -1;
};

// The quad around edge `edge` of triangle t, or nothing on the mesh boundary.
std::optional<EdgeQuad> edgeQuad(const TriMesh& mesh, int t, int edge);

// True when a, d, b, c is strictly convex (exact), i.e. both flipped triangles are
// counter-clockwise.
bool flipKeepsOrientation(const TriMesh& mesh, const EdgeQuad& quad);

// Replaces a-b by c-d: t0 becomes (c, a, d) and t1 becomes (d, b, c). Neighbours, constrained
// flags and the neighbours' back references follow. The caller checks that the edge is not
// constrained and that the flip keeps the orientation.
EdgeFlip flipEdge(TriMesh& mesh, const EdgeQuad& quad);

}  // namespace fm
