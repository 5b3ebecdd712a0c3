#pragma once

#include <array>
#include <vector>

#include "core/domain/domain.h"
#include "core/geometry/directed_edge.h"

namespace fm {

// The faces of a valid domain's segment graph, and which of them are meshed (Triangle's
// semantics: every bounded face except those containing a hole point; an island inside a hole is
// a face of its own and is meshed again).
//
// Face 0 is the unbounded face (never meshed, area 0); faces 1.. are the bounded faces.
struct DomainTopology {
  // Each segment side that borders the meshed region, as a directed edge with the meshed region
  // on its left. A boundary segment gives one; an interior constraint gives both directions.
  // The edges come grouped by face boundary cycle, each cycle in order, so a boundary loop is a
  // contiguous run of head-to-tail edges.
  struct BoundaryEdge {
    DirectedEdge edge;
    int segment = -1;
    int face = -1;
  };
  std::vector<BoundaryEdge> boundaryEdges;
  std::vector<bool> faceMeshed;  // per face id
  std::vector<double> faceArea;  // per face id, > 0 for bounded faces
  std::vector<double>
      faceAttribute;  // per face id: the attribute of the region point in it, 0 if none
  std::vector<double> faceMaxArea;    // per face id: < 0 if none
  std::vector<int> isolatedVertices;  // vertices on no segment that lie in the meshed region
  double meshedArea = 0.0;

  // Per segment: the face on the left of a -> b and the face on its right; {-1, -1} for a segment
  // left out of the graph (bad vertex index, non-finite or coincident ends, a repeat of an earlier
  // segment between the same two vertices).
  std::vector<std::array<int, 2>> segmentFaces;
  // The face that holds each hole / region point; -1 for a point on a segment or not finite. When
  // several region points share a face, the last one sets its attribute and maximum area.
  std::vector<int> holeFaces;
  std::vector<int> regionFaces;

  int numFaces() const { return static_cast<int>(faceMeshed.size()); }
};

// Requires a domain that validate() accepts (segments meet only at shared vertices); on any other
// input it still returns, but the faces mean little. O(n log n) in the number of segments.
DomainTopology analyseTopology(const Domain& domain);

}  // namespace fm
