#pragma once

#include <string>

#include "core/mesh/tri_mesh.h"

namespace fm {

// Writes the mesh as a VTK XML unstructured grid (.vtu, version 1.0, raw appended little-endian
// data with 64-bit headers) that ParaView and VTK's XML reader open: the triangles with their
// radius ratio, minimum angle and tag as cell data. Throws FormatError when it has no mesh or
// cannot write. threads: formatting (0: all); the file is the same for any count.
void writeVtu(const std::string& path, const TriMesh& mesh, int threads = 1);

// The file's bytes, for writers that place them themselves.
std::string vtuDocument(const TriMesh& mesh);

}  // namespace fm
