#pragma once

#include <Eigen/Core>
#include <cmath>

namespace fm {

// A point or a vector in the plane.
using Vec2 = Eigen::Vector2d;

// z of the cross product (b - a) x (c - a), in floating point: a construction, not a predicate.
inline double cross(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

// Both coordinates finite (no NaN, no infinity).
inline bool finite(const Vec2& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y());
}

// Lexicographic (x, y): a strict total order of the points.
inline bool lexLess(const Vec2& p, const Vec2& q) {
  return p.x() < q.x() || (p.x() == q.x() && p.y() < q.y());
}

// True if the direction o -> p lies in [0, 180) degrees from the +x axis: the first half of a
// counter-clockwise sort of directions about o.
inline bool upperHalf(const Vec2& o, const Vec2& p) {
  return p.y() > o.y() || (p.y() == o.y() && p.x() > o.x());
}

}  // namespace fm
