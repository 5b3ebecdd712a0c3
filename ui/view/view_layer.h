#pragma once

#include <QMargins>
#include <QObject>

#include "core/geometry/bbox.h"

class vtkRenderer;

namespace fm::ui {

class VtkView;

// One drawable part of a view (mesh, boundary, grid, overlays...). A layer owns its VTK props,
// adds them to the renderer in attach() and keeps them up to date itself, incrementally where it
// can; it asks for a redraw with changed().
class ViewLayer : public QObject {
  Q_OBJECT

 public:
  using QObject::QObject;

  virtual void attach(VtkView& view) = 0;
  virtual void detach(VtkView& view) = 0;
  // Called after the camera, the widget size or the device pixel ratio changed, for layers
  // whose look depends on the zoom (pixel-sized glyphs, grid lines, edge visibility).
  virtual void viewChanged(const VtkView&) {}
  // The world box the layer draws, used by "fit to data"; empty when it draws nothing.
  virtual BBox bounds() const { return {}; }
  // Room (logical pixels) the layer's screen-fixed parts take at the view's edges, which
  // "fit to data" keeps the data out of (a colour bar).
  virtual QMargins fitMargins() const { return {}; }

  // A live layer's props are redrawn over the view's cached scene in every quick frame (they
  // have PropRole::Live): its changes do not redraw the scene.
  virtual bool isLive() const { return false; }

  bool isVisible() const { return visible_; }
  void setVisible(bool visible) {
    if (visible == visible_) return;
    visible_ = visible;
    applyVisibility();
    emit changed();
  }

 signals:
  void changed();
  // Only geometry drawn by the layer's PropRole::Fresh props was added: redraw, the cached
  // scene stays.
  void grown();

 protected:
  virtual void applyVisibility() = 0;

 private:
  bool visible_ = true;
};

// Depths that order the layers in the 2D view: larger is drawn on top.
namespace layer_depth {
inline constexpr double kGrid = -1.0;
inline constexpr double kMesh = 0.0;
inline constexpr double kMeshEdges = 0.5;
inline constexpr double kHighlight = 1.0;
inline constexpr double kPartition = 1.25;
inline constexpr double kBoundary = 2.0;
// Marker colours cover the plain segments; issue marks and the selection stay on top of them.
inline constexpr double kMarkers = 2.02;
inline constexpr double kBoundaryVertices = 2.5;
inline constexpr double kSelection = 3.0;
inline constexpr double kOverlay = 4.0;
inline constexpr double kTool = 5.0;
}  // namespace layer_depth

}  // namespace fm::ui
