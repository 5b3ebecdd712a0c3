#include "core/io/geojson_format.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/domain/loops.h"
#include "core/io/format_error.h"
#include "core/io/project_format.h"

namespace fm {

namespace {

using Json = nlohmann::json;

constexpr double kEarthRadiusKm = 6371.0;
constexpr double kUtmReach = 60.0;  // degrees of longitude from the central meridian

struct Ring {
  std::vector<Vec2> lonLat;
  bool hole = false;
  int feature = 0;
};

class GeoJsonReader {
 public:
  GeoJsonReader(const std::string& path, const GeoJsonOptions& options)
      : document_(path), options_(options) {}

  GeoJsonContents read() {
    const Json& root = document_.root();
    if (!root.is_object()) document_.fail("", "a GeoJSON file holds an object");
    const std::string type = typeOf(root, "");
    if (type == "FeatureCollection") {
      const Json* features = document_.member(root, "", "features");
      if (!features || !features->is_array())
        document_.fail("/features", "a FeatureCollection needs an array of features");
      for (size_t i = 0; i < features->size(); ++i)
        feature((*features)[i], "/features/" + std::to_string(i), static_cast<int>(i));
    } else if (type == "Feature") {
      feature(root, "", 0);
    } else {
      names_.push_back("feature 0");
      geometry(root, "", 0);
    }
    if (rings_.empty())
      document_.fail("", "there is no Polygon or MultiPolygon with a ring of at least " +
                             std::to_string(options_.minRingVertices) + " vertices");
    return project();
  }

 private:
  std::string typeOf(const Json& object, const std::string& pointer) const {
    std::string type;
    document_.read(object, pointer, "type", type);
    if (type.empty()) document_.fail(pointer, "a GeoJSON object needs a \"type\"");
    return type;
  }

  void feature(const Json& f, const std::string& pointer, int index) {
    if (typeOf(f, pointer) != "Feature") document_.fail(pointer + "/type", "expected a Feature");
    std::string name = "feature " + std::to_string(index);
    if (const Json* properties = document_.member(f, pointer, "properties");
        properties && properties->is_object())
      for (const char* key : {"name", "NAME", "id"})
        if (const auto it = properties->find(key); it != properties->end()) {
          name = it->is_string() ? it->get<std::string>() : it->dump();
          break;
        }
    names_.push_back(name);
    const Json* g = document_.member(f, pointer, "geometry");
    if (g && !g->is_null()) geometry(*g, pointer + "/geometry", index);
  }

  void geometry(const Json& g, const std::string& pointer, int index) {
    const std::string type = typeOf(g, pointer);
    if (type == "GeometryCollection") {
      const Json* parts = document_.member(g, pointer, "geometries");
      if (!parts || !parts->is_array())
        document_.fail(pointer + "/geometries", "a GeometryCollection needs an array");
      for (size_t i = 0; i < parts->size(); ++i)
        geometry((*parts)[i], pointer + "/geometries/" + std::to_string(i), index);
      return;
    }
    if (type != "Polygon" && type != "MultiPolygon") return;  // points and lines bound nothing
    const Json* coordinates = document_.member(g, pointer, "coordinates");
    const std::string at = pointer + "/coordinates";
    if (!coordinates || !coordinates->is_array())
      document_.fail(at, type + " needs an array of coordinates");
    if (type == "Polygon") {
      polygon(*coordinates, at, index);
      return;
    }
    for (size_t i = 0; i < coordinates->size(); ++i)
      polygon((*coordinates)[i], at + "/" + std::to_string(i), index);
  }

  void polygon(const Json& rings, const std::string& pointer, int index) {
    if (!rings.is_array()) document_.fail(pointer, "a polygon is an array of rings");
    for (size_t k = 0; k < rings.size(); ++k) {
      const std::string at = pointer + "/" + std::to_string(k);
      Ring ring{this->ring(rings[k], at), k > 0, index};
      if (static_cast<int>(ring.lonLat.size()) < options_.minRingVertices) {
        if (k == 0) return;  // an outer ring too small to keep drops its holes with it
        continue;
      }
      rings_.push_back(std::move(ring));
    }
  }

