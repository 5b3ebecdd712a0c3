#include "core/improve/improve_report.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/geometry/predicates.h"
#include "core/quality/triangle_quality.h"

namespace fm {

namespace {

// The angle at corner p of triangle (p, q, r), in radians; atan2 keeps tiny and obtuse angles
// accurate.
double cornerAngle(const Vec2& p, const Vec2& q, const Vec2& r) {
  const Vec2 u = q - p, v = r - p;
  return std::atan2(std::abs(u.x() * v.y() - u.y() * v.x()), u.dot(v));
}

}  // namespace

QualitySnapshot measureQuality(const TriMesh& mesh, double threshold) {
  QualitySnapshot s;
  s.threshold = threshold;
  s.triangles = mesh.numTriangles();
  if (s.triangles == 0) return s;
  double minRho = std::numeric_limits<double>::infinity(), sumRho = 0.0;
  double minAngle = std::numeric_limits<double>::infinity(), maxAngle = 0.0;
  for (const Triangle& t : mesh.triangles) {
    const Vec2& a = mesh.point(t[0]);
    const Vec2& b = mesh.point(t[1]);
    const Vec2& c = mesh.point(t[2]);
    const double rho = radiusRatio(a, b, c);
    minRho = std::min(minRho, rho);
    sumRho += rho;
    if (rho < threshold) ++s.belowThreshold;
    if (orient2d(a, b, c) <= 0) ++s.inverted;
    // The smallest angle faces the shortest edge and the largest the longest one.
    const double la = (b - c).squaredNorm(), lb = (c - a).squaredNorm(), lc = (a - b).squaredNorm();
    const Vec2* corners[3] = {&a, &b, &c};
    const double lengths[3] = {la, lb, lc};
    const int shortest = static_cast<int>(std::min_element(lengths, lengths + 3) - lengths);
    const int longest = static_cast<int>(std::max_element(lengths, lengths + 3) - lengths);
    auto angleAt = [&](int k) {
      return cornerAngle(*corners[k], *corners[(k + 1) % 3], *corners[(k + 2) % 3]);
    };
    minAngle = std::min(minAngle, angleAt(shortest));
    maxAngle = std::max(maxAngle, angleAt(longest));
  }
  constexpr double kDegrees = 180.0 / std::numbers::pi;
  s.minRadiusRatio = minRho;
  s.meanRadiusRatio = sumRho / s.triangles;
  s.minAngle = minAngle * kDegrees;
  s.maxAngle = maxAngle * kDegrees;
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
