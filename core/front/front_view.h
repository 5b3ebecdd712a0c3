#pragma once

#include <vector>

namespace fm {

class Front;

// What a viewer of a front-advancing operation sees beyond its mesh: the front, the edge the
// next step advances from and the vertices still to be reached. The advancing front and a
// replayed trace offer it; get it with viewOf<FrontView>(operation).
class FrontView {
 public:
  virtual const Front& front() const = 0;
  // The front edge the next step builds on, or -1 when there is none.
  virtual int nextBaseEdge() = 0;
  // The domain's vertices that no front edge has reached yet.
  virtual std::vector<int> freeVertices() const { return {}; }

 protected:
  ~FrontView() = default;
};

}  // namespace fm
