#pragma once

#include <span>
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace fm {

// The half-edges of a list of triangles, grouped by their undirected edge in linear time.
// Half-edge h = 3t + i is the edge of triangle t opposite its corner i, running from corner
// i + 1 to corner i + 2. The half-edges are bucketed by the edge's smaller vertex, and each
// bucket is ordered by the larger vertex, then by h. Read bucket after bucket, the edges come
// in undirectedEdgeKey order and each edge's half-edges by triangle: what sorting all
// half-edges by (key, triangle) gives, without the sort.
class HalfEdgeBuckets {
 public:
  // Triangles with a corner outside [0, numPoints), and those keep (one flag per triangle)
  // rejects, are left out.
  HalfEdgeBuckets(const std::vector<Triangle>& triangles, int numPoints,
                  const std::vector<bool>* keep = nullptr);

  int from(int h) const { return corner(h, 1); }
  int to(int h) const { return corner(h, 2); }
  int lower(int h) const { return std::min(from(h), to(h)); }
  int upper(int h) const { return std::max(from(h), to(h)); }

  // Calls f(std::span<const int>) with the half-edges of each undirected edge, edge by edge.
  template <class F>
  void forEachEdge(F&& f) const {
    for (size_t i = 0; i < order_.size();) {
      const int lo = lower(order_[i]), hi = upper(order_[i]);
      size_t j = i + 1;
      while (j < order_.size() && upper(order_[j]) == hi && lower(order_[j]) == lo) ++j;
      f(std::span<const int>(order_.data() + i, j - i));
      i = j;
    }
  }

  // The half-edges of the edge u-v, by triangle; empty when u-v is no edge.
  std::span<const int> edge(int u, int v) const;

 private:
  int corner(int h, int offset) const {
    return (*triangles_)[static_cast<size_t>(h / 3)][static_cast<size_t>((h % 3 + offset) % 3)];
  }

  const std::vector<Triangle>* triangles_;
  std::vector<int> start_;  // the bucket of vertex v is order_[start_[v], start_[v + 1])
  std::vector<int> order_;
};

}  // namespace fm
