#include "app/cli/read_options.h"

namespace fm::cli {

OptionSpec projectionOption() {
  return {"--projection", "equirect|utm|utm:ZONE",
          "how a .geojson input's lon/lat become km: equirectangular about the centroid "
          "(default), or UTM in the centroid's zone or the ZONE given (33N, 19S)"};
}

ReadOptions readOptions(const Arguments& args) {
  ReadOptions options;
  const std::string projection = args.value("--projection", "equirect");
  if (projection == "utm" || projection.rfind("utm:", 0) == 0) {
    options.geojson.projection = GeoProjection::Utm;
    if (projection.size() > 4) {
      options.geojson.utmZone = parseUtmZone(projection.substr(4));
      if (!options.geojson.utmZone)
        throw UsageError(
            "--projection utm:ZONE needs a zone 1 to 60 with N or S, as utm:33N, "
            "not '" +
            projection + "'");
    }
  } else if (projection != "equirect") {
    throw UsageError("--projection must be equirect, utm or utm:ZONE, not '" + projection + "'");
  }
  return options;
}

}  // namespace fm::cli
