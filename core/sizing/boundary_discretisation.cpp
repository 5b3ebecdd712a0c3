#include "core/sizing/boundary_discretisation.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/domain/resample.h"

namespace fm {

BoundaryDiscretisation discretiseBoundary(const Domain& domain, const SizeField& size) {
  const int numVertices = static_cast<int>(domain.vertices.size());
  std::vector<long long> pieces(domain.segments.size(), 1);
  BoundaryDiscretisation out;
  long long added = 0;
  for (size_t i = 0; i < domain.segments.size(); ++i) {
    const Segment& s = domain.segments[i];
    if (s.a < 0 || s.b < 0 || s.a >= numVertices || s.b >= numVertices) continue;
    const Vec2 &a = domain.point(s.a), &b = domain.point(s.b);
    const double local = std::min({size.size(a), size.size(0.5 * (a + b)), size.size(b)});
    if (!(local > 0) || !std::isfinite(local)) continue;
    const double ratio = (b - a).norm() / local;
    if (!(ratio >= 1.5)) continue;
    // Capped before the conversion, so a tiny size fails splitSegments' count check.
    pieces[i] = ratio > 1e15 ? static_cast<long long>(1e15) : std::llround(ratio);
    ++out.splitSegments;
    added += pieces[i] - 1;
  }
  out.domain = out.splitSegments ? splitSegments(domain, pieces) : domain;
  out.addedVertices = static_cast<int>(std::min<long long>(added, kMaxResampledVertices));
  return out;
}

}  // namespace fm
