#include "ui/editor/domain_pick.h"

#include <algorithm>
#include <limits>

namespace fm::ui {

Vec2 closestOnSegment(const Vec2& a, const Vec2& b, const Vec2& p) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 <= 0) return a;
  const double t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return a + t * ab;
}

DomainPick pickDomain(const Domain& domain, const Vec2& p, double tolerance) {
  DomainPick best;
  double bestDistance = tolerance;
  const int nv = static_cast<int>(domain.vertices.size());
  for (int v = 0; v < nv; ++v) {
    const double d = (domain.point(v) - p).norm();
    if (d <= bestDistance) {
      bestDistance = d;
      best = {DomainPick::Kind::Vertex, v, domain.point(v), d};
    }
  }
  if (best) return best;
  for (int h = 0; h < static_cast<int>(domain.holes.size()); ++h) {
    const double d = (domain.holes[static_cast<size_t>(h)] - p).norm();
    if (d <= bestDistance) {
      bestDistance = d;
      best = {DomainPick::Kind::Hole, h, domain.holes[static_cast<size_t>(h)], d};
    }
  }
  if (best) return best;
  for (int s = 0; s < static_cast<int>(domain.segments.size()); ++s) {
    const Segment& seg = domain.segments[static_cast<size_t>(s)];
    if (seg.a < 0 || seg.b < 0 || seg.a >= nv || seg.b >= nv) continue;
    const Vec2 q = closestOnSegment(domain.point(seg.a), domain.point(seg.b), p);
    const double d = (q - p).norm();
    if (d <= bestDistance) {
      bestDistance = d;
      best = {DomainPick::Kind::Segment, s, q, d};
    }
  }
  return best;
}

std::vector<int> verticesInBox(const Domain& domain, const BBox& box) {
  std::vector<int> out;
  for (int v = 0; v < static_cast<int>(domain.vertices.size()); ++v)
    if (box.contains(domain.point(v))) out.push_back(v);
  return out;
}

std::vector<int> segmentsInBox(const Domain& domain, const BBox& box) {
  std::vector<int> out;
  const int nv = static_cast<int>(domain.vertices.size());
  for (int s = 0; s < static_cast<int>(domain.segments.size()); ++s) {
    const Segment& seg = domain.segments[static_cast<size_t>(s)];
    if (seg.a < 0 || seg.b < 0 || seg.a >= nv || seg.b >= nv) continue;
    if (box.contains(domain.point(seg.a)) && box.contains(domain.point(seg.b))) out.push_back(s);
  }
  return out;
}

std::vector<int> holesInBox(const Domain& domain, const BBox& box) {
  std::vector<int> out;
  for (int h = 0; h < static_cast<int>(domain.holes.size()); ++h)
    if (box.contains(domain.holes[static_cast<size_t>(h)])) out.push_back(h);
  return out;
}

}  // namespace fm::ui
