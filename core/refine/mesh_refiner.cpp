#include "core/refine/mesh_refiner.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/mesh/edge_key.h"

namespace fm {

std::string_view refineMethodName(RefineMethod m) {
  return m == RefineMethod::Rivara ? "rivara" : "red-green";
}

std::optional<RefineMethod> parseRefineMethod(std::string_view name) {
  for (RefineMethod m : {RefineMethod::Rivara, RefineMethod::RedGreen})
    if (refineMethodName(m) == name) return m;
  return std::nullopt;
}

MeshRefiner::MeshRefiner(TriMesh mesh) : mesh_(std::move(mesh)), baseSegments_(mesh_.segments) {
  mesh_.tags.resize(mesh_.triangles.size(), 0);  // a mesh read without tags
}

TriMesh MeshRefiner::takeMesh() {
  return std::exchange(mesh_, {});
}

std::array<int, 3> MeshRefiner::sortedKey(const Triangle& t) {
  std::array<int, 3> key = t;
  std::sort(key.begin(), key.end());
  return key;
}

int MeshRefiner::existingMidpoint(int a, int b) const {
  const auto it = midpoints_.find(undirectedEdgeKey(a, b));
  return it == midpoints_.end() ? -1 : it->second;
}

int MeshRefiner::midpoint(int a, int b) {
  const auto [it, added] = midpoints_.try_emplace(undirectedEdgeKey(a, b), -1);
  if (added) it->second = mesh_.addPoint(0.5 * (mesh_.point(a) + mesh_.point(b)));
  return it->second;
}

// The longest edge; ties go to the edge with the smaller key, so that both triangles of an edge
// agree.
int MeshRefiner::longestEdge(const Triangle& t) const {
  int best = 0;
  double bestLength = -1.0;
  std::uint64_t bestKey = 0;
  for (int i = 0; i < 3; ++i) {
    const int a = t[(i + 1) % 3], b = t[(i + 2) % 3];
    const double length = (mesh_.point(a) - mesh_.point(b)).squaredNorm();
    const std::uint64_t key = undirectedEdgeKey(a, b);
    if (length > bestLength || (length == bestLength && key < bestKey)) {
      best = i;
      bestLength = length;
      bestKey = key;
    }
  }
  return best;
}

int MeshRefiner::splitEdges(const Triangle& t) const {
  int count = 0;
  for (int i = 0; i < 3; ++i)
    if (existingMidpoint(t[(i + 1) % 3], t[(i + 2) % 3]) >= 0) ++count;
  return count;
}

RefineReport MeshRefiner::refine(const std::vector<char>& marked, RefineMethod method) {
  if (marked.size() != mesh_.triangles.size())
    throw std::invalid_argument("the marks name " + std::to_string(marked.size()) +
                                " triangles, the mesh has " +
                                std::to_string(mesh_.triangles.size()));
  RefineReport report;
  report.trianglesBefore = mesh_.numTriangles();
  const int pointsBefore = mesh_.numPoints();
  std::vector<char> marks = marked;
  for (char m : marks) report.marked += m ? 1 : 0;
  if (method == RefineMethod::Rivara)
    rivara(marks, report);
  else
    redGreen(marks, report);
  finish();
  report.addedVertices = mesh_.numPoints() - pointsBefore;
  report.trianglesAfter = mesh_.numTriangles();
  return report;
}

// t = (a, b, c) with its longest edge b-c: (a, b, m) and (a, m, c).
void MeshRefiner::bisect(size_t t, std::vector<Triangle>& out, std::vector<int>& outTags) {
  const Triangle c = mesh_.triangles[t];
  const int tag = mesh_.tags[t];
  const int i = longestEdge(c);
  const int a = c[static_cast<size_t>(i)], b = c[static_cast<size_t>((i + 1) % 3)],
            d = c[static_cast<size_t>((i + 2) % 3)];
  const int m = midpoint(b, d);
  out.push_back({a, b, m});
  out.push_back({a, m, d});
  outTags.push_back(tag);
  outTags.push_back(tag);
  // A green half bisected: its pair cannot be glued any more.
  if (const auto it = green_.find(sortedKey(c)); it != green_.end()) {
    const Green g = it->second;
    const int pa = g.parent[0], pb = g.parent[1], pc = g.parent[2];
    green_.erase(sortedKey({pc, pa, g.midpoint}));
    green_.erase(sortedKey({pc, g.midpoint, pb}));
  }
}

void MeshRefiner::rivara(std::vector<char>& marked, RefineReport& report) {
  // The marked triangles first, then whatever is left with a midpoint on an edge, sweep after
  // sweep until none is.
  bool first = true;
  for (;;) {
    std::vector<Triangle> next;
    std::vector<int> nextTags;
    next.reserve(mesh_.triangles.size() + 16);
    bool changed = false;
    for (size_t t = 0; t < mesh_.triangles.size(); ++t) {
      const bool split = first ? marked[t] != 0 : splitEdges(mesh_.triangles[t]) > 0;
      if (split) {
        bisect(t, next, nextTags);
        ++report.split;
        changed = true;
      } else {
        next.push_back(mesh_.triangles[t]);
        nextTags.push_back(mesh_.tags[t]);
      }
    }
    mesh_.triangles = std::move(next);
    mesh_.tags = std::move(nextTags);
    if (!changed && !first) break;
    first = false;
  }
}

void MeshRefiner::redGreen(std::vector<char>& marked, RefineReport& report) {
  std::vector<Triangle>& tris = mesh_.triangles;
  std::vector<int>& tags = mesh_.tags;
  std::vector<char> alive(tris.size(), 1), red(tris.size(), 0);
  std::map<std::array<int, 3>, size_t> index;
  for (size_t t = 0; t < tris.size(); ++t) index[sortedKey(tris[t])] = t;

  auto makeRed = [&](size_t t) {
    red[t] = 1;
    for (int i = 0; i < 3; ++i) midpoint(tris[t][(i + 1) % 3], tris[t][(i + 2) % 3]);
  };
  // A green half that is to be split: both halves go and their parent comes back, split red
  // at once; its children, whose edges may hold midpoints already, go through the closure.
  auto glue = [&](size_t t) {
    const Green g = green_.at(sortedKey(tris[t]));
    const int a = g.parent[0], b = g.parent[1], c = g.parent[2];
    const int tag = tags[t];
    for (const Triangle& half : {Triangle{c, a, g.midpoint}, Triangle{c, g.midpoint, b}}) {
      const auto key = sortedKey(half);
      if (const auto it = index.find(key); it != index.end()) alive[it->second] = 0;
      green_.erase(key);
    }
    const int mab = g.midpoint, mbc = midpoint(b, c), mca = midpoint(c, a);
    for (const Triangle& child : {Triangle{a, mab, mca}, Triangle{mab, b, mbc},
                                  Triangle{mca, mbc, c}, Triangle{mab, mbc, mca}}) {
      tris.push_back(child);
      tags.push_back(tag);
      alive.push_back(1);
      red.push_back(0);
      index[sortedKey(child)] = tris.size() - 1;
    }
    ++report.glued;
    ++report.split;
  };
  auto isGreen = [&](size_t t) { return green_.count(sortedKey(tris[t])) > 0; };

  const size_t inputCount = tris.size();
  for (size_t t = 0; t < inputCount; ++t) {
    if (!marked[t] || !alive[t]) continue;
    if (isGreen(t))
      glue(t);
    else
      makeRed(t);
  }
  // The closure: two or three midpoints make a triangle red, and a green half given any is
  // glued back; each red triangle may give its neighbours more.
  for (bool changed = true; changed;) {
    changed = false;
    for (size_t t = 0; t < tris.size(); ++t) {
      if (!alive[t] || red[t]) continue;
      const int k = splitEdges(tris[t]);
      if (k == 0) continue;
      if (isGreen(t)) {
        glue(t);
        changed = true;
      } else if (k >= 2) {
        makeRed(t);
        changed = true;
      }
    }
  }

  std::vector<Triangle> next;
  std::vector<int> nextTags;
  for (size_t t = 0; t < tris.size(); ++t) {
    if (!alive[t]) continue;
    const Triangle c = tris[t];
    const int tag = tags[t];
    if (red[t]) {
      const int mab = existingMidpoint(c[0], c[1]), mbc = existingMidpoint(c[1], c[2]),
                mca = existingMidpoint(c[2], c[0]);
      for (const Triangle& child : {Triangle{c[0], mab, mca}, Triangle{mab, c[1], mbc},
                                    Triangle{mca, mbc, c[2]}, Triangle{mab, mbc, mca}}) {
        next.push_back(child);
        nextTags.push_back(tag);
      }
      ++report.split;
      continue;
    }
    int edge = -1;
    for (int i = 0; i < 3; ++i)
      if (existingMidpoint(c[(i + 1) % 3], c[(i + 2) % 3]) >= 0) edge = i;
    if (edge < 0) {
      next.push_back(c);
      nextTags.push_back(tag);
      continue;
    }
    // Green: (c, a, b) with the midpoint m on a-b becomes (c, a, m) and (c, m, b).
    const int apex = c[static_cast<size_t>(edge)], a = c[static_cast<size_t>((edge + 1) % 3)],
              b = c[static_cast<size_t>((edge + 2) % 3)];
    const int m = existingMidpoint(a, b);
    const Green g{{a, b, apex}, m};
    for (const Triangle& half : {Triangle{apex, a, m}, Triangle{apex, m, b}}) {
      next.push_back(half);
      nextTags.push_back(tag);
      green_[sortedKey(half)] = g;
    }
    ++report.split;
  }
  tris = std::move(next);
  tags = std::move(nextTags);
}

void MeshRefiner::finish() {
  mesh_.segments.clear();
  // Each segment as the chain of its pieces, in order.
  std::vector<std::pair<int, int>> stack;
  for (const Segment& s : baseSegments_) {
    stack.assign(1, {s.a, s.b});
    while (!stack.empty()) {
      const auto [a, b] = stack.back();
      stack.pop_back();
      const int m = existingMidpoint(a, b);
      if (m < 0) {
        Segment piece = s;
        piece.a = a;
        piece.b = b;
        mesh_.segments.push_back(piece);
      } else {
        stack.push_back({m, b});
        stack.push_back({a, m});
      }
    }
  }
  mesh_.buildAdjacency();
}

}  // namespace fm
