#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/domain/domain.h"
#include "core/geometry/vec2.h"
#include "core/mesh/tri_mesh.h"

namespace fm {

// One way a mesh fails to be a conforming triangulation of its domain.
struct TopologyIssue {
  enum class Kind {
    InvalidPoint,            // a mesh point that is not finite
    InvalidTriangle,         // a corner that is no mesh vertex, or a corner repeated
    NotCounterClockwise,     // a triangle that is clockwise or degenerate (exact orient2d)
    DuplicatePoint,          // two mesh vertices used by triangles sit at the same point
    NonManifoldEdge,         // an edge of three or more triangles, or of two running the same way
    OverlappingFan,          // the triangles around a vertex overlap (T-junction, folded mesh)
    MissingDomainVertex,     // a domain vertex the mesh must have (by exact coordinates) is absent
    SegmentNotRecovered,     // a domain segment that is not a union of collinear mesh edges
    BoundaryEdgeOffSegment,  // a mesh boundary edge on no domain segment with the meshed side on
                             // its triangle's side
    MeshAcrossBoundary,      // triangles on both sides of a segment that bounds the meshed region
    AreaMismatch,            // the mesh's area differs from the domain's meshed area
  };
  Kind kind = Kind::InvalidTriangle;
  std::vector<int> triangles;  // triangle ids involved
  std::vector<int> vertices;   // mesh vertex ids involved
  int segment = -1;            // domain segment id, when one is involved
  Vec2 point{0, 0};            // where
  std::string message;         // one line: what, which ids, where
};

const char* topologyIssueKindName(TopologyIssue::Kind kind);

struct TopologyReport {
  static constexpr size_t kMaxKept = 1000;
  std::vector<TopologyIssue> issues;  // the first kMaxKept found
  std::int64_t totalIssues = 0;       // all found, kept or not
  bool ok() const { return totalIssues == 0; }
  bool has(TopologyIssue::Kind kind) const;
  // "ok", or the count and the first few messages, one per line.
  std::string summary(size_t lines = 10) const;
};

// Checks that mesh is a conforming triangulation of domain's meshed region (see DomainTopology):
// - every triangle has valid, distinct corners and is strictly counter-clockwise (exact);
// - every edge has at most two triangles, running opposite ways;
// - around every vertex the triangles form fans that wind at most once and do not overlap
//   (this catches T-junctions and folds);
// - every domain segment that borders the meshed region is a union of mesh edges along it,
//   from its two end vertices (matched by exact coordinates); the vertices in between must lie on
//   the segment exactly or within rounding (1e-12 of the coordinates' magnitude), as a mesher's
//   split points are rounded;
// - every boundary edge (one triangle) lies on such a segment, with its triangle on the meshed
//   side, and no segment bounding the meshed region has triangles on both sides;
// - isolated domain vertices inside the meshed region are mesh vertices;
// - the mesh's area equals the domain's meshed area (relative 1e-9).
// Linear in the mesh size; its passes run on the calling arena's threads, and the report is
// the same for any number of them. Expects a domain that validate() accepts.
TopologyReport verifyTopology(const TriMesh& mesh, const Domain& domain);

}  // namespace fm
