#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/domain/domain.h"
#include "core/io/format_error.h"
#include "core/mesh/tri_mesh.h"

// Turning the element lists a mesh file holds into a TriMesh that keeps the core's conventions,
// and recovering the domain a mesh covers.
namespace fm {

// Elements as a reader found them; each remembers the line it came from, for error messages.
struct ElementLists {
  std::vector<Vec2> points;
  std::vector<Triangle> triangles;
  std::vector<int> triangleTags;
  std::vector<int> triangleLines;
  std::vector<Segment> segments;  // line elements: must be edges of the triangles
  std::vector<int> segmentLines;
  std::string segmentsPath;       // the file the segments came from, when it is not the mesh's
  std::vector<int> markedPoints;  // point elements (vertex ids) and their markers
  std::vector<int> pointMarkers;
  std::vector<int> pointLines;
};

// A mesh from element lists: drops points no element uses, turns clockwise triangles
// counter-clockwise, rejects corners out of range or repeated, edges shared by more than two
// triangles, overlapping triangles, and line elements that are not triangle edges. Every edge on
// the mesh boundary becomes a segment (marker 0 unless a line element gives one). Throws
// FormatError(path, line of the offending element, problem). On return lists.markedPoints hold
// mesh vertex ids.
TriMesh assembleMesh(ElementLists& lists, const std::string& path);

// What assembleMesh found wrong, for callers that locate elements their own way (lines unused).
struct ElementError {
  enum class Kind { TriangleElement, LineElement, PointElement };
  Kind kind = Kind::TriangleElement;
  int index = -1;  // in the lists
  int other = -1;  // a second triangle involved, or -1
  std::string problem;
};
TriMesh assembleMesh(ElementLists& lists,
                     const std::function<FormatError(const ElementError&)>& locate);

// Keeps the first of segments that join the same two vertices (in either direction), in order;
// `lines`, when not empty, is filtered alongside.
void dropRepeatedSegments(std::vector<Segment>& segments, std::vector<int>* lines = nullptr);

// The domain a mesh covers: the mesh's segments (its boundary and interior constraints) with the
// vertices they use, the marked points of `lists` (by mesh vertex), and one hole point inside
// each clockwise boundary loop. Requires a mesh from assembleMesh.
Domain boundaryDomain(const TriMesh& mesh, const std::vector<int>& markedPoints = {},
                      const std::vector<int>& pointMarkers = {});

}  // namespace fm
