#include "core/sizing/raster_min_size_field.h"

#include <algorithm>
#include <cmath>

namespace fm {

namespace {

constexpr double kMaxCells = 4.0 * 1024 * 1024;

}  // namespace

RasterMinSizeField::RasterMinSizeField(std::shared_ptr<const SizeField> field, const BBox& box,
                                       double cell)
    : field_(std::move(field)), box_(box) {
  if (box.empty() || !(cell > 0) || !std::isfinite(cell)) return;
  const Vec2 extent = box.size();
  cell_ = std::max(cell, std::sqrt(extent.x() * extent.y() / kMaxCells));
  nx_ = std::max(1, static_cast<int>(std::ceil(extent.x() / cell_)));
  ny_ = std::max(1, static_cast<int>(std::ceil(extent.y() / cell_)));
  minima_.resize(static_cast<size_t>(nx_) * static_cast<size_t>(ny_));
  for (int j = 0; j < ny_; ++j)
    for (int i = 0; i < nx_; ++i) {
      const Vec2 lo = box.min + Vec2(i, j) * cell_;
      minima_[static_cast<size_t>(j) * static_cast<size_t>(nx_) + static_cast<size_t>(i)] =
          field_->minSize(BBox{lo, lo + Vec2(cell_, cell_)});
    }
}

double RasterMinSizeField::minSize(const BBox& box) const {
  const Vec2 extent = box.size();
  // Boxes under half a cell would take whole cells' minima (too low where the size is graded),
  // and boxes beyond the raster have no cells: the wrapped field answers those.
  if (minima_.empty() || extent.x() < 0.5 * cell_ || extent.y() < 0.5 * cell_ ||
      box.min.x() < box_.min.x() || box.min.y() < box_.min.y() || box.max.x() > box_.max.x() ||
      box.max.y() > box_.max.y())
    return field_->minSize(box);
  auto index = [this](double t, int n) {
    return std::clamp(static_cast<int>(std::floor(t / cell_)), 0, n - 1);
  };
  const int i0 = index(box.min.x() - box_.min.x(), nx_),
            i1 = index(box.max.x() - box_.min.x(), nx_);
  const int j0 = index(box.min.y() - box_.min.y(), ny_),
            j1 = index(box.max.y() - box_.min.y(), ny_);
  double m = minima_[static_cast<size_t>(j0) * static_cast<size_t>(nx_) + static_cast<size_t>(i0)];
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i)
      m = std::min(
          m, minima_[static_cast<size_t>(j) * static_cast<size_t>(nx_) + static_cast<size_t>(i)]);
  return m;
}

}  // namespace fm
