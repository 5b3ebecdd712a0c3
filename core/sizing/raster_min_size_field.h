#pragma once

#include <memory>
#include <vector>

#include "core/sizing/size_field.h"

namespace fm {

// A size field that answers minSize over boxes at least half a raster cell wide from the minima of
// a raster computed once, and everything else from the field it wraps. Divide and conquer builds
// a front index for every partition node, and each asks minSize once per top cell: through the
// raster that is a few look-ups instead of a descent of the wrapped field per query. The answer
// stays a lower bound (the minimum over the cells the box touches). Immutable: safe to share
// between threads.
class RasterMinSizeField final : public SizeField {
 public:
  // Cells of side `cell` (enlarged so that there are at most about four million) over `box`.
  RasterMinSizeField(std::shared_ptr<const SizeField> field, const BBox& box, double cell);

  double size(const Vec2& p) const override { return field_->size(p); }
  double minSize(const BBox& box) const override;
  double maxSize() const override { return field_->maxSize(); }

 private:
  std::shared_ptr<const SizeField> field_;
  BBox box_;
  double cell_ = 1.0;
  int nx_ = 0, ny_ = 0;
  std::vector<double> minima_;  // row by row, from box_.min
};

}  // namespace fm
