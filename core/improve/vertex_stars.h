#pragma once

#include <span>
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace fm {

// The triangles around each vertex, as their two other corners in counter-clockwise order, in
// one compact array. Smoothing keeps the connectivity, so a run builds this once and each step
// reads only the moving vertex's contiguous slice (no walk through the neighbour table).
class VertexStars {
 public:
  struct Corner {
    int next;  // triangle (v, next, prev) is counter-clockwise
    int prev;
  };

  explicit VertexStars(const TriMesh& mesh);

  std::span<const Corner> star(int v) const {
    const size_t begin = static_cast<size_t>(offsets_[static_cast<size_t>(v)]);
    const size_t end = static_cast<size_t>(offsets_[static_cast<size_t>(v) + 1]);
    return {corners_.data() + begin, end - begin};
  }
  int numVertices() const { return static_cast<int>(offsets_.size()) - 1; }

 private:
  std::vector<int> offsets_;  // numVertices + 1
  std::vector<Corner> corners_;
};

}  // namespace fm
