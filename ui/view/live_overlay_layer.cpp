#include "ui/view/live_overlay_layer.h"

#include <vtkActor.h>

#include "ui/view/vtk_view.h"

namespace fm::ui {

void LiveOverlayLayer::attach(VtkView& view) {
  for (PolyActor* a : actors()) {
    a->addTo(view.renderer());
    view.setPropRole(a->actor(), PropRole::Live);
  }
  applyVisibility();
}

void LiveOverlayLayer::detach(VtkView& view) {
  for (PolyActor* a : actors()) {
    a->removeFrom(view.renderer());
    view.forgetProp(a->actor());
  }
}

void LiveOverlayLayer::viewChanged(const VtkView& view) {
  for (PolyActor* a : actors()) a->setDevicePixelRatio(view.devicePixelRatioF());
}

void LiveOverlayLayer::applyVisibility() {
  for (PolyActor* a : actors()) a->setVisible(isVisible());
}

void LiveOverlayLayer::clearActors() {
  for (PolyActor* a : actors()) a->clear();
}

}  // namespace fm::ui
