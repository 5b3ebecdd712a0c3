#include "core/quality/triangle_quality.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace fm {

namespace {

// Interior angles in radians, from the law of cosines on the squared lengths.
std::array<double, 3> angles(const Vec2& a, const Vec2& b, const Vec2& c) {
  const Vec2 ab = b - a, bc = c - b, ca = a - c;
  auto angleBetween = [](const Vec2& u, const Vec2& v) {
    // Angle between u and v via atan2 of cross and dot: accurate for tiny and obtuse angles.
    return std::atan2(std::abs(u.x() * v.y() - u.y() * v.x()), u.dot(v));
  };
  return {angleBetween(ab, Vec2(-ca)), angleBetween(bc, Vec2(-ab)), angleBetween(ca, Vec2(-bc))};
}

}  // namespace

double cornerAngle(const Vec2& p, const Vec2& q, const Vec2& r) {
  const Vec2 u = q - p, v = r - p;
  return std::atan2(std::abs(u.x() * v.y() - u.y() * v.x()), u.dot(v));
}

double minAngleDegrees(const Vec2& a, const Vec2& b, const Vec2& c) {
  const auto t = angles(a, b, c);
  // The smallest of three angles summing to 180 is at most 60, whatever the rounding.
  return std::min(std::min({t[0], t[1], t[2]}) * 180.0 / std::numbers::pi, 60.0);
}

double maxAngleDegrees(const Vec2& a, const Vec2& b, const Vec2& c) {
  const auto t = angles(a, b, c);
  return std::clamp(std::max({t[0], t[1], t[2]}) * 180.0 / std::numbers::pi, 60.0, 180.0);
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
