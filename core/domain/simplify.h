#pragma once

#include <vector>

#include "core/domain/domain.h"

namespace fm {

struct SimplifyOptions {
  // The largest distance a removed vertex may lie from the segment that replaces it (> 0).
  double tolerance = 0.0;
  // A vertex whose corner (the smaller angle between its two segments) is below this many
  // degrees is kept, however close it lies to its neighbours' chord. 0 keeps no corner for
  // its angle.
  double keepAngle = 0.0;
  // The chains to simplify, as numbered by extractChains (its order); empty: every chain.
  std::vector<int> chains;
};

struct SimplifyResult {
  Domain domain;
  int removedVertices = 0;
  int simplifiedChains = 0;  // chains that lost at least one vertex
  // Vertices put back because a shortcut would have crossed, touched or swept over something.
  int restoredForCrossings = 0;
};

// Douglas-Peucker on each chain of segments (closed loops and open chains): a vertex goes when it
// lies within the tolerance of the chord that replaces its stretch. Chain ends and branch points
// stay, and so do vertices where the segment marker changes, vertices with a target size, and
// corners sharper than keepAngle. A simplification keeps the topology: where a new segment would
// cross or touch another, or its shortcut would sweep over a kept vertex, a hole or a region
// point, the farthest vertex of its stretch comes back, until nothing does. Closed loops keep at
// least three vertices. Holes, regions, isolated vertices and the kept vertices' order are
// unchanged (ids shift down over the removed ones). Expects a domain that validate() accepts.
SimplifyResult simplifyDomain(const Domain& domain, const SimplifyOptions& options);

}  // namespace fm
