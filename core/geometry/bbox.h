#pragma once

#include <algorithm>
#include <limits>

#include "core/geometry/vec2.h"

namespace fm {

// An axis-aligned box; empty until a point is added.
struct BBox {
  Vec2 min{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  Vec2 max{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};

  bool empty() const { return min.x() > max.x() || min.y() > max.y(); }
  void extend(const Vec2& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  void extend(const BBox& b) {
    min = min.cwiseMin(b.min);
    max = max.cwiseMax(b.max);
  }
  Vec2 size() const { return empty() ? Vec2(0, 0) : Vec2(max - min); }
  Vec2 center() const { return 0.5 * (min + max); }
  double diagonal() const { return size().norm(); }
  bool contains(const Vec2& p) const {
    return p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y();
  }
  bool intersects(const BBox& b) const {
    return !(b.min.x() > max.x() || b.max.x() < min.x() || b.min.y() > max.y() ||
             b.max.y() < min.y());
  }
  BBox inflated(double margin) const {
    BBox b = *this;
    b.min.array() -= margin;
    b.max.array() += margin;
    return b;
  }
};

}  // namespace fm
