#pragma once

// 64-bit keys of edges by their vertex ids (non-negative ints), for sorting and hashing: the
// first vertex in the high half, the second in the low half.
#include <algorithm>
#include <cstdint>

namespace fm {

inline std::uint64_t directedEdgeKey(int from, int to) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(from)) << 32) |
         static_cast<std::uint32_t>(to);
}

// The same key for a→b and b→a.
inline std::uint64_t undirectedEdgeKey(int a, int b) {
  return directedEdgeKey(std::min(a, b), std::max(a, b));
}

}  // namespace fm
