#include "ui/view/vtk_view.h"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>

#include <QGestureEvent>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QNativeGestureEvent>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QPinchGesture>
#include <QScreen>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

#include "ui/view/view_layer.h"
#include "ui/view/view_tool.h"

namespace fm::ui {

namespace {

// The camera looks down -z from this height; layers sit at small depths in [-1, 10].
constexpr double kCameraHeight = 100.0;
constexpr double kWheelZoomPerNotch = 1.2;
constexpr double kFitMargin = 0.06;  // fraction of the box added on each side by fitTo

}  // namespace

VtkView::VtkView(QWidget* parent) : QOpenGLWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
  setUpdateBehavior(QOpenGLWidget::NoPartialUpdate);
  setMinimumSize(120, 90);
  grabGesture(Qt::PinchGesture);

  renderWindow_->AddRenderer(renderer_);
  // Nothing may render before initializeGL gives VTK a context.
  renderWindow_->SetReadyForRendering(false);
  // paintGL blits VTK's frame into the widget's framebuffer itself.
  renderWindow_->SetFrameBlitModeToNoBlit();
  renderWindow_->SetMultiSamples(0);

  auto* command = vtkCallbackCommand::New();
  command->SetClientData(this);
  command->SetCallback([](vtkObject* caller, unsigned long id, void* client, void* callData) {
    static_cast<VtkView*>(client)->onRenderWindowEvent(caller, id, callData);
  });
  for (unsigned long id : {vtkCommand::WindowMakeCurrentEvent, vtkCommand::WindowIsCurrentEvent,
                           vtkCommand::WindowFrameEvent})
    observerIds_.push_back(renderWindow_->AddObserver(id, command));
  command->Delete();

  renderer_->SetBackground(0.984, 0.988, 0.992);
  renderer_->SetBackground2(0.925, 0.937, 0.953);
  renderer_->GradientBackgroundOn();
  renderer_->GetActiveCamera()->ParallelProjectionOn();
  renderer_->UseFXAAOn();

  settleTimer_.setSingleShot(true);
  settleTimer_.setInterval(kSettleMs);
  connect(&settleTimer_, &QTimer::timeout, this, &VtkView::settle);
}

void VtkView::setMoving() {
  moving_ = true;
  settleTimer_.start();
  requestRender();
}

void VtkView::settle() {
  settleTimer_.stop();
  if (!moving_) return;
  moving_ = false;
  requestRender();
}

VtkView::~VtkView() {
  makeCurrent();
  cleanupContext();
  for (unsigned long id : observerIds_) renderWindow_->RemoveObserver(id);
}

void VtkView::cleanupContext() {
  if (!glReady_) return;
  // VTK frees its GL objects while the context still exists.
  cachePass_->ReleaseGraphicsResources(renderWindow_);
  renderWindow_->Finalize();
  renderWindow_->SetReadyForRendering(false);
  glReady_ = false;
}

void VtkView::onRenderWindowEvent(vtkObject*, unsigned long eventId, void* callData) {
  switch (eventId) {
    case vtkCommand::WindowMakeCurrentEvent:
      // The context only: QOpenGLWidget::makeCurrent() would also rebind the widget's
      // framebuffer behind the back of VTK's GL state cache.
      if (QOpenGLContext* c = context(); c && QOpenGLContext::currentContext() != c)
        c->makeCurrent(c->surface());
      break;
    case vtkCommand::WindowIsCurrentEvent: {
      bool& current = *static_cast<bool*>(callData);
      current = context() && QOpenGLContext::currentContext() == context();
      break;
    }
    case vtkCommand::WindowFrameEvent:
      // A render started outside paintGL (e.g. by a VTK object) must reach the screen.
      if (!inPaint_) update();
      break;
    default:
      break;
  }
}

void VtkView::initializeGL() {
  vtkOpenGLState* state = renderWindow_->GetState();
  state->Reset();
  // Qt leaves GL_LESS; VTK expects GL_LEQUAL.
  state->vtkglDepthFunc(GL_LEQUAL);

  // Wide lines go through VTK's shader path: core profiles do not draw wide GL lines.
  renderWindow_->SetForceMaximumHardwareLineWidth(1);
  renderWindow_->SetReadyForRendering(true);
  renderWindow_->SetOwnContext(0);
  renderWindow_->SetIsCurrent(true);
  renderWindow_->OpenGLInitContext();
  renderWindow_->SetMapped(1);
  glReady_ = true;
  updateRenderWindowSize();

  connect(
      context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] { cleanupContext(); },
      Qt::DirectConnection);
  emit initialized();
}

