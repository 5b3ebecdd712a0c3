#pragma once

#include <vector>

#include "core/domain/domain.h"
#include "core/geometry/bbox.h"

namespace fm::ui {

// What lies under the cursor: the nearest vertex within the tolerance wins over a hole point,
// which wins over the nearest segment.
struct DomainPick {
  enum class Kind { None, Vertex, Hole, Segment };
  Kind kind = Kind::None;
  int id = -1;
  Vec2 point{0, 0};  // the vertex or hole point, or the closest point on the segment
  double distance = 0.0;
  explicit operator bool() const { return kind != Kind::None; }
};

// `tolerance` is a world distance (the view's pixel tolerance times its world-per-pixel).
DomainPick pickDomain(const Domain& domain, const Vec2& p, double tolerance);

// The closest point to p on segment ab.
Vec2 closestOnSegment(const Vec2& a, const Vec2& b, const Vec2& p);

std::vector<int> verticesInBox(const Domain& domain, const BBox& box);
std::vector<int> segmentsInBox(const Domain& domain, const BBox& box);  // both ends inside
std::vector<int> holesInBox(const Domain& domain, const BBox& box);

}  // namespace fm::ui
