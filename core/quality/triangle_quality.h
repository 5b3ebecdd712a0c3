#pragma once

#include <algorithm>
#include <optional>
#include <string_view>

#include "core/geometry/vec2.h"

// Per-triangle shape and size measures. Inputs are the corners in counter-clockwise order.
namespace fm {

// Signed area: positive for counter-clockwise corners.
inline double signedArea(const Vec2& a, const Vec2& b, const Vec2& c) {
  return 0.5 * cross(a, b, c);
}

// Radius ratio rho = 2 r_in / R_circ = 16 A^2 / (l0 l1 l2 (l0 + l1 + l2)): 1 for an equilateral
// triangle, 0 for a degenerate one; negative (same magnitude) for a clockwise triangle.
// Inline: smoothing trials, flips and the whole-mesh measurements call it millions of times.
inline double radiusRatio(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double l0 = (b - c).norm(), l1 = (c - a).norm(), l2 = (a - b).norm();
  const double denominator = l0 * l1 * l2 * (l0 + l1 + l2);
  if (denominator <= 0) return 0.0;
  const double area = signedArea(a, b, c);
  // Rounding can push a near-equilateral triangle a few ulps past the bound of 1.
  const double rho = std::min(16.0 * area * area / denominator, 1.0);
  return area < 0 ? -rho : rho;
}

// The angle at corner p of the triangle (p, q, r), in radians, either orientation; atan2 keeps
// tiny and obtuse angles accurate.
double cornerAngle(const Vec2& p, const Vec2& q, const Vec2& r);

// Smallest and largest interior angle, in degrees.
double minAngleDegrees(const Vec2& a, const Vec2& b, const Vec2& c);
double maxAngleDegrees(const Vec2& a, const Vec2& b, const Vec2& c);

// Longest edge over shortest altitude, as Triangle reports it: 2/sqrt(3) for an equilateral
// triangle, +infinity for a degenerate one.
double aspectRatio(const Vec2& a, const Vec2& b, const Vec2& c);

// Mean edge length over the target size (1 = on target).
double sizeRatio(const Vec2& a, const Vec2& b, const Vec2& c, double targetSize);

enum class Metric { RadiusRatio, MinAngle, MaxAngle, AspectRatio, SizeRatio };

// "radius-ratio", "min-angle", "max-angle", "aspect", "size-ratio".
std::string_view metricName(Metric m);
std::optional<Metric> parseMetric(std::string_view name);
// True when larger values are better (radius ratio, min angle).
bool higherIsBetter(Metric m);

double evaluate(Metric m, const Vec2& a, const Vec2& b, const Vec2& c, double targetSize = 1.0);

}  // namespace fm