void VtkView::updateRenderWindowSize() {
  const double dpr = devicePixelRatioF();
  const int w = std::max(1, static_cast<int>(std::lround(width() * dpr)));
  const int h = std::max(1, static_cast<int>(std::lround(height() * dpr)));
  renderWindow_->SetSize(w, h);
  if (const QScreen* s = screen()) {
    const QSize screenSize = s->size() * dpr;
    renderWindow_->SetScreenSize(screenSize.width(), screenSize.height());
  }
  // Text (colour bars, chart labels) scales with the device pixel ratio.
  renderWindow_->SetDPI(static_cast<int>(std::lround(72 * dpr)));
}

void VtkView::resizeGL(int, int) {
  updateRenderWindowSize();
  if ((!hasFitted_ || fitted_) && cameraInteraction_) {
    // The layers lay their screen-fixed parts out for the new size first: the fit keeps clear
    // of them.
    for (ViewLayer* layer : layers_) layer->viewChanged(*this);
    fitToData();
  } else {
    applyCamera();
    notifyViewChanged();
  }
}

void VtkView::paintGL() {
  if (!glReady_) return;
  updateRenderWindowSize();
  applyCamera();
  vtkOpenGLState* state = renderWindow_->GetState();
  state->Reset();
  state->Push();
  state->vtkglDepthFunc(GL_LEQUAL);
  // Quick frames go through the cached scene; the still picture through the renderer's own
  // path (with FXAA when it is on).
  renderer_->SetPass(moving_ ? static_cast<vtkRenderPass*>(cachePass_) : nullptr);
  inPaint_ = true;
  renderWindow_->Render();
  inPaint_ = false;
  // A render may have made another context current (progress updates of other widgets).
  makeCurrent();

  QOpenGLExtraFunctions* f = context()->extraFunctions();
  state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
  GLenum drawBuffer = GL_COLOR_ATTACHMENT0;
  state->vtkglDrawBuffers(1, &drawBuffer);
  const bool scissor = f->glIsEnabled(GL_SCISSOR_TEST);
  if (scissor) f->glDisable(GL_SCISSOR_TEST);
  renderWindow_->BlitDisplayFramebuffer();
  // Opaque alpha, or the compositor blends the view with what is behind the window.
  f->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  f->glClearColor(0, 0, 0, 1);
  f->glClear(GL_COLOR_BUFFER_BIT);
  f->glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  if (scissor) f->glEnable(GL_SCISSOR_TEST);
  state->Pop();
}

void VtkView::setAntialiasing(bool on) {
  renderer_->SetUseFXAA(on);
  requestRender();
}

bool VtkView::antialiasing() const {
  return renderer_->GetUseFXAA();
}

void VtkView::addLayer(ViewLayer* layer) {
  if (std::find(layers_.begin(), layers_.end(), layer) != layers_.end()) return;
  layers_.push_back(layer);
  layer->attach(*this);
  connect(layer, &ViewLayer::changed, this, [this, layer] {
    // A live layer is drawn over the cached scene every frame anyway.
    if (!layer->isLive()) cachePass_->invalidate();
    requestRender();
  });
  connect(layer, &ViewLayer::grown, this, &VtkView::requestRender);
  connect(layer, &QObject::destroyed, this, [this, layer] {
    layers_.erase(std::remove(layers_.begin(), layers_.end(), layer), layers_.end());
  });
  layer->viewChanged(*this);
  requestRender();
}

void VtkView::removeLayer(ViewLayer* layer) {
  auto it = std::find(layers_.begin(), layers_.end(), layer);
  if (it == layers_.end()) return;
  layers_.erase(it);
  disconnect(layer, nullptr, this, nullptr);
  layer->detach(*this);
  requestRender();
}

void VtkView::setTool(ViewTool* tool) {
  if (tool_ == tool) return;
  if (tool_) tool_->leave();
  tool_ = tool;
  updateCursor();
}

void VtkView::updateCursor() {
  if (panning_)
    setCursor(Qt::ClosedHandCursor);
  else if (spaceHeld_)
    setCursor(Qt::OpenHandCursor);
  else
    setCursor(tool_ ? tool_->cursor() : QCursor(Qt::ArrowCursor));
}

double VtkView::worldPerPixel() const {
  return worldPerPixel_ > 0 ? worldPerPixel_ : 1.0;
}

Vec2 VtkView::viewCenter() const {
  return center_;
}

Vec2 VtkView::toWorld(const QPointF& p) const {
  const double s = worldPerPixel();
  return {center_.x() + (p.x() - 0.5 * width()) * s, center_.y() - (p.y() - 0.5 * height()) * s};
}

