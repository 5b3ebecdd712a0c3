#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <utility>
#include <vector>

#include "core/geometry/bbox.h"
#include "core/geometry/vec2.h"

namespace fm {

// A quadtree over line segments. Each leaf lists every segment that may touch its closed box (the
// box test is conservative), so candidates found here are complete; the caller decides with exact
// predicates. Leaves split until they hold few segments, which keeps queries cheap on strongly
// graded inputs (an airfoil in a far field) where a uniform grid would crowd.
class SegmentQuadtree {
 public:
  using Ends = std::pair<Vec2, Vec2>;

  SegmentQuadtree() = default;
  explicit SegmentQuadtree(std::vector<Ends> segments, int leafCapacity = 8);

  int size() const { return static_cast<int>(segments_.size()); }
  const Ends& segment(int i) const { return segments_[static_cast<size_t>(i)]; }

  // The segments of one leaf whose box contains p: a superset of the segments through p. Empty
  // when p is outside every segment's reach.
  std::span<const int> near(const Vec2& p) const;

  // Every pair (i, j), i < j, of segments that share a leaf, each once, in increasing order.
  std::vector<std::pair<int, int>> candidatePairs() const;

  // Visits, top first, the leaves that meet the vertical half-line below p: visit(span of segment
  // indices, floor) may raise floor, and leaves entirely below floor are skipped.
  template <class Visit>
  void walkDown(const Vec2& p, Visit&& visit) const;

 private:
  struct Node {
    BBox box;
    int firstChild = -1;  // four consecutive nodes, or -1 for a leaf
    int begin = 0;        // the leaf's range in items_
    int end = 0;
  };
  void build(int node, std::vector<int>& members, int depth, int leafCapacity);
  std::span<const int> leafItems(const Node& n) const {
    return {items_.data() + n.begin, static_cast<size_t>(n.end - n.begin)};
  }

  std::vector<Ends> segments_;
  std::vector<Node> nodes_;
  std::vector<int> items_;
};

template <class Visit>
void SegmentQuadtree::walkDown(const Vec2& p, Visit&& visit) const {
  if (nodes_.empty()) return;
  double floor = -std::numeric_limits<double>::infinity();
  std::vector<int> stack{0};
  while (!stack.empty()) {
    const Node& n = nodes_[static_cast<size_t>(stack.back())];
    stack.pop_back();
    if (n.box.max.y() < floor || n.box.min.y() > p.y() || p.x() < n.box.min.x() ||
        p.x() > n.box.max.x())
      continue;
    if (n.firstChild < 0) {
      visit(leafItems(n), floor);
      continue;
    }
    // Children 0, 1 are the lower row and 2, 3 the upper: push the lower first so the upper
    // subtree, entirely above it, is walked first.
    for (int c = 0; c < 4; ++c) stack.push_back(n.firstChild + c);
  }
}

}  // namespace fm
