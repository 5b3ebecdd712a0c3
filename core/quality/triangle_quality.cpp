#include "core/quality/triangle_quality.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace fm {

namespace {

// Angle between u and v via atan2 of cross and dot: accurate for tiny and obtuse angles.
double angleBetween(const Vec2& u, const Vec2& v) {
  return std::atan2(std::abs(u.x() * v.y() - u.y() * v.x()), u.dot(v));
}

// The smallest (smallest = true) or largest interior angle in radians, as the least or greatest
// of the three atan2 angles. The smallest angle faces the shortest edge and the largest the
// longest: only the corners whose opposite edge is within a relative 1e-6 of that one (in
// squared length) can hold it once rounded, unless the triangle is so flat (twice its area
// below 1e-3 of its longest edge squared) that rounding in the cross products may reorder
// them, where all three are measured. So most triangles need one atan2, not three, for the
// same value.
double extremeAngle(const Vec2& a, const Vec2& b, const Vec2& c, bool smallest) {
  const Vec2 ab = b - a, bc = c - b, ca = a - c;
  const double facing[3] = {bc.squaredNorm(), ca.squaredNorm(), ab.squaredNorm()};
  const double longest = std::max({facing[0], facing[1], facing[2]});
  const double target = smallest ? std::min({facing[0], facing[1], facing[2]}) : longest;
  if (!(std::abs(cross(a, b, c)) >= 1e-3 * longest)) {  // flat, or not finite
    const double t[3] = {angleBetween(ab, Vec2(-ca)), angleBetween(bc, Vec2(-ab)),
                         angleBetween(ca, Vec2(-bc))};
    return smallest ? std::min({t[0], t[1], t[2]}) : std::max({t[0], t[1], t[2]});
  }
  double best =
      smallest ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    if (smallest ? facing[k] > target * (1 + 1e-6) : facing[k] < target * (1 - 1e-6)) continue;
    const double angle = k == 0   ? angleBetween(ab, Vec2(-ca))
                         : k == 1 ? angleBetween(bc, Vec2(-ab))
                                  : angleBetween(ca, Vec2(-bc));
    best = smallest ? std::min(best, angle) : std::max(best, angle);
  }
  return best;
}

}  // namespace

double cornerAngle(const Vec2& p, const Vec2& q, const Vec2& r) {
  const Vec2 u = q - p, v = r - p;
  return std::atan2(std::abs(u.x() * v.y() - u.y() * v.x()), u.dot(v));
}

double minAngleDegrees(const Vec2& a, const Vec2& b, const Vec2& c) {
  // The smallest of three angles summing to 180 is at most 60, whatever the rounding.
  return std::min(extremeAngle(a, b, c, true) * 180.0 / std::numbers::pi, 60.0);
}

double maxAngleDegrees(const Vec2& a, const Vec2& b, const Vec2& c) {
  return std::clamp(extremeAngle(a, b, c, false) * 180.0 / std::numbers::pi, 60.0, 180.0);
}

double aspectRatio(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double longest2 =
      std::max({(b - c).squaredNorm(), (c - a).squaredNorm(), (a - b).squaredNorm()});
  const double twiceArea = std::abs(cross(a, b, c));
  if (twiceArea <= 0) return std::numeric_limits<double>::infinity();
  // longest / (2A / longest) = longest^2 / 2A
  return longest2 / twiceArea;
}

double sizeRatio(const Vec2& a, const Vec2& b, const Vec2& c, double targetSize) {
  const double mean = ((b - c).norm() + (c - a).norm() + (a - b).norm()) / 3.0;
  return targetSize > 0 ? mean / targetSize : std::numeric_limits<double>::quiet_NaN();
}

std::string_view metricName(Metric m) {
  switch (m) {
    case Metric::RadiusRatio:
      return "radius-ratio";
    case Metric::MinAngle:
      return "min-angle";
    case Metric::MaxAngle:
      return "max-angle";
    case Metric::AspectRatio:
      return "aspect";
    case Metric::SizeRatio:
      return "size-ratio";
  }
  return "unknown";
}

std::optional<Metric> parseMetric(std::string_view name) {
  for (Metric m : {Metric::RadiusRatio, Metric::MinAngle, Metric::MaxAngle, Metric::AspectRatio,
                   Metric::SizeRatio})
    if (metricName(m) == name) return m;
  return std::nullopt;
}

bool higherIsBetter(Metric m) {
  return m == Metric::RadiusRatio || m == Metric::MinAngle;
}

double evaluate(Metric m, const Vec2& a, const Vec2& b, const Vec2& c, double targetSize) {
  switch (m) {
    case Metric::RadiusRatio:
      return radiusRatio(a, b, c);
    case Metric::MinAngle:
      return minAngleDegrees(a, b, c);
    case Metric::MaxAngle:
      return maxAngleDegrees(a, b, c);
    case Metric::AspectRatio:
      return aspectRatio(a, b, c);
    case Metric::SizeRatio:
      return sizeRatio(a, b, c, targetSize);
  }
  return 0.0;
}

}  // namespace fm
