#pragma once

#include <cstdint>
#include <vector>

#include "core/front/front_index.h"
#include "core/sizing/size_field.h"

namespace fm {

// The front's default index: buckets sized by the local element size. A uniform top grid whose
// cells are about as large as the largest size; each top cell is split as a static quadtree until
// its leaves are about as large as the smallest size inside them. On a uniform size field this is
// a flat grid (one lookup per cell); on a graded one (an airfoil 100x finer than the far field)
// every leaf still holds O(1) items. Items are stored in every leaf their box meets, in linked
// lists over one entry pool, so insertions and removals do not allocate once the pool is warm.
// Items and queries beyond the bounds go to the border cells: correct, and cheap while few.
class BucketGrid final : public FrontIndex {
 public:
  // A cell splits while its side exceeds this many times its target side.
  static constexpr double kSplitRatio = 1.4;

  // cellsPerSize: leaf side in units of the local size (about one front edge per leaf).
  BucketGrid(const BBox& bounds, const SizeField& size, double cellsPerSize = 1.0);

  void insert(int item, const BBox& box) override;
  void remove(int item, const BBox& box) override;
  void query(const BBox& box, std::vector<int>& out) override;
  std::unique_ptr<FrontIndex> clone() const override { return std::make_unique<BucketGrid>(*this); }

  int leafCount() const { return leaves_; }
  int nodeCount() const { return static_cast<int>(nodes_.size()); }

 private:
  struct Node {
    int firstChild = -1;  // four consecutive children (x-major: 0 = low x low y, 1 = high x...)
    int head = -1;        // leaf: first entry of its item list
  };
  struct Entry {
    int item;
    int next;
  };
  enum class Action { Insert, Remove, Query };

  void split(int node, double x0, double y0, double side, const SizeField& size, double cellSide,
             int depth);
  template <Action action>
  void visit(const BBox& box, int item, std::vector<int>* out);
  template <Action action>
  void visitNode(int node, double x0, double y0, double side, const BBox& box, int item,
                 std::vector<int>* out);
  void insertEntry(int node, int item);
  void removeEntry(int node, int item);

  Vec2 origin_{0, 0};
  double topSide_ = 1.0;
  int nx_ = 1, ny_ = 1;
  std::vector<Node> nodes_;  // nodes_[0 .. nx*ny) are the top cells
  std::vector<Entry> entries_;
  int freeEntry_ = -1;
  std::vector<std::uint32_t> seen_;  // per item: the query that last reported it
  std::uint32_t queryStamp_ = 0;
  int leaves_ = 0;
};

}  // namespace fm
