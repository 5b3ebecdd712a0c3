#include "ui/view/parallel_ranges.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>

namespace fm::ui {

void parallelRanges(int count, int grain, const std::function<void(int begin, int end)>& body) {
  if (count <= 0) return;
  tbb::parallel_for(tbb::blocked_range<int>(0, count, static_cast<size_t>(std::max(1, grain))),
                    [&](const tbb::blocked_range<int>& r) { body(r.begin(), r.end()); });
}

}  // namespace fm::ui
