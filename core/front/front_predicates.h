#pragma once

#include <cmath>
#include <limits>

#include "core/geometry/predicates.h"
#include "core/geometry/vec2.h"

// The advancing front's hot-loop predicates: the floating-point filter of orient2d inline (it
// decides nearly every call), the exact fm::orient2d only for the cases it cannot decide.
namespace fm::front {

inline int orientSign(const Vec2& a, const Vec2& b, const Vec2& c) {
  // Shewchuk's static filter for orient2d (ccwerrboundA).
  constexpr double kEpsilon = std::numeric_limits<double>::epsilon() * 0.5;
  constexpr double kErrorBound = (3.0 + 16.0 * kEpsilon) * kEpsilon;
  const double detLeft = (a.x() - c.x()) * (b.y() - c.y());
  const double detRight = (a.y() - c.y()) * (b.x() - c.x());
  const double det = detLeft - detRight;
  double detSum;
  if (detLeft > 0) {
    if (detRight <= 0) return det > 0 ? 1 : (det < 0 ? -1 : 0);
    detSum = detLeft + detRight;
  } else if (detLeft < 0) {
    if (detRight >= 0) return det > 0 ? 1 : (det < 0 ? -1 : 0);
    detSum = -detLeft - detRight;
  } else {
    return det > 0 ? 1 : (det < 0 ? -1 : 0);
  }
  const double bound = kErrorBound * detSum;
  if (det >= bound) return 1;  // bound > 0 here, so det > 0
  if (-det >= bound) return -1;
  return sign(orient2d(a, b, c));
}

// Closed-box overlap test, the cheap reject before any predicate.
inline bool boxesOverlap(double ax0, double ay0, double ax1, double ay1, double bx0, double by0,
                         double bx1, double by1) {
  return !(bx0 > ax1 || bx1 < ax0 || by0 > ay1 || by1 < ay0);
}

}  // namespace fm::front
