// The Improve dock's animation on a large mesh, in the real editor window: a structured rectangle
// of about N triangles with its interior vertices jittered, smoothed by smart Laplace. Plays at
// 667 steps per second (what 20 steps a 30 ms frame, the old Animate's default, made) and at the
// top speed, then runs to the end, a few seconds each, and prints one JSON line for each: the
// steps per second, the view's frames per second, the wall milliseconds per frame, and how many
// frames updated the mesh layer incrementally or rebuilt it. Run under xvfb-run; llvmpipe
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
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "support/test_meshes.h"
#include "ui/document/document.h"
#include "ui/main_window.h"
#include "ui/stepper/improve_display.h"
#include "ui/stepper/improve_panel.h"
#include "ui/stepper/step_controller.h"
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

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void spin(int milliseconds) {
  QElapsedTimer wait;
  wait.start();
  while (wait.elapsed() < milliseconds) QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
}

// Plays at `speed` steps per second (or runs to the end when `speed` is 0) for `seconds` and
// prints the figures; the run is then reset and closed, the mesh as it was.
void animate(fm::ui::MainWindow& window, double speed, double seconds) {
  fm::ui::ImprovePanel& panel = window.improvePanel();
  fm::ui::StepController& controller = panel.controller();
  const fm::ui::ImproveDisplay& display = window.improveDisplay();
  panel.open();
  spin(300);
  RenderCounter counter(window.view());
  const long updates = display.updates(), rebuilds = display.rebuilds();
  QElapsedTimer clock;
  clock.start();
  if (speed > 0) {
    panel.setSpeed(speed);
    panel.play();
  } else {
    panel.runToEnd();
  }
  while (clock.elapsed() < static_cast<qint64>(seconds * 1000) && controller.running())
    QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
  const double elapsed = static_cast<double>(clock.nsecsElapsed()) * 1e-9;
  const long frames = counter.renders();
  const auto steps = static_cast<double>(controller.position());
  controller.pause();
  const long updated = display.updates() - updates, rebuilt = display.rebuilds() - rebuilds;
  // At the end of the run: a jump half way back and one step back, with what they redraw
  // (medians of five).
  char seeks[160] = "";
  if (speed <= 0) {
    const std::int64_t end = controller.position();
    std::vector<double> halves, backs;
    QElapsedTimer seek;
    for (int i = 0; i < 5; ++i) {
      seek.start();
      controller.seek(end / 2);
      halves.push_back(static_cast<double>(seek.nsecsElapsed()) * 1e-6);
      controller.seek(end);
      seek.start();
      controller.back();
      backs.push_back(static_cast<double>(seek.nsecsElapsed()) * 1e-6);
      spin(50);
    }
    const double half = median(halves), back = median(backs);
    std::snprintf(seeks, sizeof seeks,
                  ", \"seek_half_back_ms\": %.1f, \"back_one_ms\": %.1f, \"snapshots\": %d", half,
                  back, controller.timeline().snapshotCount());
  }
  std::printf(
      "{\"triangles\": %d, \"view\": [%d, %d], \"mode\": \"%s\", \"speed\": %.0f, "
      "\"seconds\": %.2f, \"steps\": %.0f, \"steps_per_s\": %.0f, \"frames_per_s\": %.1f, "
      "\"ms_per_frame\": %.1f, \"incremental_frames\": %ld, \"rebuilt_frames\": %ld%s}\n",
      window.document().mesh()->numTriangles(), window.view().width(), window.view().height(),
      speed > 0 ? "play" : "run to end", speed, elapsed, steps, steps / elapsed,
      static_cast<double>(frames) / elapsed,
      frames > 0 ? 1000.0 * elapsed / static_cast<double>(frames) : 0.0, updated, rebuilt, seeks);
  std::fflush(stdout);
  // Back to the jittered mesh for the next run: applied at its start, a run changes nothing.
  controller.reset();
  panel.apply();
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

  for (double speed : {667.0, fm::ui::StepController::kMaxSpeed, 0.0})
    animate(window, speed, seconds);
  return 0;
}
