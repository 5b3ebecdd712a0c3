#include "core/domain/domain.h"

namespace fm {

int Domain::addLoop(const std::vector<Vec2>& points, int marker) {
  const int first = static_cast<int>(vertices.size());
  const int n = static_cast<int>(points.size());
  for (const Vec2& p : points) addVertex(p, 0.0, marker);
  for (int i = 0; i < n; ++i) addSegment(first + i, first + (i + 1) % n, marker);
  return first;
}

BBox Domain::bounds() const {
  BBox box;
  for (const DomainVertex& v : vertices) box.extend(v.position);
  return box;
}

}  // namespace fm
