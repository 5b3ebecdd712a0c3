#pragma once

#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <QMargins>
#include <QOpenGLWidget>
#include <QPointF>
#include <QTimer>
#include <vector>

#include "core/geometry/bbox.h"
#include "core/geometry/vec2.h"
#include "ui/view/scene_cache_pass.h"

class vtkGenericOpenGLRenderWindow;
class vtkRenderer;
class vtkObject;
class vtkProp;

namespace fm::ui {

class ViewLayer;
class ViewTool;
struct ViewMouseEvent;

// A QOpenGLWidget that hosts a vtkGenericOpenGLRenderWindow (Debian's VTK Qt module is built for
// Qt 5, so the hosting is done here) with a 2D parallel-projection camera: pan with the middle or
// right button or space+drag, zoom about the cursor with the wheel or a pinch, fit to the data.
// Left-button and key input goes to the current ViewTool. Coordinates: widget positions are
// logical pixels (origin top-left); VTK works in device pixels (origin bottom-left).
class VtkView : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit VtkView(QWidget* parent = nullptr);
  ~VtkView() override;

  vtkRenderer* renderer() const { return renderer_; }
  vtkGenericOpenGLRenderWindow* renderWindow() const { return renderWindow_; }

  // Layers are drawn in depth order (layer_depth); the view does not own them.
  void addLayer(ViewLayer* layer);
  void removeLayer(ViewLayer* layer);
  void setTool(ViewTool* tool);
  ViewTool* tool() const { return tool_; }

  // FXAA smooths lines and edges at a cost per frame (a few ms on hardware, tens on llvmpipe).
  void setAntialiasing(bool on);
  bool antialiasing() const;

  // Off for views that are not a 2D world (the histogram chart): no pan, zoom or fit.
  void setCameraInteraction(bool enabled) { cameraInteraction_ = enabled; }

  Vec2 toWorld(const QPointF& widgetPos) const;
  QPointF toWidget(const Vec2& world) const;
  // World length of one logical pixel at the current zoom.
  double worldPerPixel() const;
  Vec2 viewCenter() const;
  BBox visibleBox() const;
  // The visible box less the room the layers' screen-fixed parts take (a legend, a colour bar).
  BBox unobstructedBox() const;
  QMargins reservedMargins() const;

  void setView(const Vec2& center, double worldPerPixel);
  void fitTo(const BBox& box);
  void zoomAbout(const QPointF& widgetPos, double factor);
  void panByPixels(const QPointF& delta);

  // True from fitToData() until the view is panned or zoomed: the data is shown whole, and
  // stays so when the widget is resized.
  bool isFitted() const { return fitted_; }

  // The union of the visible layers' bounds.
  BBox dataBounds() const;

  // Schedules a repaint (several requests in one event-loop pass give one render).
  void requestRender() { update(); }

  // Something moves over a still scene (a step, a played frame): the frames of the next
  // kSettleMs are drawn quickly — the scene from its cached image (SceneCachePass), without
  // FXAA — and then one full-quality frame follows. Each call extends the quick period.
  static constexpr int kSettleMs = 250;
  void setMoving();
  // Ends the quick period now (before a screenshot or an export).
  void settle();
  bool moving() const { return moving_; }
  // How a prop takes part in the quick frames' cached scene (default PropRole::Cached).
  void setPropRole(vtkProp* prop, PropRole role) { cachePass_->setRole(prop, role); }
  void forgetProp(vtkProp* prop) { cachePass_->forget(prop); }
  const SceneCachePass& sceneCache() const { return *cachePass_; }

 public slots:
  void fitToData();
  void zoomIn();
  void zoomOut();

 signals:
  void cursorMoved(const fm::Vec2& world);
  void cursorLeft();
  void cameraChanged();
  // The GL context is ready: VTK objects that need it (charts) may be set up.
  void initialized();

 protected:
  void initializeGL() override;
  void paintGL() override;
  void resizeGL(int w, int h) override;

  bool event(QEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void keyReleaseEvent(QKeyEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  void onRenderWindowEvent(vtkObject* caller, unsigned long eventId, void* callData);
  void cleanupContext();
  void updateRenderWindowSize();
  void applyCamera();
  void notifyViewChanged();
  ViewMouseEvent makeEvent(const QMouseEvent& event) const;
  void updateCursor();

  vtkNew<vtkGenericOpenGLRenderWindow> renderWindow_;
  vtkNew<vtkRenderer> renderer_;
  vtkNew<SceneCachePass> cachePass_;
  QTimer settleTimer_;
  bool moving_ = false;
  std::vector<unsigned long> observerIds_;
  std::vector<ViewLayer*> layers_;
  ViewTool* tool_ = nullptr;

  Vec2 center_{0.5, 0.5};
  double worldPerPixel_ = 0.0;  // 0: not set yet, fit on first show
  bool cameraInteraction_ = true;
  bool hasFitted_ = false;
  bool fitted_ = false;

  bool panning_ = false;
  bool spaceHeld_ = false;
  QPointF lastPanPos_;
  bool inPaint_ = false;
  bool glReady_ = false;
};

}  // namespace fm::ui
