#pragma once

#include <optional>
#include <string>

#include "core/domain/domain.h"
#include "core/mesh/tri_mesh.h"

// Gmsh's .msh format, versions 2.2 and 4.1, ASCII; 4.1 binary too.
//
// Reading: points (element type 15), lines (1) and triangles (2) in the plane z = 0; any other
// element type, a binary 2.2 or partitioned file, or another version is a FormatError. A binary
// file's problems are located by byte offset (line 0) rather than by line. Sections other
// than $MeshFormat, $PhysicalNames, $Entities, $Nodes and $Elements are skipped, as Gmsh does.
// One element per line, as Gmsh writes them. An element's marker is its physical tag (2.2: the
// first element tag; 4.1: the first physical tag of its entity), 0 when it has none:
// - with triangles, the file is a mesh: triangle markers become the mesh's tags, lines its
//   segments (each must be a triangle edge), and the domain is the mesh's boundary plus those
//   lines, with a hole point in each inner boundary loop;
// - without triangles, the file is a domain: lines are segments, points mark their vertex (or add
//   an isolated one), and no holes are known.
// Nodes no element uses are dropped; a line listed twice (say, in two physical groups) is one
// segment carrying the first marker.
//
// Writing: segment markers and triangle tags become physical tags, 0 meaning "no physical group"
// (negative values cannot be written). Each distinct value gets its own elementary entity (a curve
// per segment marker, a surface per triangle tag; in 4.1 with its physical group in $Entities).
// A domain also gets a point element for each vertex with a marker or on no segment. Gmsh loads
// these files as they are (`gmsh file.msh`); note that Gmsh, when it saves a model in which some
// elements have a physical group and others have none, keeps only the former unless told
// `-save_all`.
namespace fm {

enum class MshVersion { V22, V41 };

struct MshContents {
  MshVersion version = MshVersion::V41;
  Domain domain;
  std::optional<TriMesh> mesh;
};

MshContents readMsh(const std::string& path);

struct MshWriteOptions {
  MshVersion version = MshVersion::V41;
  bool binary = false;  // 4.1 only: little-endian, with a data size of 8
  int threads = 1;      // threads formatting the file (0: all); the bytes are the same for any
};

void writeMsh(const std::string& path, const TriMesh& mesh, const MshWriteOptions& options);
void writeMsh(const std::string& path, const Domain& domain, const MshWriteOptions& options);
void writeMsh(const std::string& path, const TriMesh& mesh, MshVersion version = MshVersion::V41);
void writeMsh(const std::string& path, const Domain& domain, MshVersion version = MshVersion::V41);

}  // namespace fm
