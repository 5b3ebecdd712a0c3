#pragma once

// Structural checks of a mesher's result against its domain, used with fm::verifyTopology:
// the domain's vertices come first and unchanged, every segment bordering the region is a mesh
// edge, the triangles are CCW and conforming, and they cover exactly the meshed area.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/domain/domain.h"
#include "core/domain/domain_topology.h"
#include "core/geometry/predicates.h"
#include "core/mesh/tri_mesh.h"

namespace fm::testing {

// Empty when the mesh is right; otherwise the first problem found. Vertices in mayMove (ids of
// domain vertices) are not checked for position.
inline std::string checkBoundaryConformingMesh(const TriMesh& mesh, const Domain& domain,
                                               const DomainTopology& topology,
                                               const std::vector<int>& mayMove = {}) {
  if (mesh.numPoints() < static_cast<int>(domain.vertices.size()))
    return "fewer mesh vertices than domain vertices";
  for (size_t v = 0; v < domain.vertices.size(); ++v)
    if (mesh.points[v] != domain.vertices[v].position &&
        std::find(mayMove.begin(), mayMove.end(), static_cast<int>(v)) == mayMove.end())
      return "mesh vertex " + std::to_string(v) + " moved";
  std::map<std::pair<int, int>, int> directed;
  double area = 0.0;
  for (int t = 0; t < mesh.numTriangles(); ++t) {
    const Triangle& tri = mesh.triangle(t);
    for (int v : tri)
      if (v < 0 || v >= mesh.numPoints()) return "triangle " + std::to_string(t) + " bad vertex";
    if (!(orient2d(mesh.point(tri[0]), mesh.point(tri[1]), mesh.point(tri[2])) > 0))
      return "triangle " + std::to_string(t) + " is not counter-clockwise";
    area += 0.5 * cross(mesh.point(tri[0]), mesh.point(tri[1]), mesh.point(tri[2]));
    for (int i = 0; i < 3; ++i)
      if (++directed[{tri[i], tri[(i + 1) % 3]}] > 1)
        return "half-edge " + std::to_string(tri[i]) + "->" + std::to_string(tri[(i + 1) % 3]) +
               " used twice (overlap)";
  }
  // Every edge used once is a boundary side of a segment; every boundary side is used once.
  std::map<std::pair<int, int>, int> boundary;
  for (const auto& be : topology.boundaryEdges) boundary[be.edge] = 1;
  for (const auto& [edge, count] : directed) {
    const bool twin = directed.count({edge.second, edge.first}) > 0;
    if (!twin && !boundary.count(edge))
      return "edge " + std::to_string(edge.first) + "->" + std::to_string(edge.second) +
             " is on the mesh's border but on no domain segment";
  }
  for (const auto& [edge, one] : boundary)
    if (!directed.count(edge))
      return "segment side " + std::to_string(edge.first) + "->" + std::to_string(edge.second) +
             " is not a mesh edge";
  for (int v : topology.isolatedVertices) {
    bool used = false;
    for (const Triangle& tri : mesh.triangles) used = used || std::count(tri.begin(), tri.end(), v);
    if (!used) return "isolated vertex " + std::to_string(v) + " is not in the mesh";
  }
  const double expected = topology.meshedArea;
  if (std::abs(area - expected) > 1e-9 * std::max(1.0, std::abs(expected)))
    return "mesh area " + std::to_string(area) + " differs from the region's " +
           std::to_string(expected);
  if (!mesh.hasAdjacency()) return "adjacency not built";
  return {};
}

}  // namespace fm::testing
