#include "app/cli/read_options.h"

namespace fm::cli {

OptionSpec projectionOption() {
  return {"--projection", "equirect|utm|utm:ZONE",
          "how a .geojson input's lon/lat become km: equirectangular about the centroid "
          "(default), or UTM in the centroid's zone or the ZONE given (33N, 19S)"};
}

ReadOptions readOptions(const Arguments& args) {
  ReadOptions options;
  std::string error;
  if (!parseGeoProjection(args.value("--projection", "equirect"), options.geojson, &error))
    throw UsageError("--projection: " + error);
  return options;
}

}  // namespace fm::cli
