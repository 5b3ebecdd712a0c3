#pragma once

#include "core/geometry/bbox.h"
#include "core/geometry/vec2.h"

namespace fm {

// The target element size (edge length) at each point of the plane. The advancing front asks
// for it at every step, so implementations answer in O(1) or O(log n) without allocating.
class SizeField {
 public:
  virtual ~SizeField() = default;
  virtual double size(const Vec2& p) const = 0;
  // A lower bound of the size over the box (exact or slightly low); sizes the front's index cells.
  virtual double minSize(const BBox& box) const = 0;
  // The largest size anywhere.
  virtual double maxSize() const = 0;
};

// The same size everywhere.
class UniformSizeField final : public SizeField {
 public:
  explicit UniformSizeField(double h) : h_(h) {}
  double size(const Vec2&) const override { return h_; }
  double minSize(const BBox&) const override { return h_; }
  double maxSize() const override { return h_; }

 private:
  double h_;
};

}  // namespace fm
