#include "core/improve/vertex_stars.h"

#include "core/mesh/huge_pages.h"

namespace fm {

VertexStars::VertexStars(const TriMesh& mesh) {
  const size_t n = static_cast<size_t>(mesh.numPoints());
  assignWithHugePages(offsets_, n + 1, 0);
  for (const Triangle& t : mesh.triangles)
    for (int v : t) ++offsets_[static_cast<size_t>(v) + 1];
  for (size_t v = 0; v < n; ++v) offsets_[v + 1] += offsets_[v];
  assignWithHugePages(corners_, static_cast<size_t>(offsets_[n]), Corner{});
  std::vector<int> fill(offsets_.begin(), offsets_.end() - 1);
  for (const Triangle& t : mesh.triangles)
    for (int k = 0; k < 3; ++k)
      corners_[static_cast<size_t>(fill[static_cast<size_t>(t[k])]++)] = {t[(k + 1) % 3],
                                                                          t[(k + 2) % 3]};
}

}  // namespace fm
