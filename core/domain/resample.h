#pragma once

#include <vector>

#include "core/domain/domain.h"

namespace fm {

// Splits every segment into the fewest equal pieces no longer than spacing. Every vertex keeps
// its id and attributes; new vertices are appended, each with its segment's marker and a target
// size interpolated between the segment's ends (0 unless both ends have one). The pieces keep
// the segment's marker; holes and regions are kept. Segments with a bad index are copied as they
// are. Throws std::invalid_argument for a spacing that is not a positive number, or one so small
// that the result would exceed kMaxResampledVertices.
Domain resampleSegments(const Domain& domain, double spacing);

// Splits segment s into pieces[s] equal parts (1 keeps it whole), with resampleSegments' rules:
// every vertex keeps its id, new vertices are appended in segment order with the segment's marker
// and an interpolated target size, and the pieces keep the segment's marker. pieces must have one
// count of at least 1 per segment; segments with a bad index are copied as they are. Throws
// std::invalid_argument for a bad count, or when the result would exceed kMaxResampledVertices.
Domain splitSegments(const Domain& domain, const std::vector<long long>& pieces);

// A resampled polyline and where its pieces came from.
struct ResampledPolyline {
  std::vector<Vec2> points;
  std::vector<int> source;  // per point: the index of the input point it is, or -1 for a new one
  std::vector<int> edgeOf;  // per piece i (points i -> i + 1, wrapping when closed): the input
                            // edge (input points j -> j + 1) that holds its midpoint
};

// Resamples a polyline (closed: the last point joins the first) into pieces no longer than
// spacing, keeping its corners: the points where it turns by more than cornerAngleDegrees, and
// an open polyline's two ends. Between two kept points the new points are evenly spaced along the
// polyline. A closed polyline without corners keeps its first point. Repeated consecutive points
// are dropped. Throws std::invalid_argument like resampleSegments.
ResampledPolyline resamplePolyline(const std::vector<Vec2>& points, bool closed, double spacing,
                                   double cornerAngleDegrees);

// Resamples the chain (see extractChains) that holds the given segment with resamplePolyline; the
// chain's ends are always kept. Returns the new domain: the vertices the chain drops are removed
// (the others keep their order, so ids after them shift), new vertices and the chain's new
// segments are appended; each new piece and vertex takes the marker of the old segment it lies
// on. Throws std::invalid_argument for a bad segment id or spacing.
Domain resampleChain(const Domain& domain, int segment, double spacing, double cornerAngleDegrees);

// The most vertices a resampling may create, so a slip of the spacing cannot exhaust memory.
inline constexpr long long kMaxResampledVertices = 50'000'000;

}  // namespace fm
