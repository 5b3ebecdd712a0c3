#pragma once

// The check of a refined mesh (ruppert, or the front's --min-angle pass) against its angle bound.
#include <QString>
#include <algorithm>
#include <cmath>
#include <string>

#include "core/mesh/verify_topology.h"
#include "core/pipeline/mesh_pipeline.h"
#include "core/quality/triangle_quality.h"
#include "support/delaunay_checks.h"

namespace fm::testing {

// Empty when the mesh is a valid (constrained Delaunay, if asked) mesh of the domain whose every
// triangle below the bound is reported, and forced: its shortest edge joins two points equally far
// from an input vertex whose angle is below the bound.
inline QString refinementProblem(const MeshResult& result, const Domain& domain, double minAngle,
                                 bool delaunay = true) {
  if (!result.ok())
    return QString::fromStdString(result.error ? result.error->message : "invalid domain");
  const TriMesh& mesh = result.mesh;
  const TopologyReport topology = verifyTopology(mesh, domain);
  if (!topology.ok()) return QString::fromStdString(topology.summary(3));
  for (size_t v = 0; v < domain.vertices.size(); ++v)
    if (mesh.points[v] != domain.vertices[v].position) return QString("vertex %1 moved").arg(v);
  if (delaunay)
    if (const std::string e = emptyCircleViolation(mesh); !e.empty())
      return QString::fromStdString(e);
  if (!result.delaunay) return "no report";
  const DelaunayReport& report = *result.delaunay;
  int below = 0;
  for (const Triangle& c : mesh.triangles)
    if (minAngleDegrees(mesh.point(c[0]), mesh.point(c[1]), mesh.point(c[2])) < minAngle - 1e-9)
      ++below;
  if (below != static_cast<int>(report.belowBound.size()))
    return QString("%1 triangles below %2 degrees, %3 reported")
        .arg(below)
        .arg(minAngle)
        .arg(report.belowBound.size());
  for (const SmallAngleTriangle& t : report.belowBound) {
    if (t.inputVertex < 0)
      return QString("a triangle of %1 degrees without a cause").arg(t.minAngle);
    if (!(t.inputAngle < minAngle))
      return QString("input angle %1 at vertex %2 is not below the bound")
          .arg(t.inputAngle)
          .arg(t.inputVertex);
    const Vec2& v = domain.point(t.inputVertex);
    double shortest = -1;
    double d1 = 0, d2 = 0;
    for (int i = 0; i < 3; ++i) {
      const Vec2& p = mesh.point(t.corners[static_cast<size_t>((i + 1) % 3)]);
      const Vec2& q = mesh.point(t.corners[static_cast<size_t>((i + 2) % 3)]);
      if (shortest < 0 || (p - q).norm() < shortest) {
        shortest = (p - q).norm();
        d1 = (p - v).norm();
        d2 = (q - v).norm();
      }
    }
    if (std::abs(d1 - d2) > 1e-3 * std::max(d1, d2))
      return QString("a forced triangle's short edge is not on a shell about vertex %1")
          .arg(t.inputVertex);
  }
  return {};
}

}  // namespace fm::testing
