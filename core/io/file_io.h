#pragma once

#include <string>
#include <vector>

#include "core/io/format_error.h"
#include "core/io/geojson_format.h"
#include "core/io/gmsh_format.h"
#include "core/io/project.h"
#include "core/io/svg_export.h"

namespace fm {

// The extensions readFile and writeFile take, with their dots, in the order to list them.
const std::vector<std::string>& readableExtensions();
const std::vector<std::string>& writableExtensions();

struct ReadOptions {
  GeoJsonOptions geojson;  // how a .geojson is projected
};

// Reads by extension: .poly, .node, .ele (with its .node), .msh (2.2 or 4.1), .fmproj, .geojson
// (GeoJSON polygons, projected to kilometres: readGeoJson) and .svg (readSvg).
// Throws FormatError on anything it cannot read completely and consistently.
Project readFile(const std::string& path, const ReadOptions& options = {});

struct WriteOptions {
  MshVersion mshVersion = MshVersion::V41;
  bool mshBinary = false;  // binary .msh (4.1 only)
  int threads = 1;         // threads formatting a large file (0: all); the bytes are the same
  SvgOptions svg;
};

// Writes by extension: .poly (domain), .node/.ele (mesh), .msh (mesh; the domain's segments when
// there is no mesh), .vtu (mesh), .svg (figure), .fmproj (everything). Throws FormatError when it
// cannot.
void writeFile(const std::string& path, const Project& project, const WriteOptions& options = {});

}  // namespace fm
