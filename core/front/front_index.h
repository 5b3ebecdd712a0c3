#pragma once

#include <memory>
#include <vector>

#include "core/geometry/bbox.h"

namespace fm {

// A spatial index over the front's items (its edges, and the free vertices not yet on the front)
// by their bounding boxes, so that the mesher's neighbour queries cost O(1) or O(log n) expected
// instead of O(front).
class FrontIndex {
 public:
  virtual ~FrontIndex() = default;
  virtual void insert(int item, const BBox& box) = 0;
  // Removes an item; box is the one it was inserted with.
  virtual void remove(int item, const BBox& box) = 0;
  // Appends to out every item whose box may meet `box` (a superset is allowed), each once.
  virtual void query(const BBox& box, std::vector<int>& out) = 0;
  // An independent copy that answers every later query in the same order (the mesher's steps
  // stay deterministic across snapshots); null when the index cannot be copied.
  virtual std::unique_ptr<FrontIndex> clone() const { return nullptr; }
};

}  // namespace fm
