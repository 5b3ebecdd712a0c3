#pragma once

#include "app/cli/arguments.h"
#include "core/io/file_io.h"

// The options of the commands that read a domain: how a GeoJSON input is projected.
namespace fm::cli {

OptionSpec projectionOption();

// --projection equirect (the default) | utm (the zone of the centroid) | utm:ZONE (33N, 19S).
ReadOptions readOptions(const Arguments& args);

}  // namespace fm::cli
