#pragma once

#include <optional>
#include <stdexcept>
#include <string>

#include "core/domain/domain.h"
#include "core/io/gmsh_format.h"
#include "core/io/svg_export.h"
#include "core/mesh/tri_mesh.h"
#include "core/pipeline/mesh_options.h"

namespace fm {

// A file that cannot be read: what() is "FILE:LINE: PROBLEM" (LINE 0 when no line applies).
class FormatError : public std::runtime_error {
 public:
  FormatError(const std::string& file, int line, const std::string& problem);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string file_;
  int line_;
  std::string problem_;
};

// What a file holds: always a domain (possibly the boundary recovered from a mesh), optionally
// a mesh and meshing options.
struct Project {
  Domain domain;
  std::optional<TriMesh> mesh;
  MeshOptions options;
};

// Reads by extension: .poly, .node, .ele (with its .node), .msh (2.2 or 4.1 ASCII), .fmproj.
// Throws FormatError on anything it cannot read completely and consistently.
Project readFile(const std::string& path);

struct WriteOptions {
  MshVersion mshVersion = MshVersion::V41;
  SvgOptions svg;
};

// Writes by extension: .poly (domain), .node/.ele (mesh), .msh (mesh; the domain's segments when
// there is no mesh), .svg (figure), .fmproj (everything). Throws FormatError when it cannot.
void writeFile(const std::string& path, const Project& project, const WriteOptions& options = {});

}  // namespace fm
