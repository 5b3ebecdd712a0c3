#include "core/partition/partition_options.h"

namespace fm {

std::string partitionOptionsProblem(const PartitionOptions& o) {
  if (!(o.leafTriangles >= 1) || !(o.leafTriangles < 1e12))
    return "leaf_triangles must be at least 1 (got " + std::to_string(o.leafTriangles) + ")";
  if (!(o.emptyZone >= 0) || !(o.emptyZone <= 100))
    return "empty_zone must be in [0, 100] local sizes (got " + std::to_string(o.emptyZone) + ")";
  return {};
}

}  // namespace fm