  std::vector<Vec2> ring(const Json& positions, const std::string& pointer) const {
    if (!positions.is_array()) document_.fail(pointer, "a ring is an array of positions");
    std::vector<Vec2> out;
    for (size_t i = 0; i < positions.size(); ++i) {
      const std::string at = pointer + "/" + std::to_string(i);
      const Json& p = positions[i];
      if (!p.is_array() || p.size() < 2)
        document_.fail(at, "a position is an array [longitude, latitude]");
      const Vec2 q(document_.number(p[0], at + "/0"), document_.number(p[1], at + "/1"));
      if (std::abs(q.y()) > 90 || std::abs(q.x()) > 540)
        document_.fail(at, "a position is [longitude, latitude] in degrees, not " + p.dump());
      if (out.empty() || q != out.back()) out.push_back(q);
    }
    if (out.size() > 1 && out.front() == out.back()) out.pop_back();
    return out;
  }

  GeoJsonContents project() const {
    GeoJsonContents out;
    double lonSum = 0, latSum = 0;
    size_t count = 0;
    for (const Ring& r : rings_)
      for (const Vec2& p : r.lonLat) {
        lonSum += p.x();
        latSum += p.y();
        ++count;
      }
    out.originLon = lonSum / static_cast<double>(count);
    out.originLat = latSum / static_cast<double>(count);
    const double degree = M_PI / 180.0;
    const double scaleX = kEarthRadiusKm * std::cos(out.originLat * degree);
    const UtmZone zone = options_.utmZone.value_or(utmZoneAt(out.originLon, out.originLat));
    const bool utm = options_.projection == GeoProjection::Utm;
    if (utm) {
      out.projection = "UTM zone " + utmZoneName(zone);
      for (const Ring& r : rings_)
        for (const Vec2& p : r.lonLat) {
          double dLon = p.x() - utmCentralMeridian(zone);
          dLon -= 360.0 * std::floor((dLon + 180.0) / 360.0);
          if (std::abs(dLon) > kUtmReach)
            document_.fail(
                "", "longitude " + std::to_string(p.x()) + " is " + std::to_string(std::abs(dLon)) +
                        " degrees from the central meridian of UTM zone " + utmZoneName(zone) +
                        ", too far for a transverse Mercator projection (the "
                        "equirectangular one takes it)");
        }
    } else {
      out.projection = "equirectangular about (" + std::to_string(out.originLon) + ", " +
                       std::to_string(out.originLat) + ")";
    }
    auto toPlane = [&](const Vec2& p) -> Vec2 {
      if (utm) return utmProject(p.x(), p.y(), zone) / 1000.0;
      return {scaleX * (p.x() - out.originLon) * degree,
              kEarthRadiusKm * (p.y() - out.originLat) * degree};
    };
    Domain& d = out.domain;
    d.idBase = 1;  // as Triangle files usually count, so a converted .poly reads the same ids
    for (const Ring& r : rings_) {
      std::vector<Vec2> loop;
      for (const Vec2& p : r.lonLat) loop.push_back(toPlane(p));
      const int marker = r.hole ? 2 : 1;
      const int first = static_cast<int>(d.vertices.size());
      for (const Vec2& p : loop) d.addVertex(p, 0.0, marker);
      const int n = static_cast<int>(loop.size());
      for (int i = 0; i < n; ++i) d.addSegment(first + i, first + (i + 1) % n, marker);
      if (r.hole) d.holes.push_back(pointInsideLoop(loop));
      out.loops.push_back({names_[static_cast<size_t>(r.feature)] + (r.hole ? " (hole)" : ""),
                           r.feature, first, n, r.hole});
    }
    return out;
  }

  JsonDocument document_;
  GeoJsonOptions options_;
  std::vector<std::string> names_;  // per feature
  std::vector<Ring> rings_;
};

}  // namespace

bool parseGeoProjection(const std::string& text, GeoJsonOptions& options, std::string* error) {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  if (text == "equirect") {
    options.projection = GeoProjection::Equirectangular;
    options.utmZone.reset();
    return true;
  }
  if (text != "utm" && text.rfind("utm:", 0) != 0)
    return fail("the projection must be equirect, utm or utm:ZONE, not '" + text + "'");
  std::optional<UtmZone> zone;
  if (text.size() > 4) {
    zone = parseUtmZone(text.substr(4));
    if (!zone)
      return fail("utm:ZONE needs a zone 1 to 60 with N or S, as utm:33N, not '" + text + "'");
  }
  options.projection = GeoProjection::Utm;
  options.utmZone = zone;
  return true;
}

GeoJsonContents readGeoJson(const std::string& path, const GeoJsonOptions& options) {
  return GeoJsonReader(path, options).read();
}

}  // namespace fm
