#include "core/mesh/half_edges.h"

#include <algorithm>
#include <limits>

#include "core/mesh/edge_key.h"

namespace fm {

std::vector<HalfEdge> sortedHalfEdges(const std::vector<Triangle>& triangles) {
  auto before = [](const HalfEdge& x, const HalfEdge& y) {
    return x.key < y.key || (x.key == y.key && (x.triangle < y.triangle ||
                                                (x.triangle == y.triangle && x.edge < y.edge)));
  };
  const size_t n = triangles.size();
  int lowest = std::numeric_limits<int>::max(), highest = -1;
  for (const Triangle& tri : triangles)
    for (int v : tri) {
      lowest = std::min(lowest, v);
      highest = std::max(highest, v);
    }
  std::vector<HalfEdge> sorted(3 * n);
  // Ids outside a range a mesh of these triangles could use: a plain sort.
  if (n == 0 || lowest < 0 || static_cast<size_t>(highest) > 3 * n + 1024) {
    size_t k = 0;
    for (size_t t = 0; t < n; ++t)
      for (int i = 0; i < 3; ++i) {
        const Triangle& tri = triangles[t];
        sorted[k++] = {undirectedEdgeKey(tri[(i + 1) % 3], tri[(i + 2) % 3]), static_cast<int>(t),
                       i};
      }
    std::sort(sorted.begin(), sorted.end(), before);
    return sorted;
  }
  // Counting sort by the lower vertex (stable: by triangle and edge within a bucket), then each
  // bucket by the upper vertex.
  std::vector<int> start(static_cast<size_t>(highest) + 2, 0);
  for (const Triangle& tri : triangles)
    for (int i = 0; i < 3; ++i)
      ++start[static_cast<size_t>(std::min(tri[(i + 1) % 3], tri[(i + 2) % 3])) + 1];
  for (size_t v = 1; v < start.size(); ++v) start[v] += start[v - 1];
  std::vector<int> next(start.begin(), start.end() - 1);
  for (size_t t = 0; t < n; ++t) {
    const Triangle& tri = triangles[t];
    for (int i = 0; i < 3; ++i) {
      const int a = tri[(i + 1) % 3], b = tri[(i + 2) % 3];
      sorted[static_cast<size_t>(next[static_cast<size_t>(std::min(a, b))]++)] = {
          undirectedEdgeKey(a, b), static_cast<int>(t), i};
    }
  }
  for (size_t v = 0; v + 1 < start.size(); ++v)
    if (start[v + 1] - start[v] > 1)
      std::sort(sorted.begin() + start[v], sorted.begin() + start[v + 1], before);
  return sorted;
}

}  // namespace fm
