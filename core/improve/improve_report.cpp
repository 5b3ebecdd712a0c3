#include "core/improve/improve_report.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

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
  Corner smallest{-1, 0, -std::numeric_limits<double>::infinity()};
  Corner largest{-1, 0, std::numeric_limits<double>::infinity()};
  double minRho = std::numeric_limits<double>::infinity(), sumRho = 0.0;
  for (int t = 0; t < s.triangles; ++t) {
    const Triangle& tri = mesh.triangle(t);
    const Vec2* p[3] = {&mesh.point(tri[0]), &mesh.point(tri[1]), &mesh.point(tri[2])};
    const double rho = radiusRatio(*p[0], *p[1], *p[2]);
    minRho = std::min(minRho, rho);
    sumRho += rho;
    if (rho < threshold) ++s.belowThreshold;
    if (orient2d(*p[0], *p[1], *p[2]) <= 0) ++s.inverted;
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
    if (const double c = cotangentAt(shortest); c > smallest.cotangent || smallest.triangle < 0)
      smallest = {t, shortest, c};
    if (const double c = cotangentAt(longest); c < largest.cotangent || largest.triangle < 0)
      largest = {t, longest, c};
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
