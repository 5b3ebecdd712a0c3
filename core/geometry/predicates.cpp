// Interim floating-point versions; the exact filtered implementation replaces this file.
#include "core/geometry/predicates.h"

namespace fm {

double orient2d(const Vec2& a, const Vec2& b, const Vec2& c) {
  return cross(a, b, c);
}

double incircle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double adx = a.x() - d.x(), ady = a.y() - d.y();
  const double bdx = b.x() - d.x(), bdy = b.y() - d.y();
  const double cdx = c.x() - d.x(), cdy = c.y() - d.y();
  const double alift = adx * adx + ady * ady;
  const double blift = bdx * bdx + bdy * bdy;
  const double clift = cdx * cdx + cdy * cdy;
  return alift * (bdx * cdy - bdy * cdx) + blift * (cdx * ady - cdy * adx) +
         clift * (adx * bdy - ady * bdx);
}

bool pointOnSegment(const Vec2& a, const Vec2& b, const Vec2& p) {
  if (orient2d(a, b, p) != 0) return false;
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}

SegmentRelation classifySegments(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const int o1 = sign(orient2d(a, b, c)), o2 = sign(orient2d(a, b, d));
  const int o3 = sign(orient2d(c, d, a)), o4 = sign(orient2d(c, d, b));
  if (o1 == 0 && o2 == 0) {
    int shared = pointOnSegment(a, b, c) + pointOnSegment(a, b, d) + pointOnSegment(c, d, a) +
                 pointOnSegment(c, d, b);
    if (shared == 0) return SegmentRelation::Disjoint;
    const bool sameEndpoint = a == c || a == d || b == c || b == d;
    if (shared == 2 && sameEndpoint && !(a == c && b == d) && !(a == d && b == c))
      return SegmentRelation::Touch;
    return SegmentRelation::CollinearOverlap;
  }
  if (o1 * o2 > 0 || o3 * o4 > 0) return SegmentRelation::Disjoint;
  if (o1 == 0 || o2 == 0 || o3 == 0 || o4 == 0) return SegmentRelation::Touch;
  return SegmentRelation::ProperCross;
}

bool segmentsCrossProperly(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  return classifySegments(a, b, c, d) == SegmentRelation::ProperCross;
}

TriangleLocation locateInTriangle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& p) {
  const int s = sign(orient2d(a, b, c));
  if (s == 0) return TriangleLocation::Outside;
  const int o1 = s * sign(orient2d(a, b, p)), o2 = s * sign(orient2d(b, c, p)),
            o3 = s * sign(orient2d(c, a, p));
  if (o1 < 0 || o2 < 0 || o3 < 0) return TriangleLocation::Outside;
  const int zeros = (o1 == 0) + (o2 == 0) + (o3 == 0);
  if (zeros == 0) return TriangleLocation::Inside;
  return zeros == 1 ? TriangleLocation::OnEdge : TriangleLocation::OnVertex;
}

bool pointInTriangleStrict(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& p) {
  return locateInTriangle(a, b, c, p) == TriangleLocation::Inside;
}

}  // namespace fm
