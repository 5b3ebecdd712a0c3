#pragma once

#include <optional>

#include "core/domain/domain.h"
#include "core/mesh/tri_mesh.h"
#include "core/pipeline/mesh_options.h"

namespace fm {

// What a file holds: always a domain (possibly the boundary recovered from a mesh), optionally
// a mesh and meshing options.
struct Project {
  Domain domain;
  std::optional<TriMesh> mesh;
  MeshOptions options;
};

}  // namespace fm
