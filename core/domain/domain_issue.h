#pragma once

#include <string>
#include <vector>

#include "core/geometry/vec2.h"

namespace fm {

// One problem validate() found in a domain, with where it is.
struct DomainIssue {
  enum class Kind {
    InvalidCoordinate,    // NaN or infinite vertex coordinate
    InvalidIndex,         // a segment names a vertex that does not exist
    ZeroLengthSegment,    // a segment whose two ends coincide
    DuplicateVertex,      // two vertices at the same point
    CrossingSegments,     // two segments cross at a point interior to both
    OverlappingSegments,  // two collinear segments share more than a point (or are duplicates)
    VertexOnSegment,      // a vertex lies inside a segment it is not an end of
    OpenLoop,             // a chain of segments that does not close and is not inside the region
    HoleOutsideDomain,    // a hole point that lies in no meshed face
    HoleOnSegment,        // a hole or region point exactly on a segment
    InvalidTargetSize,    // a negative, NaN or infinite per-vertex target size
    EmptyDomain,          // nothing to mesh
    IsolatedVertex,       // a vertex on no segment (a warning: it is ignored or embedded)
    RegionOutsideDomain,  // a region point in no meshed face (a warning: it has no effect)
    // Warnings about input that bounds the mesh's quality (inputWarnings):
    SmallAngle,         // two segments meet at a very sharp corner of the meshed region
    VertexNearSegment,  // a vertex very close to a segment it is not part of
    SegmentLengthJump,  // segments of very different lengths meet at a vertex
  };
  enum class Severity { Error, Warning };

  Kind kind = Kind::EmptyDomain;
  Severity severity = Severity::Error;
  std::vector<int> segments;  // segment ids involved
  std::vector<int> vertices;  // vertex ids involved
  std::vector<int> holes;     // hole point ids involved
  std::vector<int> regions;   // region point ids involved
  Vec2 point{0, 0};           // where (an intersection point, a vertex position, ...)
  std::string detail;         // extra words, may be empty

  // One line naming the problem, its ids and its point, e.g.
  // "segments 3 and 7 cross at (0.5, 0.25)"; the detail, if any, follows after "; ". Ids are
  // shown plus idBase (pass Domain::idBase so they match the file the domain came from).
  std::string message(int idBase = 0) const;
  bool isError() const { return severity == Severity::Error; }
};

// A stable lower-case name for machine-readable output, e.g. "crossing_segments".
const char* issueKindName(DomainIssue::Kind kind);
const char* severityName(DomainIssue::Severity severity);  // "error" or "warning"

// Shortest text that reads back as the same double ("0.1", "1e-300", "nan").
std::string formatNumber(double value);
std::string formatPoint(const Vec2& p);  // "(0.5, 0.25)"
// "3", "3 and 7", "3, 7 and 9" (ids plus base); long lists end with "and N more".
std::string formatIdList(const std::vector<int>& ids, int base = 0);

}  // namespace fm
