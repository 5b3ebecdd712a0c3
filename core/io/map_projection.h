#pragma once

#include <optional>
#include <string>

#include "core/geometry/vec2.h"

namespace fm {

// A zone of the Universal Transverse Mercator system: 1..60, each 6 degrees of longitude wide,
// zone 1 from 180 W; south moves the false northing to 10,000 km.
struct UtmZone {
  int number = 0;
  bool south = false;
};

// The zone a longitude and latitude (degrees) lie in, without the exceptions around Norway and
// Svalbard.
UtmZone utmZoneAt(double lon, double lat);

// Parses "33N", "19S" or "33" (north); nullopt for anything else.
std::optional<UtmZone> parseUtmZone(const std::string& text);
std::string utmZoneName(const UtmZone& zone);  // "33N"

// The zone's central meridian, degrees.
double utmCentralMeridian(const UtmZone& zone);

// Easting and northing in metres of a WGS84 longitude and latitude (degrees) in the zone, by
// Krueger's series to the third order in n (within a millimetre over a zone, and within
// centimetres tens of degrees beyond it). The longitude is taken modulo 360 about the zone's
// central meridian.
Vec2 utmProject(double lon, double lat, const UtmZone& zone);

}  // namespace fm
