#pragma once

// The square-minus-circle boundary written for Gmsh, for the benchmarks that compare with it.
#include <fstream>
#include <string>

#include "core/domain/domain.h"

namespace fm::bench {

// The same boundary for Gmsh: one line per segment, each meshed as exactly one element.
inline void writeGeo(const std::string& path, const Domain& d, double h) {
  std::ofstream out(path);
  out.precision(17);
  for (size_t v = 0; v < d.vertices.size(); ++v)
    out << "Point(" << v + 1 << ") = {" << d.vertices[v].position.x() << ", "
        << d.vertices[v].position.y() << ", 0, " << h << "};\n";
  for (size_t s = 0; s < d.segments.size(); ++s)
    out << "Line(" << s + 1 << ") = {" << d.segments[s].a + 1 << ", " << d.segments[s].b + 1
        << "};\n";
  // Two loops: the outer square, then the circle (segments are in loop order).
  size_t outerCount = 0;
  while (outerCount < d.segments.size() && d.segments[outerCount].marker == 1) ++outerCount;
  auto loop = [&](int id, size_t first, size_t last) {
    out << "Curve Loop(" << id << ") = {";
    for (size_t s = first; s < last; ++s) out << (s > first ? ", " : "") << s + 1;
    out << "};\n";
  };
  loop(1, 0, outerCount);
  loop(2, outerCount, d.segments.size());
  out << "Plane Surface(1) = {1, 2};\n";
  out << "Transfinite Curve{1:" << d.segments.size() << "} = 2;\n";
  out << "Mesh.MeshSizeExtendFromBoundary = 1;\n";
}

}  // namespace fm::bench
