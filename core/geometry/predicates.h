#pragma once

#include <cmath>

#include "core/geometry/vec2.h"

// Exact geometric predicates. Every topological decision in the core goes through these.
//
// orient2d and incircle return a value whose sign is exact for any finite double input, from
// 1e-300 next to 1e300 down to subnormals. The magnitude approximates the determinant; where the
// determinant is not representable it is clamped, so a nonzero determinant never comes back as 0 or
// infinity. Non-finite input gives NaN.
//
// How: an inline floating-point filter with Shewchuk's error bound decides almost every call with a
// dozen flops. The rest go out of line to adaptive expansion arithmetic on the inputs scaled by an
// exact power of two, or, when the inputs span too many exponents for that, to big integers.
namespace fm {

namespace detail {

inline constexpr double kEpsilon = 0x1p-53;  // half an ulp of 1
// Shewchuk's first-stage bounds: |computed - exact| <= bound * (sum of the magnitudes of the
// terms).
inline constexpr double kOrientBoundA = (3.0 + 16.0 * kEpsilon) * kEpsilon;
inline constexpr double kIncircleBoundA = (10.0 + 96.0 * kEpsilon) * kEpsilon;

// Shewchuk's bounds assume no product underflows. A product below 2^-1022 has an absolute error of
// up to 2^-1075 rather than a relative one, and incircle multiplies those errors by the lifts: at
// most 2^-1073 in all for orient2d, 2^-1072 (1 + sum of lifts) for incircle. The filters cover it
// with 2^-20 of relative slack on the bound and a floor on |det|: 2^-1022 for orient2d, and
// 2^-1048 (1 + sum of lifts) for incircle, tested as |det| 2^1000 > 2^-48 (1 + sum of lifts).
// Past both, the slack or the floor exceeds the underflow error; short of them, the call falls
// through to the exact stage. The floors are normal numbers: arithmetic on subnormals costs a
// microcode assist, which here would be paid on every call.
inline constexpr double kFilterSlack = 1.0 + 0x1p-20;
inline constexpr double kOrientFilterBound = kOrientBoundA * kFilterSlack;
inline constexpr double kIncircleFilterBound = kIncircleBoundA * kFilterSlack;
inline constexpr double kOrientFloor = 0x1p-1022;
inline constexpr double kIncircleFloorScale = 0x1p1000;
inline constexpr double kIncircleFloorPerLift = 0x1p-48;

// The exact stages, for what the filters cannot decide.
double orient2dExact(const Vec2& a, const Vec2& b, const Vec2& c);
double incircleExact(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

}  // namespace detail

// > 0 if a, b, c turn counter-clockwise, < 0 if clockwise, 0 if collinear.
inline double orient2d(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double detLeft = (a.x() - c.x()) * (b.y() - c.y());
  const double detRight = (a.y() - c.y()) * (b.x() - c.x());
  const double det = detLeft - detRight;
  // Overflow makes the bound infinite and NaN fails the comparison: both fall through. (|det| is
  // compared, not det and -det, so the branch predicts well on random signs.)
  const double size = std::abs(det);
  if (size > detail::kOrientFilterBound * (std::abs(detLeft) + std::abs(detRight)) &&
      size >= detail::kOrientFloor) {
    return det;
  }
  return detail::orient2dExact(a, b, c);
}

// For a, b, c counter-clockwise: > 0 if d is strictly inside their circumcircle, < 0 if outside,
// 0 if cocircular. The sign flips when a, b, c are clockwise.
inline double incircle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double adx = a.x() - d.x(), ady = a.y() - d.y();
  const double bdx = b.x() - d.x(), bdy = b.y() - d.y();
  const double cdx = c.x() - d.x(), cdy = c.y() - d.y();
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  const double aLift = adx * adx + ady * ady;
  const double bLift = bdx * bdx + bdy * bdy;
  const double cLift = cdx * cdx + cdy * cdy;
  const double det =
      aLift * (bdxcdy - cdxbdy) + bLift * (cdxady - adxcdy) + cLift * (adxbdy - bdxady);
  const double permanent = (std::abs(bdxcdy) + std::abs(cdxbdy)) * aLift +
                           (std::abs(cdxady) + std::abs(adxcdy)) * bLift +
                           (std::abs(adxbdy) + std::abs(bdxady)) * cLift;
  const double size = std::abs(det);
  if (size > detail::kIncircleFilterBound * permanent &&
      size * detail::kIncircleFloorScale >
          detail::kIncircleFloorPerLift * (aLift + bLift + cLift + 1.0)) {
    return det;
  }
  return detail::incircleExact(a, b, c, d);
}

inline int sign(double v) {
  return (v > 0) - (v < 0);
}

// The exact signs alone: +1, -1 or 0 (0 also for non-finite input).
inline int orient2dSign(const Vec2& a, const Vec2& b, const Vec2& c) {
  return sign(orient2d(a, b, c));
}
inline int incircleSign(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  return sign(incircle(a, b, c, d));
}

// How two closed segments ab and cd meet. A segment may have zero length (a point).
enum class SegmentRelation {
  Disjoint,          // no common point
  ProperCross,       // one common point, interior to both
  Touch,             // one common point that is an endpoint of at least one of them
  CollinearOverlap,  // collinear and sharing more than one point
};
SegmentRelation classifySegments(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

// True if ab and cd share exactly one point and it is interior to both (classifySegments says
// ProperCross). Inline: the front asks it in its hot loop.
inline bool segmentsCrossProperly(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  if (orient2dSign(a, b, c) * orient2dSign(a, b, d) >= 0) return false;
  return orient2dSign(c, d, a) * orient2dSign(c, d, b) < 0;
}

// True if p lies on the closed segment ab (exact; for a == b, true iff p == a).
bool pointOnSegment(const Vec2& a, const Vec2& b, const Vec2& p);

// Where p lies relative to the triangle abc (any orientation; a degenerate triangle has no inside).
enum class TriangleLocation { Outside, Inside, OnEdge, OnVertex };
TriangleLocation locateInTriangle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& p);

// True if p is strictly inside triangle abc.
bool pointInTriangleStrict(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& p);

}  // namespace fm
