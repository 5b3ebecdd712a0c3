// The stepper's speed on a large mesh, in the real editor window: the unit square minus a circle
// of radius 0.25 at a uniform size giving about 1.25 N triangles. Fast-forwards to N steps,
// then measures single steps with a full redraw each (step, Inspector, Teaching, overlay, mesh
// append, VTK render), play at full speed (several steps per frame), and seeks backwards.
// Prints one JSON line. Run under xvfb-run; llvmpipe renders on the CPU.
//
//   bench_stepper [--triangles N] [--steps S] [--size WxH]
#include <QApplication>
#include <QElapsedTimer>
#include <QSurfaceFormat>
#include <QWindow>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <string>

#include "support/test_domains.h"
#include "ui/document.h"
#include "ui/main_window.h"
#include "ui/step_controller.h"
#include "ui/stepper.h"
#include "ui/theme.h"
#include "ui/vtk_view.h"

namespace {

double seconds(const QElapsedTimer& clock) {
  return static_cast<double>(clock.nsecsElapsed()) * 1e-9;
}

}  // namespace

int main(int argc, char** argv) {
  QSurfaceFormat format;
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(8);
  QSurfaceFormat::setDefaultFormat(format);
  QApplication app(argc, argv);
  fm::ui::applyLightTheme(app);

  long triangles = 100000;
  int steps = 300;
  int width = 1600, height = 1000;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--triangles")) triangles = std::stol(argv[i + 1]);
    if (!std::strcmp(argv[i], "--steps")) steps = std::stoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--size")) std::sscanf(argv[i + 1], "%dx%d", &width, &height);
  }
  const double area = 1.0 - std::numbers::pi * 0.0625;
  const double h = std::sqrt(area / (0.4330127 * 1.25 * static_cast<double>(triangles)));

  fm::ui::MainWindow window(false);
  window.setInteractive(false);
  window.resize(width, height);
  window.show();
  QElapsedTimer wait;
  wait.start();
  while (wait.elapsed() < 5000 && !(window.windowHandle() && window.windowHandle()->isExposed()))
    QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
  fm::MeshOptions options;
  options.size.automatic = false;
  options.size.h = h;
  window.document().reset(fm::test::squareMinusCircle(h), nullptr, options, QString());
  window.view().fitToData();
  fm::ui::Stepper& stepper = window.stepper();
  stepper.setHaltOnProblem(false);
  if (!stepper.startFromDocument()) return 1;
  fm::ui::StepController& controller = stepper.controller();

  QElapsedTimer clock;
  clock.start();
  controller.seek(triangles);
  const double fastForward = seconds(clock);
  window.view().repaint();
  QCoreApplication::processEvents();

  // The parts: a step with its panels and overlay updated but no render, and a render of an
  // unchanged scene.
  clock.restart();
  for (int i = 0; i < 20; ++i) controller.step();
  const double stepOnly = seconds(clock) / 20;
  clock.restart();
  for (int i = 0; i < 20; ++i) window.view().repaint();
  const double renderOnly = seconds(clock) / 20;

  // One step, one redraw: repaint() renders synchronously; grabbing the framebuffer waits for
  // the GPU (here the CPU rasteriser) to finish the frame.
  clock.restart();
  for (int i = 0; i < steps; ++i) {
    controller.step();
    window.view().repaint();
  }
  const double perRedraw = seconds(clock);
  clock.restart();
  for (int i = 0; i < steps / 3; ++i) {
    controller.step();
    window.view().repaint();
    (void)window.view().grabFramebuffer();
  }
  const double perFinishedRedraw = seconds(clock);

  // Play at the top speed for two seconds: the timer batches steps per frame.
  controller.setSpeed(fm::ui::StepController::kMaxSpeed);
  const std::int64_t beforePlay = controller.position();
  int frames = 0;
  QObject::connect(&controller, &fm::ui::StepController::stepped, [&frames] { ++frames; });
  controller.play();
  clock.restart();
  while (clock.elapsed() < 2000) QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
  controller.pause();
  const double played = seconds(clock);
  const std::int64_t playSteps = controller.position() - beforePlay;
  const int playFrames = frames;

  // Rewinding: a jump halfway back, a jump forward again, and single steps back.
  const std::int64_t end = controller.position();
  clock.restart();
  controller.seek(end / 2);
  const double seekHalf = seconds(clock);
  clock.restart();
  controller.seek(end);
  const double seekForward = seconds(clock);
  clock.restart();
  for (int i = 0; i < 20; ++i) controller.back();
  const double back = seconds(clock) / 20;

  std::printf(
      "{\"triangles\": %d, \"h\": %.6g, \"view\": [%d, %d], \"fast_forward_s\": %.3f, "
      "\"step_without_render_s\": %.4f, \"render_unchanged_s\": %.4f, "
      "\"steps_per_s_with_redraw\": %.1f, \"steps_per_s_with_finished_redraw\": %.1f, "
      "\"play_steps_per_s\": %.0f, \"play_frames_per_s\": %.1f, \"seek_half_back_s\": %.4f, "
      "\"seek_forward_s\": %.4f, \"back_one_s\": %.4f, \"snapshots\": %d}\n",
      controller.operation().mesh().numTriangles(), h, window.view().width(),
      window.view().height(), fastForward, stepOnly, renderOnly, steps / perRedraw,
      (steps / 3) / perFinishedRedraw, static_cast<double>(playSteps) / played, playFrames / played,
      seekHalf, seekForward, back, controller.timeline().snapshotCount());
  return 0;
}
