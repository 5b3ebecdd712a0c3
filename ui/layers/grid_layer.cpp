#include "ui/layers/grid_layer.h"

#include <cmath>

#include "ui/style/colours.h"
#include "ui/view/vtk_view.h"

namespace fm::ui {

namespace {
constexpr double kMinLinePixels = 8.0;
constexpr double kMaxLines = 400;
}  // namespace

GridLayer::GridLayer(QObject* parent)
    : ViewLayer(parent),
      lines_(PolyActor::Kind::Lines, colours::kGrid, layer_depth::kGrid),
      axes_(PolyActor::Kind::Lines, colours::kGridAxis, layer_depth::kGrid + 0.01) {
  lines_.setSize(1.0);
  axes_.setSize(1.0);
}

void GridLayer::setSpacing(double spacing) {
  if (!(spacing > 0) || spacing == spacing_) return;
  spacing_ = spacing;
  rebuild();
  emit changed();
}

void GridLayer::attach(VtkView& view) {
  lines_.addTo(view.renderer());
  axes_.addTo(view.renderer());
  applyVisibility();
}

void GridLayer::detach(VtkView& view) {
  lines_.removeFrom(view.renderer());
  axes_.removeFrom(view.renderer());
}

void GridLayer::viewChanged(const VtkView& view) {
  visible_ = view.visibleBox();
  worldPerPixel_ = view.worldPerPixel();
  lines_.setDevicePixelRatio(view.devicePixelRatioF());
  axes_.setDevicePixelRatio(view.devicePixelRatioF());
  if (isVisible()) rebuild();
}

void GridLayer::rebuild() {
  std::vector<Vec2> pts, axisPts;
  std::vector<int> ids, axisIds;
  if (!visible_.empty() && isVisible()) {
    double step = spacing_;
    const double extent = std::max(visible_.size().x(), visible_.size().y());
    while (step / worldPerPixel_ < kMinLinePixels || extent / step > kMaxLines) step *= 5.0;
    const BBox& b = visible_;
    auto addLine = [&](const Vec2& p, const Vec2& q, bool axis) {
      auto& P = axis ? axisPts : pts;
      auto& I = axis ? axisIds : ids;
      I.push_back(static_cast<int>(P.size()));
      P.push_back(p);
      I.push_back(static_cast<int>(P.size()));
      P.push_back(q);
    };
    for (double k = std::floor(b.min.x() / step); k * step <= b.max.x(); k += 1.0)
      addLine({k * step, b.min.y()}, {k * step, b.max.y()}, k == 0.0);
    for (double k = std::floor(b.min.y() / step); k * step <= b.max.y(); k += 1.0)
      addLine({b.min.x(), k * step}, {b.max.x(), k * step}, k == 0.0);
  }
  lines_.setGeometry(pts, ids);
  axes_.setGeometry(axisPts, axisIds);
}

void GridLayer::applyVisibility() {
  rebuild();
  lines_.setVisible(isVisible());
  axes_.setVisible(isVisible());
}

}  // namespace fm::ui
