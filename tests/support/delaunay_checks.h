#pragma once

// Checks of the Delaunay meshers' output, decided by the exact predicates: the empty-circle
// property across every unconstrained edge, and the constrained-Delaunay property with
// visibility (no vertex that a triangle's interior sees lies inside its circumcircle).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/geometry/predicates.h"
#include "core/mesh/edge_key.h"
#include "core/mesh/tri_mesh.h"
#include "core/quality/triangle_quality.h"

namespace fm::testing {

// The first unconstrained interior edge whose far apex lies strictly inside the circumcircle of
// the triangle on its near side; empty when there is none. Needs the adjacency.
inline std::string emptyCircleViolation(const TriMesh& mesh) {
  for (int t = 0; t < mesh.numTriangles(); ++t) {
    const Triangle& c = mesh.triangle(t);
    for (int i = 0; i < 3; ++i) {
      const int u = mesh.neighbours[static_cast<size_t>(t)][i];
      if (u < 0 || mesh.isConstrained(t, i)) continue;
      const Triangle& d = mesh.triangle(u);
      const int a = c[(i + 1) % 3], b = c[(i + 2) % 3];
      int apex = -1;
      for (int v : d)
        if (v != a && v != b) apex = v;
      if (incircle(mesh.point(c[0]), mesh.point(c[1]), mesh.point(c[2]), mesh.point(apex)) > 0)
        return "edge " + std::to_string(a) + "-" + std::to_string(b) + ": vertex " +
               std::to_string(apex) + " inside the circumcircle of triangle " + std::to_string(t);
    }
  }
  return {};
}

// The brute-force constrained-Delaunay check (small meshes: triangles x vertices x segments):
// no vertex inside a triangle's circumcircle is visible from the triangle's centroid, where
// the mesh's segments block the view.
inline std::string constrainedDelaunayViolation(const TriMesh& mesh) {
  std::vector<bool> used(static_cast<size_t>(mesh.numPoints()), false);
  for (const Triangle& c : mesh.triangles)
    for (int v : c) used[static_cast<size_t>(v)] = true;
  for (int t = 0; t < mesh.numTriangles(); ++t) {
    const Triangle& c = mesh.triangle(t);
    const Vec2 &a = mesh.point(c[0]), &b = mesh.point(c[1]), &d = mesh.point(c[2]);
    const Vec2 centroid = (a + b + d) / 3.0;
    for (int v = 0; v < mesh.numPoints(); ++v) {
      if (!used[static_cast<size_t>(v)] || v == c[0] || v == c[1] || v == c[2]) continue;
      if (!(incircle(a, b, d, mesh.point(v)) > 0)) continue;
      bool blocked = false;
      for (const Segment& s : mesh.segments) {
        if (s.a == v || s.b == v) continue;
        if (segmentsCrossProperly(centroid, mesh.point(v), mesh.point(s.a), mesh.point(s.b)) ||
            pointOnSegment(mesh.point(s.a), mesh.point(s.b), mesh.point(v))) {
          blocked = true;
          break;
        }
      }
      if (!blocked)
        return "vertex " + std::to_string(v) + " is inside the circumcircle of triangle " +
               std::to_string(t) + " and visible from it";
    }
  }
  return {};
}

inline double smallestAngle(const TriMesh& mesh) {
  double worst = 180.0;
  for (const Triangle& c : mesh.triangles)
    worst = std::min(worst, minAngleDegrees(mesh.point(c[0]), mesh.point(c[1]), mesh.point(c[2])));
  return worst;
}

}  // namespace fm::testing
