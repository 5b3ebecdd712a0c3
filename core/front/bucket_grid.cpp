#include "core/front/bucket_grid.h"

#include <algorithm>
#include <cmath>

namespace fm {

namespace {

constexpr double kMaxTopCells = 4.0 * 1024 * 1024;
constexpr int kMaxDepth = 14;  // 16384x finer than a top cell

int clampIndex(double v, int n) {
  if (!(v > 0)) return 0;  // also catches NaN
  return v >= n ? n - 1 : static_cast<int>(v);
}

}  // namespace

BucketGrid::BucketGrid(const BBox& bounds, const SizeField& size, double cellsPerSize) {
  BBox box = bounds.empty() ? BBox{Vec2(0, 0), Vec2(1, 1)} : bounds;
  const double pad = 1e-9 * std::max(1.0, box.diagonal());
  box = box.inflated(pad);
  const double width = box.size().x(), height = box.size().y();
  topSide_ = cellsPerSize * size.maxSize();
  if (!(topSide_ > 0) || !std::isfinite(topSide_)) topSide_ = std::max(width, height);
  if ((width / topSide_) * (height / topSide_) > kMaxTopCells)
    topSide_ = std::sqrt(width * height / kMaxTopCells);
  topSide_ = std::min(topSide_, std::max(width, height));
  nx_ = std::max(1, static_cast<int>(std::ceil(width / topSide_)));
  ny_ = std::max(1, static_cast<int>(std::ceil(height / topSide_)));
  origin_ = box.min;
  nodes_.resize(static_cast<size_t>(nx_) * static_cast<size_t>(ny_));
  // Where the size varies less than the split ratio over all the top cells none of them splits:
  // one minSize for the grid instead of one per cell (a divide-and-conquer run builds hundreds).
  const BBox cells{origin_, origin_ + Vec2(nx_ * topSide_, ny_ * topSide_)};
  if (!(topSide_ > kSplitRatio * cellsPerSize * size.minSize(cells))) {
    leaves_ = nx_ * ny_;
    return;
  }
  for (int j = 0; j < ny_; ++j)
    for (int i = 0; i < nx_; ++i)
      split(j * nx_ + i, origin_.x() + i * topSide_, origin_.y() + j * topSide_, topSide_, size,
            cellsPerSize, 0);
}

void BucketGrid::split(int node, double x0, double y0, double side, const SizeField& size,
                       double cellsPerSize, int depth) {
  const BBox cell{Vec2(x0, y0), Vec2(x0 + side, y0 + side)};
  const double target = cellsPerSize * size.minSize(cell);
  // Leaves end between 0.7 and 1.4 times the target side.
  if (depth >= kMaxDepth || !(side > kSplitRatio * target)) {
    ++leaves_;
    return;
  }
  const int first = static_cast<int>(nodes_.size());
  nodes_[static_cast<size_t>(node)].firstChild = first;
  nodes_.resize(nodes_.size() + 4);
  const double half = 0.5 * side;
  for (int c = 0; c < 4; ++c)
    split(first + c, x0 + (c & 1) * half, y0 + (c >> 1) * half, half, size, cellsPerSize,
          depth + 1);
}

void BucketGrid::insertEntry(int node, int item) {
  int e;
  if (freeEntry_ >= 0) {
    e = freeEntry_;
    freeEntry_ = entries_[static_cast<size_t>(e)].next;
  } else {
    e = static_cast<int>(entries_.size());
    entries_.push_back({});
  }
  Node& n = nodes_[static_cast<size_t>(node)];
  entries_[static_cast<size_t>(e)] = {item, n.head};
  n.head = e;
}

void BucketGrid::removeEntry(int node, int item) {
  int* link = &nodes_[static_cast<size_t>(node)].head;
  while (*link >= 0) {
    Entry& entry = entries_[static_cast<size_t>(*link)];
    if (entry.item == item) {
      const int e = *link;
      *link = entry.next;
      entry.next = freeEntry_;
      freeEntry_ = e;
      return;
    }
    link = &entry.next;
  }
}

template <BucketGrid::Action action>
void BucketGrid::visitNode(int node, double x0, double y0, double side, const BBox& box, int item,
                           std::vector<int>* out) {
  const Node& n = nodes_[static_cast<size_t>(node)];
  if (n.firstChild < 0) {
    if constexpr (action == Action::Insert) {
      insertEntry(node, item);
    } else if constexpr (action == Action::Remove) {
      removeEntry(node, item);
    } else {
      for (int e = n.head; e >= 0; e = entries_[static_cast<size_t>(e)].next) {
        const int it = entries_[static_cast<size_t>(e)].item;
        std::uint32_t& seen = seen_[static_cast<size_t>(it)];
        if (seen != queryStamp_) {
          seen = queryStamp_;
          out->push_back(it);
        }
      }
    }
    return;
  }
  const double half = 0.5 * side;
  const int first = n.firstChild;
  for (int c = 0; c < 4; ++c) {
    const double cx = x0 + (c & 1) * half, cy = y0 + (c >> 1) * half;
    if (box.min.x() > cx + half || box.max.x() < cx || box.min.y() > cy + half || box.max.y() < cy)
      continue;
    visitNode<action>(first + c, cx, cy, half, box, item, out);
  }
}

template <BucketGrid::Action action>
void BucketGrid::visit(const BBox& given, int item, std::vector<int>* out) {
  // Boxes beyond the grid belong to its border cells: clamped, they also reach the leaves below
  // a split border cell. The margin, half the finest leaf, keeps a clamped side inside the
  // border leaves whatever the rounding of the cells' sides.
  BBox box = given;
  if (nodes_.size() > static_cast<size_t>(nx_) * static_cast<size_t>(ny_)) {
    const double margin = std::ldexp(topSide_, -kMaxDepth - 1);
    const Vec2 lo = origin_ + Vec2(margin, margin);
    const Vec2 hi = origin_ + Vec2(nx_ * topSide_ - margin, ny_ * topSide_ - margin);
    box = BBox{given.min.cwiseMax(lo).cwiseMin(hi), given.max.cwiseMax(lo).cwiseMin(hi)};
  }
  const double inv = 1.0 / topSide_;
  const int i0 = clampIndex((box.min.x() - origin_.x()) * inv, nx_);
  const int i1 = clampIndex((box.max.x() - origin_.x()) * inv, nx_);
  const int j0 = clampIndex((box.min.y() - origin_.y()) * inv, ny_);
  const int j1 = clampIndex((box.max.y() - origin_.y()) * inv, ny_);
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const int node = j * nx_ + i;
      if (nodes_[static_cast<size_t>(node)].firstChild < 0) {
        visitNode<action>(node, 0, 0, 0, box, item, out);  // a leaf: its box is not needed
      } else {
        visitNode<action>(node, origin_.x() + i * topSide_, origin_.y() + j * topSide_, topSide_,
                          box, item, out);
      }
    }
}

void BucketGrid::insert(int item, const BBox& box) {
  if (item >= static_cast<int>(seen_.size()))
    seen_.resize(std::max<size_t>(static_cast<size_t>(item) + 1, 2 * seen_.size()), 0);
  visit<Action::Insert>(box, item, nullptr);
}

void BucketGrid::remove(int item, const BBox& box) {
  visit<Action::Remove>(box, item, nullptr);
}

void BucketGrid::query(const BBox& box, std::vector<int>& out) {
  if (++queryStamp_ == 0) {  // wrapped: forget every old stamp
    std::fill(seen_.begin(), seen_.end(), 0);
    queryStamp_ = 1;
  }
  visit<Action::Query>(box, -1, &out);
}

}  // namespace fm
