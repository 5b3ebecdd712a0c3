#include "core/sizing/domain_size_field.h"

#include <cmath>
#include <vector>

#include "core/sizing/background_size_field.h"

namespace fm {

std::shared_ptr<const SizeField> makeSizeField(const Domain& domain, const DomainTopology& topology,
                                               const SizeOptions& options) {
  const size_t n = domain.vertices.size();
  std::vector<double> lengthSum(n, 0.0);
  std::vector<int> count(n, 0);
  std::vector<bool> counted(domain.segments.size(), false);
  for (const DomainTopology::BoundaryEdge& be : topology.boundaryEdges) {
    if (be.segment < 0 || counted[static_cast<size_t>(be.segment)]) continue;
    counted[static_cast<size_t>(be.segment)] = true;
    const Segment& s = domain.segments[static_cast<size_t>(be.segment)];
    const double length = (domain.point(s.b) - domain.point(s.a)).norm();
    for (int v : {s.a, s.b}) {
      lengthSum[static_cast<size_t>(v)] += length;
      ++count[static_cast<size_t>(v)];
    }
  }

  std::vector<SizeSample> samples;
  bool anyTarget = false;
  for (size_t v = 0; v < n; ++v) {
    const DomainVertex& vertex = domain.vertices[v];
    if (vertex.targetSize > 0) {
      anyTarget = true;
      continue;  // added below, for boundary and isolated vertices alike
    }
    if (count[v] == 0) continue;
    samples.push_back({vertex.position, options.automatic ? lengthSum[v] / count[v] : options.h});
  }
  std::vector<bool> inRegion(n, false);
  for (size_t v = 0; v < n; ++v) inRegion[v] = count[v] > 0;
  for (int v : topology.isolatedVertices) inRegion[static_cast<size_t>(v)] = true;
  for (size_t v = 0; v < n; ++v)
    if (domain.vertices[v].targetSize > 0 && inRegion[v])
      samples.push_back({domain.vertices[v].position, domain.vertices[v].targetSize});

  // A field that is constant on the boundary (up to the rounding of its coordinates) is constant
  // inside: no background needed.
  bool constant = options.sources.empty() && !samples.empty();
  for (const SizeSample& s : samples)
    constant = constant && std::abs(s.size - samples.front().size) <= 1e-9 * samples.front().size;
  if (constant) return std::make_shared<UniformSizeField>(samples.front().size);
  if (!options.automatic && !anyTarget && options.sources.empty())
    return std::make_shared<UniformSizeField>(options.h);
  return std::make_shared<BackgroundSizeField>(domain.bounds(), samples, options.sources);
}

}  // namespace fm
