#pragma once

#include <vector>

#include "core/domain/domain.h"
#include "core/operation/step_event.h"

namespace fm {

// The faces of a valid domain's segment graph, and which of them are meshed (Triangle's
// semantics: every bounded face except those containing a hole point).
struct DomainTopology {
  // Each segment side that borders the meshed region, as a directed edge with the meshed region
  // on its left. A boundary segment gives one; an interior constraint gives both directions.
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
};

// Requires a domain that validate() accepts (segments meet only at shared vertices).
DomainTopology analyseTopology(const Domain& domain);

}  // namespace fm
