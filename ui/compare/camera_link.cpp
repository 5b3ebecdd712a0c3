#include "ui/compare/camera_link.h"

#include <cmath>

#include "ui/view/vtk_view.h"

namespace fm::ui {

CameraLink::CameraLink(VtkView& first, VtkView& second, QObject* parent) : QObject(parent) {
  connect(&first, &VtkView::cameraChanged, this,
          [this, &first, &second] { follow(first, second); });
  connect(&second, &VtkView::cameraChanged, this,
          [this, &first, &second] { follow(second, first); });
}

void CameraLink::follow(const VtkView& from, VtkView& to) {
  // The follower's own change signal comes back here while it moves: it is not followed back.
  if (following_) return;
  const double scale = from.worldPerPixel();
  if (!(scale > 0)) return;
  // Already there (the two views fitted themselves to the same data): leave it be, so it stays
  // fitted when the window is resized.
  const double tolerance = 1e-9 * scale;
  if (std::abs(to.worldPerPixel() - scale) <= tolerance &&
      (to.viewCenter() - from.viewCenter()).norm() <= tolerance * std::max(1, to.width()))
    return;
  following_ = true;
  to.setView(from.viewCenter(), scale);
  following_ = false;
}

}  // namespace fm::ui
