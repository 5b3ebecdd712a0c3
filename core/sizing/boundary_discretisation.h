#pragma once

#include "core/domain/domain.h"
#include "core/sizing/size_field.h"

namespace fm {

// A domain whose long segments are split to the size field, and how many were.
struct BoundaryDiscretisation {
  Domain domain;
  int splitSegments = 0;  // segments split into two or more pieces
  int addedVertices = 0;  // vertices appended after the domain's own
};

// Splits every segment longer than the local size into equal pieces, so the front starts from
// edges of about the size it fills the region with (a long edge between small triangles makes
// slivers). The local size of a segment is the smallest of the field at its two ends and its
// midpoint; a segment of length L at size s becomes the nearest whole number of pieces to L / s,
// so each piece is between 2/3 and 3/2 of s and a segment shorter than 1.5 s stays whole. The
// domain's vertices keep their ids, new ones are appended with their segment's marker, and the
// pieces keep the marker (splitSegments). Throws std::invalid_argument when the result would
// exceed kMaxResampledVertices.
BoundaryDiscretisation discretiseBoundary(const Domain& domain, const SizeField& size);

}  // namespace fm
