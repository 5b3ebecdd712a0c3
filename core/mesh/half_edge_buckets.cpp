#include "core/mesh/half_edge_buckets.h"

#include <algorithm>

namespace fm {

HalfEdgeBuckets::HalfEdgeBuckets(const std::vector<Triangle>& triangles, int numPoints,
                                 const std::vector<bool>* keep)
    : triangles_(&triangles), start_(static_cast<size_t>(std::max(numPoints, 0)) + 2, 0) {
  const size_t n = triangles.size();
  auto kept = [&](size_t t) {
    if (keep && !(*keep)[t]) return false;
    for (int v : triangles[t])
      if (v < 0 || v >= numPoints) return false;
    return true;
  };
  // Counting sort by the smaller vertex: count into start_[v + 2], sum, then fill through
  // start_[v + 1], which ends at the bucket's end.
  for (size_t t = 0; t < n; ++t) {
    if (!kept(t)) continue;
    for (int i = 0; i < 3; ++i)
      ++start_[static_cast<size_t>(lower(3 * static_cast<int>(t) + i)) + 2];
  }
  for (size_t v = 2; v < start_.size(); ++v) start_[v] += start_[v - 1];
  order_.resize(static_cast<size_t>(start_.back()));
  for (size_t t = 0; t < n; ++t) {
    if (!kept(t)) continue;
    for (int i = 0; i < 3; ++i) {
      const int h = 3 * static_cast<int>(t) + i;
      order_[static_cast<size_t>(start_[static_cast<size_t>(lower(h)) + 1]++)] = h;
    }
  }
  start_.pop_back();

  // Within a bucket, by the larger vertex; the fill left equal ones in h order already, and
  // the buckets are short (about three half-edges), except around a vertex of high valence.
  auto before = [&](int g, int h) {
    const int ug = upper(g), uh = upper(h);
    return ug < uh || (ug == uh && g < h);
  };
  for (size_t v = 0; v + 1 < start_.size(); ++v) {
    const auto first = order_.begin() + start_[v], last = order_.begin() + start_[v + 1];
    if (last - first > 16) {
      std::sort(first, last, before);
      continue;
    }
    for (auto i = first + (first != last); i < last; ++i)
      for (auto j = i; j != first && before(*j, *(j - 1)); --j) std::iter_swap(j, j - 1);
  }
}

std::span<const int> HalfEdgeBuckets::edge(int u, int v) const {
  const int lo = std::min(u, v), hi = std::max(u, v);
  if (lo < 0 || hi + 1 >= static_cast<int>(start_.size()) || lo == hi) return {};
  const int* first = order_.data() + start_[static_cast<size_t>(lo)];
  const int* last = order_.data() + start_[static_cast<size_t>(lo) + 1];
  const int* begin = std::partition_point(first, last, [&](int h) { return upper(h) < hi; });
  const int* end = std::partition_point(begin, last, [&](int h) { return upper(h) == hi; });
  return {begin, static_cast<size_t>(end - begin)};
}

}  // namespace fm
