#include "core/sizing/triangle_estimate.h"

#include <cmath>

namespace fm {

double estimateTriangles(const SizeField& size, const BBox& bounds, double area) {
  constexpr int kSamples = 32;  // per side
  const double equilateral = std::sqrt(3.0) / 4.0;
  if (!(area > 0) || bounds.empty()) return 0.0;
  double density = 0.0;
  int counted = 0;
  for (int i = 0; i < kSamples; ++i)
    for (int j = 0; j < kSamples; ++j) {
      const Vec2 p(bounds.min.x() + (i + 0.5) / kSamples * (bounds.max.x() - bounds.min.x()),
                   bounds.min.y() + (j + 0.5) / kSamples * (bounds.max.y() - bounds.min.y()));
      const double h = size.size(p);
      if (!(h > 0) || !std::isfinite(h)) continue;
      density += 1.0 / (h * h);
      ++counted;
    }
  if (counted == 0) return 0.0;
  return area * (density / counted) / equilateral;
}

}  // namespace fm