QPointF VtkView::toWidget(const Vec2& w) const {
  const double s = worldPerPixel();
  return {0.5 * width() + (w.x() - center_.x()) / s, 0.5 * height() - (w.y() - center_.y()) / s};
}

BBox VtkView::visibleBox() const {
  BBox box;
  box.extend(toWorld(QPointF(0, 0)));
  box.extend(toWorld(QPointF(width(), height())));
  return box;
}

void VtkView::applyCamera() {
  vtkCamera* camera = renderer_->GetActiveCamera();
  camera->SetFocalPoint(center_.x(), center_.y(), 0.0);
  camera->SetPosition(center_.x(), center_.y(), kCameraHeight);
  camera->SetViewUp(0, 1, 0);
  camera->SetParallelScale(0.5 * std::max(1, height()) * worldPerPixel());
  camera->SetClippingRange(1.0, 2.0 * kCameraHeight);
}

void VtkView::notifyViewChanged() {
  for (ViewLayer* layer : layers_) layer->viewChanged(*this);
  emit cameraChanged();
  requestRender();
}

void VtkView::setView(const Vec2& center, double worldPerPixel) {
  if (!(worldPerPixel > 0) || !std::isfinite(worldPerPixel) || !center.allFinite()) return;
  center_ = center;
  worldPerPixel_ = worldPerPixel;
  fitted_ = false;
  applyCamera();
  notifyViewChanged();
}

QMargins VtkView::reservedMargins() const {
  QMargins reserved;
  for (const ViewLayer* layer : layers_)
    if (layer->isVisible()) {
      const QMargins m = layer->fitMargins();
      reserved =
          QMargins(std::max(reserved.left(), m.left()), std::max(reserved.top(), m.top()),
                   std::max(reserved.right(), m.right()), std::max(reserved.bottom(), m.bottom()));
    }
  // Keep at least half the view for the data, whatever the layers ask for.
  auto shrink = [](int& a, int& b, int most) {
    if (a + b <= most) return;
    const double f = static_cast<double>(most) / (a + b);
    a = static_cast<int>(a * f);
    b = static_cast<int>(b * f);
  };
  int l = reserved.left(), r = reserved.right(), t = reserved.top(), b = reserved.bottom();
  shrink(l, r, width() / 2);
  shrink(t, b, height() / 2);
  return {l, t, r, b};
}

BBox VtkView::unobstructedBox() const {
  const QMargins m = reservedMargins();
  BBox box;
  box.extend(toWorld(QPointF(m.left(), m.top())));
  box.extend(toWorld(QPointF(width() - m.right(), height() - m.bottom())));
  return box;
}

void VtkView::fitTo(const BBox& box) {
  if (box.empty()) return;
  const QMargins reserved = reservedMargins();
  const int w = std::max(1, width() - reserved.left() - reserved.right());
  const int h = std::max(1, height() - reserved.top() - reserved.bottom());
  const Vec2 size = box.size();
  double extent = std::max(size.x() / w, size.y() / h);
  // A single point or a degenerate box still gets a sensible zoom.
  if (!(extent > 0)) extent = std::max(1e-9, std::max(std::abs(box.min.x()), 1.0)) * 1e-3;
  hasFitted_ = width() > 1 && height() > 1;
  const double s = extent * (1.0 + 2.0 * kFitMargin);
  // The box's centre goes to the middle of the area left free.
  const double dx = 0.5 * (reserved.left() - reserved.right());
  const double dy = 0.5 * (reserved.top() - reserved.bottom());
  setView(box.center() - Vec2(dx * s, -dy * s), s);
}

BBox VtkView::dataBounds() const {
  BBox box;
  for (const ViewLayer* layer : layers_)
    if (layer->isVisible()) {
      const BBox b = layer->bounds();
      if (!b.empty()) box.extend(b);
    }
  return box;
}

void VtkView::fitToData() {
  if (!cameraInteraction_) return;
  BBox box = dataBounds();
  if (box.empty()) {
    box.extend(Vec2(0, 0));
    box.extend(Vec2(1, 1));
  }
  fitTo(box);
  fitted_ = true;
}

void VtkView::zoomAbout(const QPointF& widgetPos, double factor) {
  if (!(factor > 0)) return;
  const Vec2 anchor = toWorld(widgetPos);
  const double s = worldPerPixel() / factor;
  // Keep the world point under the cursor where it is on screen.
  const Vec2 center = anchor - (anchor - center_) / factor;
  setView(center, s);
}

