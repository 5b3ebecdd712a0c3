#pragma once

#include <vector>

#include "ui/view/poly_actor.h"
#include "ui/view/view_layer.h"

namespace fm::ui {

// A layer of PolyActors drawn live over the view's cached scene (PropRole::Live), shown and
// hidden together: the overlays of one step (an improvement's move or flip, a Delaunay
// insertion) derive from it and list their actors.
class LiveOverlayLayer : public ViewLayer {
  Q_OBJECT

 public:
  using ViewLayer::ViewLayer;

  void attach(VtkView& view) override;
  void detach(VtkView& view) override;
  void viewChanged(const VtkView& view) override;
  bool isLive() const override { return true; }

 protected:
  virtual std::vector<PolyActor*> actors() = 0;
  void applyVisibility() override;
  // Empties every actor.
  void clearActors();
};

}  // namespace fm::ui
