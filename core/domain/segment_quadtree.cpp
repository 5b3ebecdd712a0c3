#include "core/domain/segment_quadtree.h"

#include <algorithm>
#include <cmath>

namespace fm {

namespace {

constexpr int kMaxDepth = 24;

// Conservative: false only when the closed segment ab certainly misses the closed box. The
// bounding boxes are compared exactly; the line test keeps a wide margin for rounding (in b - a
// as well as in the products), because a wrongly pruned leaf would hide a real contact.
bool mayTouch(const Vec2& a, const Vec2& b, const BBox& box) {
  if (std::max(a.x(), b.x()) < box.min.x() || std::min(a.x(), b.x()) > box.max.x() ||
      std::max(a.y(), b.y()) < box.min.y() || std::min(a.y(), b.y()) > box.max.y())
    return false;
  const Vec2 d = b - a;
  const double magnitude =
      std::max({std::abs(a.x()), std::abs(a.y()), std::abs(b.x()), std::abs(b.y())});
  int above = 0, below = 0;
  for (const Vec2& c :
       {box.min, Vec2(box.max.x(), box.min.y()), box.max, Vec2(box.min.x(), box.max.y())}) {
    const double ex = c.x() - a.x(), ey = c.y() - a.y();
    const double side = d.x() * ey - d.y() * ex;
    const double tolerance =
        1e-12 * ((std::abs(d.x()) + std::abs(d.y()) + magnitude) * (std::abs(ex) + std::abs(ey)));
    if (side > tolerance)
      ++above;
    else if (side < -tolerance)
      ++below;
    else
      return true;
  }
  return above != 4 && below != 4;
}

}  // namespace

SegmentQuadtree::SegmentQuadtree(std::vector<Ends> segments, int leafCapacity)
    : segments_(std::move(segments)) {
  if (segments_.empty()) return;
  Node root;
  BBox extent;
  for (const Ends& s : segments_) {
    extent.extend(s.first);
    extent.extend(s.second);
  }
  // A square root box, so that a domain lying on one line still splits.
  const double half = 0.5 * std::max(extent.size().x(), extent.size().y());
  root.box.extend(extent.center() - Vec2(half, half));
  root.box.extend(extent.center() + Vec2(half, half));
  root.box.extend(extent);
  nodes_.push_back(root);
  std::vector<int> members(segments_.size());
  for (size_t i = 0; i < members.size(); ++i) members[i] = static_cast<int>(i);
  build(0, members, 0, leafCapacity);
}

void SegmentQuadtree::build(int node, std::vector<int>& members, int depth, int leafCapacity) {
  const BBox box = nodes_[static_cast<size_t>(node)].box;
  const Vec2 mid = box.center();
  const bool splittable = depth<kMaxDepth&& static_cast<int>(members.size())> leafCapacity &&
                          mid.x() > box.min.x() && mid.x() < box.max.x() && mid.y() > box.min.y() &&
                          mid.y() < box.max.y();
  if (splittable) {
    BBox childBoxes[4];
    childBoxes[0].min = box.min;
    childBoxes[0].max = mid;
    childBoxes[1].min = {mid.x(), box.min.y()};
    childBoxes[1].max = {box.max.x(), mid.y()};
    childBoxes[2].min = {box.min.x(), mid.y()};
    childBoxes[2].max = {mid.x(), box.max.y()};
    childBoxes[3].min = mid;
    childBoxes[3].max = box.max;
    std::vector<int> childMembers[4];
    for (int s : members) {
      const Ends& e = segments_[static_cast<size_t>(s)];
      for (int c = 0; c < 4; ++c)
        if (mayTouch(e.first, e.second, childBoxes[c])) childMembers[c].push_back(s);
    }
    // Splitting helps only if some child holds fewer segments than the parent (not so where
    // many segments share one point).
    bool progress = false;
    for (const std::vector<int>& m : childMembers) progress |= m.size() < members.size();
    if (progress) {
      const int first = static_cast<int>(nodes_.size());
      nodes_[static_cast<size_t>(node)].firstChild = first;
      for (int c = 0; c < 4; ++c) {
        Node child;
        child.box = childBoxes[c];
        nodes_.push_back(child);
      }
      std::vector<int>().swap(members);
      for (int c = 0; c < 4; ++c) build(first + c, childMembers[c], depth + 1, leafCapacity);
      return;
    }
  }
  Node& leaf = nodes_[static_cast<size_t>(node)];
  leaf.begin = static_cast<int>(items_.size());
  items_.insert(items_.end(), members.begin(), members.end());
  leaf.end = static_cast<int>(items_.size());
}

std::span<const int> SegmentQuadtree::near(const Vec2& p) const {
  if (nodes_.empty() || !nodes_[0].box.contains(p)) return {};
  int node = 0;
  while (nodes_[static_cast<size_t>(node)].firstChild >= 0) {
    const int first = nodes_[static_cast<size_t>(node)].firstChild;
    int next = first;
    for (int c = 0; c < 4; ++c) {
      if (nodes_[static_cast<size_t>(first + c)].box.contains(p)) {
        next = first + c;
        break;
      }
    }
    node = next;
  }
  return leafItems(nodes_[static_cast<size_t>(node)]);
}

std::vector<std::pair<int, int>> SegmentQuadtree::candidatePairs() const {
  std::vector<std::uint64_t> keys;
  for (const Node& n : nodes_) {
    if (n.firstChild >= 0) continue;
    const std::span<const int> items = leafItems(n);
    for (size_t i = 0; i < items.size(); ++i) {
      for (size_t j = i + 1; j < items.size(); ++j) {
        const auto lo = static_cast<std::uint32_t>(std::min(items[i], items[j]));
        const auto hi = static_cast<std::uint32_t>(std::max(items[i], items[j]));
        keys.push_back((static_cast<std::uint64_t>(lo) << 32) | hi);
      }
    }
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  std::vector<std::pair<int, int>> pairs;
  pairs.reserve(keys.size());
  for (std::uint64_t k : keys)
    pairs.emplace_back(static_cast<int>(k >> 32), static_cast<int>(k & 0xffffffffu));
  return pairs;
}

}  // namespace fm
