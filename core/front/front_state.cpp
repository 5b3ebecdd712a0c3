#include "core/front/front_state.h"

#include <algorithm>

namespace fm {

Domain frontStateDomain(const TriMesh& mesh, const Front& front,
                        const std::vector<int>& freeVertices, const SizeField* size) {
  Domain domain;
  std::vector<int> id(static_cast<size_t>(mesh.numPoints()), -1);
  auto vertex = [&](int v) {
    int& mapped = id[static_cast<size_t>(v)];
    if (mapped < 0) {
      const Vec2& p = mesh.point(v);
      mapped = domain.addVertex(p, size ? size->size(p) : 0.0);
    }
    return mapped;
  };
  for (int e = 0; e < front.idLimit(); ++e) {
    const Front::Edge& edge = front.edge(e);
    if (!edge.alive) continue;
    const int a = vertex(edge.a);
    const int b = vertex(edge.b);
    domain.addSegment(a, b, edge.constrained ? 1 : 0);
  }
  for (int v : freeVertices)
    if (v >= 0 && v < mesh.numPoints()) vertex(v);
  return domain;
}

FrontStart frontStartFromDomain(const Domain& domain) {
  FrontStart start;
  for (const DomainVertex& v : domain.vertices) start.points.push_back(v.position);
  std::vector<bool> connected(domain.vertices.size(), false);
  double length = 0.0;
  for (const Segment& s : domain.segments) {
    start.edges.push_back({{s.a, s.b}, 0});
    if (s.marker != 0) start.segments.push_back(s);
    const int n = static_cast<int>(domain.vertices.size());
    if (s.a < 0 || s.b < 0 || s.a >= n || s.b >= n) continue;
    connected[static_cast<size_t>(s.a)] = connected[static_cast<size_t>(s.b)] = true;
    length += (domain.point(s.b) - domain.point(s.a)).norm();
  }
  for (size_t v = 0; v < connected.size(); ++v)
    if (!connected[v]) start.freeVertices.push_back(static_cast<int>(v));
  std::vector<double> sizes;
  for (const DomainVertex& v : domain.vertices)
    if (v.targetSize > 0) sizes.push_back(v.targetSize);
  if (!sizes.empty()) {
    std::nth_element(sizes.begin(), sizes.begin() + static_cast<long>(sizes.size() / 2),
                     sizes.end());
    start.size = sizes[sizes.size() / 2];
  } else if (!domain.segments.empty()) {
    start.size = length / static_cast<double>(domain.segments.size());
  }
  if (!(start.size > 0)) start.size = 1.0;
  return start;
}

}  // namespace fm
