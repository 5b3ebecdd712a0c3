#include "core/io/file_io.h"

#include "core/io/geojson_format.h"
#include "core/io/mesh_assembly.h"
#include "core/io/project_format.h"
#include "core/io/svg_format.h"
#include "core/io/text_io.h"
#include "core/io/triangle_format.h"
#include "core/io/vtu_format.h"

namespace fm {

namespace {

std::string listed(const std::vector<std::string>& extensions) {
  std::string out;
  for (const std::string& e : extensions) out += (out.empty() ? "" : ", ") + e;
  return out;
}

}  // namespace

const std::vector<std::string>& readableExtensions() {
  static const std::vector<std::string> kReadable = {".poly",   ".node",    ".ele", ".msh",
                                                     ".fmproj", ".geojson", ".svg"};
  return kReadable;
}

const std::vector<std::string>& writableExtensions() {
  static const std::vector<std::string> kWritable = {".poly", ".node", ".ele",   ".msh",
                                                     ".vtu",  ".svg",  ".fmproj"};
  return kWritable;
}

Project readFile(const std::string& path, const ReadOptions& options) {
  const std::string ext = extensionOf(path);
  Project project;
  if (ext == ".poly") {
    project.domain = readPoly(path);
  } else if (ext == ".node") {
    NodeList nodes = readNode(path);
    project.domain.vertices = std::move(nodes.vertices);
    project.domain.idBase = nodes.firstIndex;
  } else if (ext == ".ele") {
    TriangleMesh read = readTriangleMesh(path);
    project.domain = boundaryDomain(read.mesh);
    if (!read.holes.empty()) project.domain.holes = std::move(read.holes);
    project.domain.regions = std::move(read.regions);
    project.mesh = std::move(read.mesh);
  } else if (ext == ".msh") {
    MshContents read = readMsh(path);
    project.domain = std::move(read.domain);
    project.mesh = std::move(read.mesh);
  } else if (ext == ".fmproj") {
    project = readProject(path);
  } else if (ext == ".geojson") {
    project.domain = readGeoJson(path, options.geojson).domain;
  } else if (ext == ".svg") {
    project.domain = readSvg(path).domain;
  } else {
    throw FormatError(
        path, 0,
        "unknown file type '" + ext + "' (readable: " + listed(readableExtensions()) + ")");
  }
  return project;
}

void writeFile(const std::string& path, const Project& project, const WriteOptions& options) {
  const std::string ext = extensionOf(path);
  if (ext == ".poly") {
    writePoly(path, project.domain.empty() && project.mesh ? boundaryDomain(*project.mesh)
                                                           : project.domain);
  } else if (ext == ".node" && !project.mesh) {
    writeNode(path, project.domain);
  } else if (ext == ".node" || ext == ".ele") {
    if (!project.mesh) throw FormatError(path, 0, "there is no mesh to write");
    writeTriangleMesh(path, *project.mesh, project.domain.holes, project.domain.regions,
                      options.threads);
  } else if (ext == ".msh") {
    const MshWriteOptions msh{options.mshVersion, options.mshBinary, options.threads};
    if (project.mesh && project.mesh->numTriangles() > 0)
      writeMsh(path, *project.mesh, msh);
    else
      writeMsh(path, project.domain, msh);
  } else if (ext == ".svg") {
    writeSvg(path, &project.domain, project.mesh ? &*project.mesh : nullptr, options.svg);
  } else if (ext == ".vtu") {
    if (!project.mesh) throw FormatError(path, 0, "there is no mesh to write");
    writeVtu(path, *project.mesh, options.threads);
  } else if (ext == ".fmproj") {
    writeProject(path, project, options.threads);
  } else {
    throw FormatError(
        path, 0,
        "unknown file type '" + ext + "' (writable: " + listed(writableExtensions()) + ")");
  }
}

}  // namespace fm
