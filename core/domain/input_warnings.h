#pragma once

#include <vector>

#include "core/domain/domain.h"
#include "core/domain/domain_issue.h"
#include "core/domain/domain_topology.h"

namespace fm {

// The thresholds of the warnings about input that bounds the mesh's quality.
struct InputWarningLimits {
  double minAngleDegrees = 5.0;  // a corner of the meshed region sharper than this
  double nearFraction = 0.1;     // a vertex nearer a segment than this much of its spacing
  double lengthJump = 100.0;     // one segment this many times longer than one it meets
};

// Warnings (never errors) about a valid domain whose shape forces bad triangles, each located:
// - SmallAngle: two segments meet at a vertex at an angle below minAngleDegrees, with the meshed
//   region in the wedge between them (no triangle there can have a larger angle);
// - VertexNearSegment: a vertex lies closer than nearFraction of its spacing (the mean length
//   of its segments) to a segment that does not end at it or at a vertex it joins (the
//   triangles between them are flat); one warning per vertex, for the nearest such segment;
// - SegmentLengthJump: at a vertex, its longest segment is at least lengthJump times its
//   shortest (the size must jump there).
// Expects a domain that validate() accepts and its topology; O(n) cells of a grid plus the
// segments near each vertex.
std::vector<DomainIssue> inputWarnings(const Domain& domain, const DomainTopology& topology,
                                       const InputWarningLimits& limits = {});

}  // namespace fm
