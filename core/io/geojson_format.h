#pragma once

#include <string>
#include <vector>

#include "core/domain/domain.h"
#include "core/io/map_projection.h"

namespace fm {

enum class GeoProjection {
  Equirectangular,  // about the vertices' centroid
  Utm,              // Universal Transverse Mercator, WGS84
};

struct GeoJsonOptions {
  // Rings with fewer distinct vertices are left out (a ring of 3 is a triangle).
  int minRingVertices = 3;
  GeoProjection projection = GeoProjection::Equirectangular;
  std::optional<UtmZone> utmZone;  // Utm: the zone; none: the zone of the vertices' centroid
};

// The projection a command line or a dialog names: "equirect", "utm" (the centroid's zone) or
// "utm:ZONE" (as utm:33N). Returns false, with what is wrong in *error, when text names none.
bool parseGeoProjection(const std::string& text, GeoJsonOptions& options, std::string* error);

// A loop of the domain read, named from its feature's properties.
struct GeoJsonLoop {
  std::string name;     // the feature's "name" property (or "NAME", "id"), else "feature K"
  int feature = 0;      // the feature's index in the file
  int firstVertex = 0;  // the loop's vertices are firstVertex .. firstVertex + vertexCount - 1
  int vertexCount = 0;
  bool hole = false;
};

struct GeoJsonContents {
  Domain domain;
  std::vector<GeoJsonLoop> loops;
  double originLon = 0, originLat = 0;  // the vertices' centroid, degrees
  std::string projection;               // "equirectangular about (lon, lat)" or "UTM zone 33N"
};

// Reads the Polygon and MultiPolygon geometries of a GeoJSON file (a FeatureCollection, a
// Feature or a bare geometry; other geometry types are skipped) as a domain in a local planar
// frame, in kilometres: lon/lat projected equirectangularly about the centroid of the vertices
// (x = R (lon - lon0) cos lat0, y = R (lat - lat0), R = 6371), or by option to UTM easting and
// northing (utmProject, divided by 1000; a vertex more than 60 degrees of longitude from the
// zone's central meridian is an error). Each polygon's outer ring is a loop
// with marker 1 and each hole a loop with marker 2 and a hole point inside it; a ring's closing
// vertex and repeated consecutive vertices are dropped, nothing else is changed (defects stay,
// for repair). Throws FormatError naming the JSON path of anything malformed, or when the file
// holds no polygon.
GeoJsonContents readGeoJson(const std::string& path, const GeoJsonOptions& options = {});

}  // namespace fm
