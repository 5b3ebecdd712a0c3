#include "core/improve/improve_report.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "core/geometry/predicates.h"
#include "core/quality/triangle_quality.h"

namespace fm {

namespace {}  // namespace

QualitySnapshot measureQuality(const TriMesh& mesh, double threshold) {
  QualitySnapshot s;
  s.threshold = threshold;
  s.triangles = mesh.numTriangles();
  if (s.triangles == 0) return s;
  // Angles are compared through their cotangents, dot / |cross| (|cross| is the same at every
  // corner of a triangle), so only the two extreme corners need an atan2 at the end.
  struct Corner {
    int triangle = -1;
    int corner = 0;
    double cotangent = 0.0;
  };
  // Chunks of a fixed size, measured in parallel and combined in order: the same numbers, to
  // the last bit, for any number of threads.
  struct Part {
    Corner smallest{-1, 0, -std::numeric_limits<double>::infinity()};
    Corner largest{-1, 0, std::numeric_limits<double>::infinity()};
    double minRho = std::numeric_limits<double>::infinity(), sumRho = 0.0;
    int below = 0, inverted = 0;
  };
  constexpr int kChunk = 1 << 16;
  std::vector<Part> parts(static_cast<size_t>((s.triangles + kChunk - 1) / kChunk));
  auto measure = [&](size_t chunk) {
    Part& part = parts[chunk];
    const int end = std::min(s.triangles, static_cast<int>(chunk + 1) * kChunk);
    for (int t = static_cast<int>(chunk) * kChunk; t < end; ++t) {
      const Triangle& tri = mesh.triangle(t);
      const Vec2* p[3] = {&mesh.point(tri[0]), &mesh.point(tri[1]), &mesh.point(tri[2])};
      const double rho = radiusRatio(*p[0], *p[1], *p[2]);
      part.minRho = std::min(part.minRho, rho);
      part.sumRho += rho;
      if (rho < threshold) ++part.below;
      if (orient2d(*p[0], *p[1], *p[2]) <= 0) ++part.inverted;
      // The smallest angle faces the shortest edge and the largest the longest one.
      const double lengths[3] = {(*p[1] - *p[2]).squaredNorm(), (*p[2] - *p[0]).squaredNorm(),
                                 (*p[0] - *p[1]).squaredNorm()};
      const int shortest = static_cast<int>(std::min_element(lengths, lengths + 3) - lengths);
      const int longest = static_cast<int>(std::max_element(lengths, lengths + 3) - lengths);
      const double twiceArea = std::abs(cross(*p[0], *p[1], *p[2]));
      auto cotangentAt = [&](int k) {
        const double dot = (*p[(k + 1) % 3] - *p[k]).dot(*p[(k + 2) % 3] - *p[k]);
        // A degenerate corner: 0 degrees (dot > 0), 180 degrees (dot < 0); a repeated point
        // counts as 0 degrees.
        if (twiceArea == 0)
          return dot < 0 ? -std::numeric_limits<double>::infinity()
                         : std::numeric_limits<double>::infinity();
        return dot / twiceArea;
      };
      if (const double c = cotangentAt(shortest);
          c > part.smallest.cotangent || part.smallest.triangle < 0)
        part.smallest = {t, shortest, c};
      if (const double c = cotangentAt(longest);
          c < part.largest.cotangent || part.largest.triangle < 0)
        part.largest = {t, longest, c};
    }
  };
  if (parts.size() > 1)
    tbb::parallel_for(size_t{0}, parts.size(), measure);
  else
    measure(0);
  Corner smallest{-1, 0, -std::numeric_limits<double>::infinity()};
  Corner largest{-1, 0, std::numeric_limits<double>::infinity()};
  double minRho = std::numeric_limits<double>::infinity(), sumRho = 0.0;
  for (const Part& part : parts) {
    minRho = std::min(minRho, part.minRho);
    sumRho += part.sumRho;
    s.belowThreshold += part.below;
    s.inverted += part.inverted;
    if (part.smallest.cotangent > smallest.cotangent || smallest.triangle < 0)
      smallest = part.smallest;
    if (part.largest.cotangent < largest.cotangent || largest.triangle < 0) largest = part.largest;
  }
  auto angleOf = [&](const Corner& c) {
    const Triangle& tri = mesh.triangle(c.triangle);
    return cornerAngle(mesh.point(tri[c.corner]), mesh.point(tri[(c.corner + 1) % 3]),
                       mesh.point(tri[(c.corner + 2) % 3]));
  };
  constexpr double kDegrees = 180.0 / std::numbers::pi;
  s.minRadiusRatio = minRho;
  s.meanRadiusRatio = sumRho / s.triangles;
  s.minAngle = angleOf(smallest) * kDegrees;
  s.maxAngle = angleOf(largest) * kDegrees;
  return s;
}

ImproveCounts& ImproveCounts::operator+=(const ImproveCounts& other) {
  moves += other.moves;
  rejectedMoves += other.rejectedMoves;
  flips += other.flips;
  collapses += other.collapses;
  vertexRemovals += other.vertexRemovals;
  sweeps += other.sweeps;
  return *this;
}

}  // namespace fm
