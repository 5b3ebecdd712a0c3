#pragma once

#include <vector>

#include "core/domain/domain.h"

namespace fm {

// A maximal run of segments through vertices where exactly two segments meet: a closed loop, or
// an open chain whose ends are vertices of another degree (a loose end, or a branch point). A
// run that leaves a branch vertex and comes back to it is closed too, starting at that vertex.
struct SegmentChain {
  std::vector<int> vertices;  // in walking order; a closed loop does not repeat its first vertex
  std::vector<int> segments;  // segments[i] joins vertices[i] and vertices[i + 1] (wrapping when
                              // closed); its a -> b may run either way
  bool closed = false;
};

// Every segment lies on exactly one chain. Segments with a bad vertex index or equal ends are
// left out. Chains come in order of their smallest segment id; an open chain starts at the end
// reached by walking back from that segment's a, a closed one at that segment's a, along it
// (or at the branch vertex it hangs from).
std::vector<SegmentChain> extractChains(const Domain& domain);

// The signed area of a closed chain's polygon (> 0 counter-clockwise), 0 for an open one.
double signedArea(const Domain& domain, const SegmentChain& chain);

// Reverses every segment that has the meshed region on its right only, so each boundary loop
// runs with the meshed region on its left: outer boundaries counter-clockwise, hole boundaries
// clockwise. Interior constraints and segments outside the meshed region keep their direction.
// Returns the number of segments reversed. Expects a domain that validate() accepts.
int orientBoundary(Domain& domain);

// True if p lies inside the polygon (even-odd rule; a point on its boundary either way).
bool insidePolygon(const std::vector<Vec2>& polygon, const Vec2& p);

// A point strictly inside a simple polygon and outside the simple polygons `inner` that lie
// inside it (the islands of a hole): the middle of the first inside stretch of the horizontal
// line halfway between the polygon's two middle vertex heights.
Vec2 pointInsideLoop(const std::vector<Vec2>& loop,
                     const std::vector<std::vector<Vec2>>& inner = {});

}  // namespace fm
