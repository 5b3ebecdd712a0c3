#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/front/front.h"
#include "core/geometry/vec2.h"
#include "core/operation/step_event.h"

// The front debugger's checks: what can go wrong with an advancing front, found as it happens.
namespace fm {

struct FrontProblem {
  enum class Kind {
    CrossingEdges,   // two front edges cross, overlap, or one runs through the other's node
    UnbalancedNode,  // a node's in-degree differs from its out-degree (the front is not loops)
    Fallback,        // the constrained-Delaunay fallback had to choose the apex
    Stalled,         // the mesher stopped: no valid triangle, or the step bound was reached
  };
  Kind kind = Kind::CrossingEdges;
  std::string message;
  Vec2 where{0, 0};
  std::vector<int> vertices;
  std::vector<DirectedEdge> edges;
  std::int64_t step = -1;  // the 0-based step after which it was found; -1 for the start
};
const char* frontProblemName(FrontProblem::Kind kind);

// The whole front: every pair of edges that cross or overlap (through a grid of buckets, not
// all pairs), and every node whose in- and out-degrees differ.
std::vector<FrontProblem> checkFront(const std::vector<Vec2>& points,
                                     const std::vector<DirectedEdge>& edges);

// After one step on `front` (the front after the step): the edges the step added against the
// whole front, the degrees at the new triangle's corners, and whether the fallback chose the
// apex. O(front) per step. The step must have been recorded (its added edges are needed).
std::vector<FrontProblem> checkStep(const std::vector<Vec2>& points, const Front& front,
                                    const FrontStep& step);

// A failed step (OperationError) as the problem it reveals.
FrontProblem stalledProblem(const OperationError& error, std::int64_t step);

}  // namespace fm
