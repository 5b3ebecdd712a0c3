#pragma once

#include <vector>

#include "core/domain/domain.h"

// The boundary editor's edits as pure functions: each takes a domain and returns the edited copy,
// which an EditDomainCommand then puts on the undo stack.
namespace fm::ui {

// A point the user placed: at an existing vertex (vertex >= 0) or a new one at `position`.
struct DrawnPoint {
  Vec2 position{0, 0};
  int vertex = -1;
};

enum class ChainKind {
  OuterLoop,   // closed, counter-clockwise
  HoleLoop,    // closed, clockwise, with a hole point inside
  Constraint,  // open chain of interior constraint segments
};

// Adds the drawn chain. Consecutive duplicate points are dropped.
Domain withChain(const Domain& domain, const std::vector<DrawnPoint>& points, ChainKind kind,
                 int marker = 0);

// Splits segment `segment` at `point` (projected on the segment); the new vertex takes the
// segment's marker and is the last vertex of the result.
Domain withVertexOnSegment(const Domain& domain, int segment, const Vec2& point);

// Removes vertices, segments and hole points. A removed vertex that joined exactly two
// segments is bridged (its neighbours get joined), so deleting a loop's vertex keeps the loop.
Domain withoutItems(const Domain& domain, const std::vector<int>& vertices,
                    const std::vector<int>& segments, const std::vector<int>& holes);

// Removes the whole connected chains (loops) that contain any of the vertices or segments,
// and the hole points inside removed closed loops.
Domain withoutChains(const Domain& domain, const std::vector<int>& vertices,
                     const std::vector<int>& segments);

// Sets the marker of segments.
Domain withSegmentMarker(const Domain& domain, const std::vector<int>& segments, int marker);

// The chains (numbered as extractChains orders them) that the vertices or segments lie on.
std::vector<int> chainsTouching(const Domain& domain, const std::vector<int>& vertices,
                                const std::vector<int>& segments);

// Resamples (fm::resampleChain) every chain the vertices or segments lie on; throws
// std::invalid_argument for a bad spacing.
Domain withResampledChains(const Domain& domain, const std::vector<int>& vertices,
                           const std::vector<int>& segments, double spacing,
                           double cornerAngleDegrees);

// A point strictly inside a simple polygon (for the hole point of a drawn hole).
Vec2 interiorPoint(const std::vector<Vec2>& polygon);

// True when p is inside the polygon (crossing number).
bool insidePolygon(const std::vector<Vec2>& polygon, const Vec2& p);

double polygonSignedArea(const std::vector<Vec2>& polygon);

}  // namespace fm::ui
