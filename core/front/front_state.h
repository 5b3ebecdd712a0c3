#pragma once

#include <vector>

#include "core/domain/domain.h"
#include "core/front/advancing_front.h"
#include "core/front/front.h"
#include "core/mesh/tri_mesh.h"
#include "core/sizing/size_field.h"

// A front state saved as a domain, to reproduce a front from elsewhere (a bad one, typically):
// each front edge is a segment from its start to its end, so the unmeshed region is on the left
// of every segment; the free vertices not yet reached are vertices without segments.
namespace fm {

// The front of `mesh` as a domain. Segments on domain segments get marker 1, the others 0;
// when `size` is given each vertex's target size is the field's value there.
Domain frontStateDomain(const TriMesh& mesh, const Front& front,
                        const std::vector<int>& freeVertices, const SizeField* size = nullptr);

// What the advancing front needs to start from a saved front state: its segments as oriented
// front edges (validity is not required: a broken front is what one wants to reproduce), the
// marked segments as constrained edges, the unconnected vertices as free vertices, and one
// element size: the median of the vertices' target sizes, or else the mean edge length.
struct FrontStart {
  std::vector<Vec2> points;
  std::vector<AdvancingFront::SeedEdge> edges;
  std::vector<int> freeVertices;
  std::vector<Segment> segments;
  double size = 0.0;
};
FrontStart frontStartFromDomain(const Domain& domain);

}  // namespace fm
