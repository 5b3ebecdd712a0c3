#pragma once

#include <string>
#include <vector>

#include "core/domain/domain.h"
#include "core/domain/domain_issue.h"

namespace fm {

// One change repairDomain made, with where. Vertex and segment ids are the input's (new vertices
// are named by their point only).
struct RepairChange {
  enum class Kind {
    MergedVertices,  // coincident vertices made one
    RemovedSegment,  // a zero-length segment, or a repeat of another between the same ends
    SplitCrossing,   // two crossing segments split at their crossing, a vertex put there
    SplitAtVertex,   // a segment split at a vertex that lay inside it (a T-junction)
    MergedOverlap,   // two collinear overlapping segments made one run
    RemovedSpike,    // an out-and-back spike (a dead end the repair left) removed
    RemovedLobe,     // a sliver a loop made by crossing itself, turning the other way, removed
    ClosedGap,       // two loose ends closer than the tolerance joined by a segment
  };
  Kind kind = Kind::MergedVertices;
  Vec2 point{0, 0};
  std::vector<int> vertices;
  std::vector<int> segments;
  std::string detail;  // extra words, may be empty

  // "merged vertices 3 and 9 at (0.5, 0.25)"; ids shown plus idBase.
  std::string message(int idBase = 0) const;
};
const char* repairKindName(RepairChange::Kind kind);  // "merged_vertices", ...

struct RepairResult {
  Domain domain;
  std::vector<RepairChange> changes;   // in the order made
  std::vector<DomainIssue> remaining;  // validate(domain) afterwards: errors it could not fix
  bool changed() const { return !changes.empty(); }
};

// Fixes the defects of real outlines that validate refuses, so the domain can be meshed:
// - merges coincident vertices and removes zero-length and repeated segments;
// - splits crossing segments at their crossing, and segments at the vertices inside them;
// - merges overlapping collinear runs into one (the split pieces coincide and one is kept);
// - removes the out-and-back spikes those leave behind: dead ends that the input did not have;
// - removes a sliver lobe where a loop crosses itself once: the smaller cycle at the crossing,
//   turning against the rest and under a ten-thousandth of its area (a bowtie keeps both);
// - joins loose ends closer than tolerance (> 0) with a segment, closing gaps.
// Repeats until validate finds no error or nothing changes (a few rounds: a crossing point is
// rounded and may land on another vertex). Holes, regions, markers (pieces keep their segment's)
// and the other vertices' order are kept; vertices the repair left on no segment are dropped.
// A domain without errors is returned as it is, with no change.
RepairResult repairDomain(const Domain& domain, double tolerance = 0.0);

}  // namespace fm
