// Frame timing for the editor's benchmarks (run under xvfb-run): a frame as the event loop paints
// it, with the time VTK's Render() took, the GPU finished at both ends.
#pragma once

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <algorithm>
#include <vector>

#include "ui/view/vtk_view.h"

namespace fm::bench {

// The median of v (the upper middle one of an even count).
inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

// Times of one frame's parts, in ms: the render window's Render() (from its start to its end,
// the GPU finished at both ends) and the whole repaint (paintGL, blit, composition, swap).
struct FrameProfile {
  double renderMs = 0;
  double frameMs = 0;
};

class FrameTimer {
 public:
  explicit FrameTimer(fm::ui::VtkView& view) : view_(view) {
    auto* command = vtkCallbackCommand::New();
    command->SetClientData(this);
    command->SetCallback([](vtkObject*, unsigned long id, void* client, void*) {
      auto* self = static_cast<FrameTimer*>(client);
      QOpenGLContext::currentContext()->functions()->glFinish();
      if (id == vtkCommand::StartEvent)
        self->renderStart_ = self->clock_.nsecsElapsed();
      else
        self->renderNs_ = self->clock_.nsecsElapsed() - self->renderStart_;
    });
    for (unsigned long id : {vtkCommand::StartEvent, vtkCommand::EndEvent})
      observers_.push_back(view.renderWindow()->AddObserver(id, command));
    command->Delete();
    clock_.start();
  }
  ~FrameTimer() {
    for (unsigned long id : observers_) view_.renderWindow()->RemoveObserver(id);
  }
  // One frame as the event loop paints it (repaint() of a QOpenGLWidget is not always
  // synchronous in Qt 6: it may leave the frame to the next update request).
  FrameProfile frame() {
    const qint64 start = clock_.nsecsElapsed();
    renderNs_ = -1;
    view_.update();
    while (renderNs_ < 0) QCoreApplication::processEvents(QEventLoop::ExcludeUserInputEvents);
    view_.makeCurrent();
    view_.context()->functions()->glFinish();
    view_.doneCurrent();
    return {static_cast<double>(renderNs_) * 1e-6,
            static_cast<double>(clock_.nsecsElapsed() - start) * 1e-6};
  }
  // Medians of n frames, quick ones (VtkView::setMoving) or still ones.
  FrameProfile frames(int n, bool quick = false) {
    std::vector<double> render, total;
    for (int i = 0; i < n; ++i) {
      if (quick)
        view_.setMoving();
      else
        view_.settle();
      const FrameProfile f = frame();
      render.push_back(f.renderMs);
      total.push_back(f.frameMs);
    }
    return {median(render), median(total)};
  }

 private:
  fm::ui::VtkView& view_;
  QElapsedTimer clock_;
  qint64 renderStart_ = 0;
  qint64 renderNs_ = -1;
  std::vector<unsigned long> observers_;
};

}  // namespace fm::bench
