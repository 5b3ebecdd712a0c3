#pragma once

#include <utility>

namespace fm {

// An oriented edge (from, to) between two vertex ids: a front edge, a boundary side.
using DirectedEdge = std::pair<int, int>;

}  // namespace fm
