// frontmesh-cli convert: reads any file FrontMesh reads and writes it in the format its output
// extension names.
#include <algorithm>
#include <iostream>

#include "app/cli/commands.h"
#include "app/cli/read_options.h"
#include "core/io/file_io.h"
#include "core/io/text_io.h"

namespace fm::cli {

namespace {

bool listedIn(const std::vector<std::string>& extensions, const std::string& path) {
  return std::find(extensions.begin(), extensions.end(), extensionOf(path)) != extensions.end();
}

std::string listed(const std::vector<std::string>& extensions) {
  std::string out;
  for (const std::string& e : extensions) out += (out.empty() ? "" : " ") + e;
  return out;
}

int runConvert(const Arguments& args) {
  const std::string input = args.positionals().at(0);
  const std::string output = args.positionals().at(1);
  if (!listedIn(readableExtensions(), input))
    throw UsageError("cannot read '" + input + "': the input must be one of " +
                     listed(readableExtensions()));
  if (!listedIn(writableExtensions(), output))
    throw UsageError("cannot write '" + output + "': the output must be one of " +
                     listed(writableExtensions()));

  WriteOptions options;
  const std::string version = args.value("--msh-version", "4.1");
  if (version == "2.2")
    options.mshVersion = MshVersion::V22;
  else if (version != "4.1")
    throw UsageError("--msh-version must be 2.2 or 4.1, not '" + version + "'");
  if (args.has("--binary")) {
    if (extensionOf(output) != ".msh") throw UsageError("--binary applies to a .msh output only");
    if (options.mshVersion != MshVersion::V41) throw UsageError("--binary writes version 4.1 only");
    options.mshBinary = true;
  }
  if (args.has("--threads")) {
    options.threads = args.integer("--threads", -1);
    if (options.threads < 0)
      throw UsageError("option --threads expects 0 (all hardware threads) or a positive count");
  }
  if (args.has("--colour-by")) {
    const std::string name = args.value("--colour-by");
    const auto metric = parseMetric(name);
    if (!metric || *metric == Metric::SizeRatio)
      throw UsageError("--colour-by must be radius-ratio, min-angle, max-angle or aspect, not '" +
                       name + "'");
    options.svg.colourBy = metric;
  }

  const Project project = readFile(input, readOptions(args));
  if (!project.mesh && (extensionOf(output) == ".ele" || extensionOf(output) == ".vtu")) {
    std::cerr << "frontmesh-cli convert: " << input << " holds a domain and no mesh; "
              << extensionOf(output)
              << " needs triangles (mesh it first, or write a .poly, .msh or .fmproj)\n";
    return kExitBadInput;
  }
  writeFile(output, project, options);
  std::cout << input << " -> " << output << ": " << project.domain.vertices.size() << " vertices, "
            << project.domain.segments.size() << " segments";
  if (project.mesh)
    std::cout << ", " << project.mesh->numPoints() << " mesh points, "
              << project.mesh->numTriangles() << " triangles";
  std::cout << "\n";
  exitWithoutTeardown(kExitOk);
}

}  // namespace

Command convertCommand() {
  CommandSpec spec{
      .name = "convert",
      .positionals = "IN OUT",
      .summary = "convert a domain or mesh file to another format, by extension",
      .minPositionals = 2,
      .maxPositionals = 2,
      .options = {{"--msh-version", "2.2|4.1", "Gmsh format version of a .msh output (4.1)"},
                  {"--binary", "", "write a .msh output as binary 4.1 (Gmsh reads it)"},
                  {"--threads", "N",
                   "at most N threads formatting the output (default 1; 0: all); the bytes "
                   "are the same for any N"},
                  {"--colour-by", "METRIC",
                   "fill an .svg's triangles by radius-ratio, min-angle, max-angle or aspect"},
                  projectionOption()},
      .details =
          "Reads .poly, .node, .ele (with its .node), .msh (2.2 or 4.1 ASCII), .fmproj and\n"
          ".geojson (Polygon and MultiPolygon, holes too, lon/lat projected to km about the\n"
          "centroid, or to UTM with --projection utm: outer loops marker 1, holes marker 2)\n"
          "and .svg (paths, polygons, polylines, rects, circles and ellipses as closed loops,\n"
          "transforms applied, curves flattened to a thousandth of the drawing, y upwards;\n"
          "loops inside an odd number of others are holes);\n"
          "writes .poly (the domain), .node/.ele (the mesh; with an .poly of its segments),\n"
          ".msh (the mesh, or the domain's segments), .vtu (the mesh, for ParaView), .svg (a\n"
          "figure) and .fmproj (everything).\n"
          "A mesh read from .ele or .msh brings its boundary as the domain. Exit status 1 when\n"
          "the input cannot be read or the output cannot hold it, 2 for a usage error.",
  };
  return {spec, runConvert};
}

}  // namespace fm::cli
