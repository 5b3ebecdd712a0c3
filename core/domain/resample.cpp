#include "core/domain/resample.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/domain/loops.h"

namespace fm {

namespace {

void requireSpacing(double spacing) {
  if (!(spacing > 0) || !std::isfinite(spacing))
    throw std::invalid_argument("the spacing must be a positive number, not " +
                                std::to_string(spacing));
}

// The fewest equal pieces no longer than spacing. The small slack keeps a length that is an
// exact multiple of the spacing from gaining a piece through rounding.
long long piecesFor(double length, double spacing) {
  return std::max(1LL, static_cast<long long>(std::ceil(length / spacing - 1e-9)));
}

bool usableSegment(const Domain& domain, const Segment& s) {
  const int n = static_cast<int>(domain.vertices.size());
  return s.a >= 0 && s.b >= 0 && s.a < n && s.b < n;
}

void requireCount(long long vertices) {
  if (vertices > kMaxResampledVertices)
    throw std::invalid_argument("the spacing is too small: resampling would create " +
                                std::to_string(vertices) + " vertices");
}

ResampledPolyline resampleKept(const std::vector<Vec2>& input, bool closed, double spacing,
                               double cornerAngleDegrees, bool keepFirst) {
  requireSpacing(spacing);
  ResampledPolyline out;
  // Distinct consecutive points (original indices); a closed polyline also drops a tail that
  // repeats its first point.
  std::vector<int> kept;
  for (int i = 0; i < static_cast<int>(input.size()); ++i)
    if (kept.empty() || input[static_cast<size_t>(i)] != input[static_cast<size_t>(kept.back())])
      kept.push_back(i);
  int tail = static_cast<int>(input.size());  // the first index of the repeated tail
  if (closed)
    while (kept.size() > 1 && input[static_cast<size_t>(kept.back())] == input[0]) {
      tail = kept.back();
      kept.pop_back();
    }
  const int m = static_cast<int>(kept.size());
  if (m == 0) return out;
  if (m == 1) {
    out.points = {input[static_cast<size_t>(kept[0])]};
    out.source = {kept[0]};
    return out;
  }
  auto at = [&](int j) -> const Vec2& {
    return input[static_cast<size_t>(kept[static_cast<size_t>(((j % m) + m) % m)])];
  };
  // The input edge that runs from distinct point j to the next one.
  auto inputEdge = [&](int j) {
    if (j + 1 < m) return kept[static_cast<size_t>(j) + 1] - 1;
    return closed ? tail - 1 : kept[static_cast<size_t>(j)];
  };
  const int numEdges = closed ? m : m - 1;

  std::vector<bool> anchor(static_cast<size_t>(m), false);
  const double cornerCos = std::cos(cornerAngleDegrees * M_PI / 180.0);
  for (int j = 0; j < m; ++j) {
    if (!closed && (j == 0 || j == m - 1)) {
      anchor[static_cast<size_t>(j)] = true;
      continue;
    }
    const Vec2 in = (at(j) - at(j - 1)).normalized(), outDir = (at(j + 1) - at(j)).normalized();
    if (in.dot(outDir) < cornerCos) anchor[static_cast<size_t>(j)] = true;
  }
  if (keepFirst) anchor[0] = true;
  int firstAnchor =
      static_cast<int>(std::find(anchor.begin(), anchor.end(), true) - anchor.begin());
  if (firstAnchor == m) {
    firstAnchor = 0;
    anchor[0] = true;
  }

  // Count first, so a tiny spacing fails before it allocates.
  long long total = 0;
  for (int j = 0; j < numEdges; ++j) total += piecesFor((at(j + 1) - at(j)).norm(), spacing);
  requireCount(total + 1);

  // Walk from anchor to anchor; spread each stretch's points evenly along its length.
  const int start = closed ? firstAnchor : 0;
  int j = start;
  out.points.push_back(at(j));
  out.source.push_back(kept[static_cast<size_t>(j % m)]);
  int walked = 0;
  while (walked < numEdges) {
    // The stretch: edges j .. k - 1 up to the next anchor k.
    int k = j + 1;
    while (!anchor[static_cast<size_t>(k % m)] && k - start < numEdges) ++k;
    std::vector<double> lengths;
    double length = 0;
    for (int e = j; e < k; ++e) {
      lengths.push_back((at(e + 1) - at(e)).norm());
      length += lengths.back();
    }
    const long long pieces = piecesFor(length, spacing);
    const double step = length / static_cast<double>(pieces);
    int e = j;
    double before = 0;  // stretch length up to the start of edge e
    auto edgeAt = [&](double s) {
      while (e + 1 < k && before + lengths[static_cast<size_t>(e - j)] < s) {
        before += lengths[static_cast<size_t>(e - j)];
        ++e;
      }
      return e;
    };
    for (long long p = 1; p <= pieces; ++p) {
      const double mid = (static_cast<double>(p) - 0.5) * step;
      out.edgeOf.push_back(inputEdge(edgeAt(mid) % m));
      if (p == pieces) break;
      const double s = static_cast<double>(p) * step;
      const int edge = edgeAt(s);
      const double t = std::clamp((s - before) / lengths[static_cast<size_t>(edge - j)], 0.0, 1.0);
      out.points.push_back(at(edge) + t * (at(edge + 1) - at(edge)));
      out.source.push_back(-1);
    }
    walked += k - j;
    j = k;
    if (walked < numEdges || !closed) {
      out.points.push_back(at(j));
      out.source.push_back(kept[static_cast<size_t>(j % m)]);
    }
  }
  return out;
}

}  // namespace

Domain resampleSegments(const Domain& domain, double spacing) {
  requireSpacing(spacing);
  std::vector<long long> pieces;
  pieces.reserve(domain.segments.size());
  for (const Segment& s : domain.segments)
    pieces.push_back(usableSegment(domain, s)
                         ? piecesFor((domain.point(s.b) - domain.point(s.a)).norm(), spacing)
                         : 1);
  return splitSegments(domain, pieces);
}

Domain splitSegments(const Domain& domain, const std::vector<long long>& pieces) {
  if (pieces.size() != domain.segments.size())
    throw std::invalid_argument("a piece count is needed for each of the " +
                                std::to_string(domain.segments.size()) + " segments");
  long long total = static_cast<long long>(domain.vertices.size());
  for (size_t s = 0; s < pieces.size(); ++s) {
    if (pieces[s] < 1)
      throw std::invalid_argument("segment " + std::to_string(s) + " cannot be split into " +
                                  std::to_string(pieces[s]) + " pieces");
    if (usableSegment(domain, domain.segments[s])) total += pieces[s] - 1;
  }
  requireCount(total);

  Domain out = domain;
  out.segments.clear();
  for (size_t i = 0; i < domain.segments.size(); ++i) {
    const Segment& s = domain.segments[i];
    if (!usableSegment(domain, s) || pieces[i] == 1) {
      out.segments.push_back(s);
      continue;
    }
    const DomainVertex &a = domain.vertices[static_cast<size_t>(s.a)],
                       &b = domain.vertices[static_cast<size_t>(s.b)];
    int previous = s.a;
    for (long long k = 1; k < pieces[i]; ++k) {
      const double t = static_cast<double>(k) / static_cast<double>(pieces[i]);
      const double size =
          a.targetSize > 0 && b.targetSize > 0 ? (1 - t) * a.targetSize + t * b.targetSize : 0.0;
      const int v = out.addVertex(a.position + t * (b.position - a.position), size, s.marker);
      out.addSegment(previous, v, s.marker);
      previous = v;
    }
    out.addSegment(previous, s.b, s.marker);
  }
  return out;
}

ResampledPolyline resamplePolyline(const std::vector<Vec2>& points, bool closed, double spacing,
                                   double cornerAngleDegrees) {
  return resampleKept(points, closed, spacing, cornerAngleDegrees, false);
}

Domain resampleChain(const Domain& domain, int segment, double spacing, double cornerAngleDegrees) {
  requireSpacing(spacing);
  if (segment < 0 || segment >= static_cast<int>(domain.segments.size()))
    throw std::invalid_argument("there is no segment " + std::to_string(segment));
  const std::vector<SegmentChain> chains = extractChains(domain);
  const SegmentChain* chain = nullptr;
  for (const SegmentChain& c : chains)
    if (std::find(c.segments.begin(), c.segments.end(), segment) != c.segments.end()) chain = &c;
  if (!chain)
    throw std::invalid_argument("segment " + std::to_string(segment) +
                                " has a bad vertex index or equal ends");
  std::vector<Vec2> points;
  for (int v : chain->vertices) points.push_back(domain.point(v));
  for (size_t i = 0; i + 1 < points.size() || (chain->closed && i < points.size()); ++i)
    if (points[i] == points[(i + 1) % points.size()])
      throw std::invalid_argument("segment " + std::to_string(chain->segments[i]) +
                                  " has zero length");
  // A loop that hangs from a branch vertex keeps that vertex: other segments meet there.
  int degreeOfFirst = 0;
  for (const Segment& s : domain.segments)
    degreeOfFirst += (s.a == chain->vertices[0]) + (s.b == chain->vertices[0]);
  const ResampledPolyline line =
      resampleKept(points, chain->closed, spacing, cornerAngleDegrees, degreeOfFirst != 2);

  std::vector<bool> onChain(domain.vertices.size(), false), keep(domain.vertices.size(), false);
  for (int v : chain->vertices) onChain[static_cast<size_t>(v)] = true;
  for (int src : line.source)
    if (src >= 0) keep[static_cast<size_t>(chain->vertices[static_cast<size_t>(src)])] = true;
  std::vector<bool> chainSegment(domain.segments.size(), false);
  for (int s : chain->segments) chainSegment[static_cast<size_t>(s)] = true;

  Domain out;
  out.holes = domain.holes;
  out.regions = domain.regions;
  out.idBase = domain.idBase;
  std::vector<int> newId(domain.vertices.size(), -1);
  for (size_t v = 0; v < domain.vertices.size(); ++v) {
    if (onChain[v] && !keep[v]) continue;
    newId[v] = static_cast<int>(out.vertices.size());
    out.vertices.push_back(domain.vertices[v]);
  }
  for (size_t s = 0; s < domain.segments.size(); ++s) {
    if (chainSegment[s]) continue;
    Segment seg = domain.segments[s];
    if (seg.a >= 0 && seg.a < static_cast<int>(newId.size()))
      seg.a = newId[static_cast<size_t>(seg.a)];
    if (seg.b >= 0 && seg.b < static_cast<int>(newId.size()))
      seg.b = newId[static_cast<size_t>(seg.b)];
    out.segments.push_back(seg);
  }
  std::vector<int> ids;
  const int numPieces = static_cast<int>(line.edgeOf.size());
  auto markerOfPiece = [&](int i) {
    return domain
        .segments[static_cast<size_t>(
            chain->segments[static_cast<size_t>(line.edgeOf[static_cast<size_t>(i)])])]
        .marker;
  };
  for (size_t i = 0; i < line.points.size(); ++i) {
    const int src = line.source[i];
    if (src >= 0) {
      ids.push_back(newId[static_cast<size_t>(chain->vertices[static_cast<size_t>(src)])]);
    } else {
      const int piece = static_cast<int>(i) - 1;  // the new point ends piece i - 1
      ids.push_back(out.addVertex(line.points[i], 0.0, markerOfPiece(std::max(0, piece))));
    }
  }
  for (int i = 0; i < numPieces; ++i)
    out.addSegment(ids[static_cast<size_t>(i)], ids[static_cast<size_t>((i + 1) % ids.size())],
                   markerOfPiece(i));
  return out;
}

}  // namespace fm
