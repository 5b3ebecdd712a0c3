#pragma once

#include <string>

#include "core/mesh/tri_mesh.h"

namespace fm::ui {

// Writes the mesh as a VTK XML unstructured grid (.vtu) that ParaView opens: the triangles with
// their radius ratio, minimum angle and tag as cell data. Returns false (with `error` set) when
// VTK cannot write the file.
bool writeVtu(const TriMesh& mesh, const std::string& path, std::string* error = nullptr);

}  // namespace fm::ui
