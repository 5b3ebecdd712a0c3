#pragma once

#include <Eigen/Core>

namespace fm {

// A point or a vector in the plane.
using Vec2 = Eigen::Vector2d;

// z of the cross product (b - a) x (c - a), in floating point: a construction, not a predicate.
inline double cross(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

}  // namespace fm
