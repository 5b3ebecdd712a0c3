#pragma once

#include "ui/view/poly_actor.h"
#include "ui/view/view_layer.h"

namespace fm::ui {

// The snapping grid: lines at the grid spacing over the visible area, thinned out (every 5th,
// 25th...) when they would be closer than a few pixels; the axes slightly darker.
class GridLayer : public ViewLayer {
  Q_OBJECT

 public:
  explicit GridLayer(QObject* parent = nullptr);

  void setSpacing(double spacing);
  double spacing() const { return spacing_; }

  void attach(VtkView& view) override;
  void detach(VtkView& view) override;
  void viewChanged(const VtkView& view) override;

 protected:
  void applyVisibility() override;

 private:
  void rebuild();

  PolyActor lines_;
  PolyActor axes_;
  double spacing_ = 0.1;
  BBox visible_;
  double worldPerPixel_ = 1.0;
};

}  // namespace fm::ui
