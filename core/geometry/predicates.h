#pragma once

#include "core/geometry/vec2.h"

// Exact geometric predicates. Every topological decision in the core goes through these.
// Each returns a value whose sign is exact for any finite double input (a floating-point
// filter decides most calls; expansion arithmetic decides the rest); the magnitude is only
// an approximation.
namespace fm {

// > 0 if a, b, c turn counter-clockwise, < 0 if clockwise, 0 if collinear.
double orient2d(const Vec2& a, const Vec2& b, const Vec2& c);

// For a, b, c counter-clockwise: > 0 if d is strictly inside their circumcircle, < 0 if outside,
// 0 if cocircular. The sign flips when a, b, c are clockwise.
double incircle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

inline int sign(double v) {
  return (v > 0) - (v < 0);
}

// How two closed segments ab and cd meet.
enum class SegmentRelation {
  Disjoint,          // no common point
  ProperCross,       // one common point, interior to both
  Touch,             // one common point that is an endpoint of at least one of them
  CollinearOverlap,  // collinear and sharing more than one point
};
SegmentRelation classifySegments(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

// True if ab and cd share exactly one point and it is interior to both.
bool segmentsCrossProperly(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

// True if p lies on the closed segment ab (exact).
bool pointOnSegment(const Vec2& a, const Vec2& b, const Vec2& p);

// Where p lies relative to the triangle abc (any orientation; a degenerate triangle has no inside).
enum class TriangleLocation { Outside, Inside, OnEdge, OnVertex };
TriangleLocation locateInTriangle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& p);

// True if p is strictly inside triangle abc.
bool pointInTriangleStrict(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& p);

}  // namespace fm
