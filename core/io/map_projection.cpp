#include "core/io/map_projection.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>

namespace fm {

namespace {

constexpr double kWgs84A = 6378137.0;            // semi-major axis, metres
constexpr double kWgs84F = 1.0 / 298.257223563;  // flattening
constexpr double kUtmScale = 0.9996;
constexpr double kFalseEasting = 500000.0;
constexpr double kFalseNorthingSouth = 10000000.0;
constexpr double kDegree = std::numbers::pi / 180.0;

}  // namespace

UtmZone utmZoneAt(double lon, double lat) {
  const double wrapped = lon - 360.0 * std::floor((lon + 180.0) / 360.0);  // [-180, 180)
  const int number = std::clamp(static_cast<int>(std::floor((wrapped + 180.0) / 6.0)) + 1, 1, 60);
  return {number, lat < 0};
}

std::optional<UtmZone> parseUtmZone(const std::string& text) {
  size_t digits = 0;
  while (digits < text.size() && digits < 2 &&
         std::isdigit(static_cast<unsigned char>(text[digits])))
    ++digits;
  if (digits == 0) return std::nullopt;
  const int number = std::stoi(text.substr(0, digits));
  const std::string rest = text.substr(digits);
  if (number < 1 || number > 60) return std::nullopt;
  if (rest.empty() || rest == "N" || rest == "n") return UtmZone{number, false};
  if (rest == "S" || rest == "s") return UtmZone{number, true};
  return std::nullopt;
}

std::string utmZoneName(const UtmZone& zone) {
  return std::to_string(zone.number) + (zone.south ? "S" : "N");
}

double utmCentralMeridian(const UtmZone& zone) {
  return 6.0 * zone.number - 183.0;
}

Vec2 utmProject(double lon, double lat, const UtmZone& zone) {
  const double n = kWgs84F / (2.0 - kWgs84F);
  const double n2 = n * n, n3 = n2 * n;
  const double rectifying = kWgs84A / (1.0 + n) * (1.0 + n2 / 4.0 + n2 * n2 / 64.0);
  const double alpha[3] = {n / 2.0 - 2.0 * n2 / 3.0 + 5.0 * n3 / 16.0,
                           13.0 * n2 / 48.0 - 3.0 * n3 / 5.0, 61.0 * n3 / 240.0};
  double dLon = lon - utmCentralMeridian(zone);
  dLon -= 360.0 * std::floor((dLon + 180.0) / 360.0);
  const double phi = lat * kDegree, lambda = dLon * kDegree;
  const double k = 2.0 * std::sqrt(n) / (1.0 + n);
  const double sinPhi = std::sin(phi);
  const double t = std::sinh(std::atanh(sinPhi) - k * std::atanh(k * sinPhi));
  const double xi = std::atan2(t, std::cos(lambda));
  const double eta = std::atanh(std::sin(lambda) / std::sqrt(1.0 + t * t));
  double easting = eta, northing = xi;
  for (int j = 1; j <= 3; ++j) {
    easting += alpha[j - 1] * std::cos(2.0 * j * xi) * std::sinh(2.0 * j * eta);
    northing += alpha[j - 1] * std::sin(2.0 * j * xi) * std::cosh(2.0 * j * eta);
  }
  return {kFalseEasting + kUtmScale * rectifying * easting,
          (zone.south ? kFalseNorthingSouth : 0.0) + kUtmScale * rectifying * northing};
}

}  // namespace fm
