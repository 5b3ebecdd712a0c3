// The Improve dock's Animate on a large mesh, in the real editor window: a structured rectangle
// of about N triangles with its interior vertices jittered, smoothed by smart Laplace. For each
// animation speed, animates for a few seconds and prints one JSON line: the steps per second, the
// view's frames per second and the wall milliseconds per frame. Run under xvfb-run; llvmpipe
// renders on the CPU.
//
//   bench_improve_animate [--triangles N] [--seconds S] [--size WxH]
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>

#include <QApplication>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QWindow>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "support/test_meshes.h"
#include "ui/document/document.h"
#include "ui/main_window.h"
#include "ui/stepper/improve_panel.h"
#include "ui/style/theme.h"
#include "ui/view/vtk_surface_format.h"
#include "ui/view/vtk_view.h"

namespace {

// Counts the view's renders.
class RenderCounter {
 public:
  explicit RenderCounter(fm::ui::VtkView& view) : view_(view) {
    auto* command = vtkCallbackCommand::New();
    command->SetClientData(this);
    command->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
      ++static_cast<RenderCounter*>(client)->renders_;
    });
    observer_ = view.renderWindow()->AddObserver(vtkCommand::EndEvent, command);
    command->Delete();
  }
  ~RenderCounter() { view_.renderWindow()->RemoveObserver(observer_); }
  long renders() const { return renders_; }

 private:
  fm::ui::VtkView& view_;
  unsigned long observer_ = 0;
  long renders_ = 0;
};

void spin(int milliseconds) {
  QElapsedTimer wait;
  wait.start();
  while (wait.elapsed() < milliseconds) QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
}

// Animates at `stepsPerFrame` for `seconds` and prints the figures.
void animate(fm::ui::MainWindow& window, int stepsPerFrame, double seconds) {
  fm::ui::ImprovePanel& panel = window.improvePanel();
  panel.setStepsPerFrame(stepsPerFrame);
  RenderCounter counter(window.view());
  QElapsedTimer clock;
  clock.start();
  panel.toggleAnimation();
  while (clock.elapsed() < seconds * 1000 && panel.isOpen())
    QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
  const double elapsed = static_cast<double>(clock.nsecsElapsed()) * 1e-9;
  const long frames = counter.renders();
  const long long steps = panel.report() ? static_cast<long long>(panel.report()->steps) : 0;
  if (panel.isAnimating()) panel.toggleAnimation();
  panel.stop();
  std::printf(
      "{\"triangles\": %d, \"view\": [%d, %d], \"steps_per_frame\": %d, \"seconds\": %.2f, "
      "\"steps_per_s\": %.0f, \"frames_per_s\": %.1f, \"ms_per_frame\": %.1f}\n",
      window.document().mesh()->numTriangles(), window.view().width(), window.view().height(),
      stepsPerFrame, elapsed, static_cast<double>(steps) / elapsed,
      static_cast<double>(frames) / elapsed, frames > 0 ? 1000.0 * elapsed / frames : 0.0);
  std::fflush(stdout);
  // Back to the jittered mesh for the next speed.
  window.document().undoStack()->undo();
  spin(300);
}

}  // namespace

int main(int argc, char** argv) {
  fm::ui::useVtkSurfaceFormat();
  QApplication app(argc, argv);
  fm::ui::applyLightTheme(app);

  long triangles = 100000;
  double seconds = 4.0;
  int width = 1600, height = 1000;
  for (int i = 1; i < argc; ++i) {
    const bool value = i + 1 < argc;
    if (value && !std::strcmp(argv[i], "--triangles"))
      triangles = std::stol(argv[++i]);
    else if (value && !std::strcmp(argv[i], "--seconds"))
      seconds = std::stod(argv[++i]);
    else if (value && !std::strcmp(argv[i], "--size"))
      std::sscanf(argv[++i], "%dx%d", &width, &height);
  }

  fm::ui::MainWindow window(false);
  window.setInteractive(false);
  window.resize(width, height);
  window.show();
  QElapsedTimer wait;
  wait.start();
  while (wait.elapsed() < 5000 && !(window.windowHandle() && window.windowHandle()->isExposed()))
    QCoreApplication::processEvents(QEventLoop::AllEvents, 50);

  const int n = static_cast<int>(std::lround(std::sqrt(static_cast<double>(triangles) / 2.0)));
  fm::TriMesh mesh = fm::test::structuredRectangle(n, n);
  fm::test::jitterInterior(mesh, 0.3, 7);
  mesh.buildAdjacency();
  const fm::Domain domain = fm::test::domainOf(mesh);
  window.document().reset(domain, std::make_shared<const fm::TriMesh>(std::move(mesh)),
                          fm::MeshOptions{}, QString());
  window.view().fitToData();
  window.findChild<QDockWidget*>("improveDock")->raise();
  fm::ui::ImprovePanel& panel = window.improvePanel();
  panel.setOperation("smart");
  panel.setIterations(3);
  spin(500);

  for (int stepsPerFrame : {20, 200, 2000}) animate(window, stepsPerFrame, seconds);
  return 0;
}