void VtkView::zoomIn() {
  zoomAbout(QPointF(0.5 * width(), 0.5 * height()), kWheelZoomPerNotch);
}
void VtkView::zoomOut() {
  zoomAbout(QPointF(0.5 * width(), 0.5 * height()), 1.0 / kWheelZoomPerNotch);
}

void VtkView::panByPixels(const QPointF& delta) {
  const double s = worldPerPixel();
  setView(center_ - Vec2(delta.x() * s, -delta.y() * s), s);
}

ViewMouseEvent VtkView::makeEvent(const QMouseEvent& event) const {
  ViewMouseEvent e;
  e.pos = event.position();
  e.world = toWorld(e.pos);
  e.button = event.button();
  e.buttons = event.buttons();
  e.modifiers = event.modifiers();
  return e;
}

bool VtkView::event(QEvent* event) {
  if (cameraInteraction_) {
    if (event->type() == QEvent::Gesture) {
      auto* gesture = static_cast<QGestureEvent*>(event);
      if (auto* pinch = static_cast<QPinchGesture*>(gesture->gesture(Qt::PinchGesture))) {
        if (pinch->changeFlags() & QPinchGesture::ScaleFactorChanged)
          zoomAbout(mapFromGlobal(pinch->centerPoint().toPoint()), pinch->scaleFactor());
        gesture->accept(pinch);
        return true;
      }
    } else if (event->type() == QEvent::NativeGesture) {
      auto* native = static_cast<QNativeGestureEvent*>(event);
      if (native->gestureType() == Qt::ZoomNativeGesture) {
        zoomAbout(native->position(), 1.0 + native->value());
        return true;
      }
    }
  }
  return QOpenGLWidget::event(event);
}

void VtkView::mousePressEvent(QMouseEvent* event) {
  const bool panButton = event->button() == Qt::MiddleButton ||
                         event->button() == Qt::RightButton ||
                         (event->button() == Qt::LeftButton && spaceHeld_);
  if (cameraInteraction_ && panButton) {
    panning_ = true;
    lastPanPos_ = event->position();
    updateCursor();
    return;
  }
  if (tool_ && event->button() == Qt::LeftButton) tool_->mousePress(makeEvent(*event));
}

void VtkView::mouseMoveEvent(QMouseEvent* event) {
  if (panning_) {
    panByPixels(event->position() - lastPanPos_);
    lastPanPos_ = event->position();
  } else if (tool_) {
    tool_->mouseMove(makeEvent(*event));
  }
  emit cursorMoved(toWorld(event->position()));
}

void VtkView::mouseReleaseEvent(QMouseEvent* event) {
  if (panning_) {
    if (!(event->buttons() & (Qt::MiddleButton | Qt::RightButton | Qt::LeftButton))) {
      panning_ = false;
      updateCursor();
    }
    return;
  }
  if (tool_ && event->button() == Qt::LeftButton) tool_->mouseRelease(makeEvent(*event));
}

void VtkView::mouseDoubleClickEvent(QMouseEvent* event) {
  if (tool_ && event->button() == Qt::LeftButton && !spaceHeld_)
    tool_->mouseDoubleClick(makeEvent(*event));
}

void VtkView::wheelEvent(QWheelEvent* event) {
  if (!cameraInteraction_) return QOpenGLWidget::wheelEvent(event);
  // angleDelta is in eighths of a degree, 120 per notch; touchpads send small fractions.
  const double notches = event->angleDelta().y() / 120.0;
  if (notches != 0.0) zoomAbout(event->position(), std::pow(kWheelZoomPerNotch, notches));
  event->accept();
}

void VtkView::keyPressEvent(QKeyEvent* event) {
  if (cameraInteraction_ && event->key() == Qt::Key_Space && !event->isAutoRepeat()) {
    spaceHeld_ = true;
    updateCursor();
    return;
  }
  if (tool_ && tool_->keyPress(event)) return;
  if (cameraInteraction_ && event->key() == Qt::Key_F && event->modifiers() == Qt::NoModifier) {
    fitToData();
    return;
  }
  QOpenGLWidget::keyPressEvent(event);
}

void VtkView::keyReleaseEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_Space && !event->isAutoRepeat()) {
    spaceHeld_ = false;
    updateCursor();
    return;
  }
  QOpenGLWidget::keyReleaseEvent(event);
}

void VtkView::leaveEvent(QEvent* event) {
  if (tool_) tool_->leave();
  emit cursorLeft();
  QOpenGLWidget::leaveEvent(event);
}

}  // namespace fm::ui
