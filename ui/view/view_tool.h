#pragma once

#include <QCursor>
#include <QPointF>

#include "core/geometry/vec2.h"

class QKeyEvent;

namespace fm::ui {

// A mouse event on a VtkView, in widget pixels and in world coordinates.
struct ViewMouseEvent {
  QPointF pos;  // logical widget pixels, origin top-left
  Vec2 world{0, 0};
  Qt::MouseButton button = Qt::NoButton;
  Qt::MouseButtons buttons;
  Qt::KeyboardModifiers modifiers;
};

// What a VtkView forwards left-button and key input to (the view keeps pan and zoom for itself).
class ViewTool {
 public:
  virtual ~ViewTool() = default;
  virtual void mousePress(const ViewMouseEvent&) {}
  virtual void mouseMove(const ViewMouseEvent&) {}
  virtual void mouseRelease(const ViewMouseEvent&) {}
  virtual void mouseDoubleClick(const ViewMouseEvent&) {}
  // Returns true when the key was used.
  virtual bool keyPress(QKeyEvent*) { return false; }
  virtual void leave() {}
  virtual QCursor cursor() const { return Qt::ArrowCursor; }
};

}  // namespace fm::ui
