#pragma once

#include <string>

namespace fm {

// Divide and conquer's knobs (seed 000 slides 21-35).
struct PartitionOptions {
  // A box is cut again while it should hold more than this many triangles (its area inside the
  // domain over sqrt(3)/4 h^2). Bigger leaves: fewer merge zones and less parallelism.
  double leafTriangles = 20000;
  // The empty zone beside each cut, in local sizes: leaves stop this far from the cut, and the
  // merge meshes the strip between them. Wider: better merge-zone triangles, more merge work.
  double emptyZone = 1.0;
};

// Empty when the options make sense; otherwise what is wrong with them, naming the field.
std::string partitionOptionsProblem(const PartitionOptions& options);

}  // namespace fm
