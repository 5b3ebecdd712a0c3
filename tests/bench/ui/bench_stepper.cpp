// The stepper's speed on a large mesh, in the real editor window: the unit square minus a circle
// of radius 0.25 at a uniform size giving about 1.25 N triangles. Fast-forwards to N steps,
// then measures single steps with a full redraw each (step, Inspector, Teaching, overlay, mesh
// append, VTK render), play at full speed (several steps per frame), and seeks backwards.
// Prints one JSON line. Run under xvfb-run; llvmpipe renders on the CPU.
//
//   bench_stepper [--triangles N] [--steps S] [--size WxH] [--profile]
//   bench_stepper --snapshot-memory [--no-snapshots] [--triangles N]
//
// --snapshot-memory runs the advancing front to its end through the stepper's timeline, without
// a window, and prints the resident memory before and after the run, with the snapshots the
// timeline kept (or none with --no-snapshots, for the run's own memory).
// --profile adds a second JSON line: where a frame's time goes (each figure the median of several
// frames, each finished with glFinish), for a quick frame (drawn from the cached scene, as while
// stepping) and a still one (the renderer's own path, with FXAA): the VTK render against the
// blit, Qt's composition of the window and the swap, and the still render with each layer or
// pass switched off.
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>

#include <QAction>
#include <QApplication>
#include <QElapsedTimer>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QWindow>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

#include "bench/ui/frame_timer.h"
#include "core/domain/domain_topology.h"
#include "core/front/advancing_front.h"
#include "core/operation/step_timeline.h"
#include "core/sizing/domain_size_field.h"
#include "support/test_domains.h"
#include "ui/document/document.h"
#include "ui/layers/mesh_layer.h"
#include "ui/main_window.h"
#include "ui/stepper/step_controller.h"
#include "ui/stepper/step_overlay_layer.h"
#include "ui/stepper/stepper.h"
#include "ui/style/theme.h"
#include "ui/view/vtk_surface_format.h"
#include "ui/view/vtk_view.h"

namespace {

using fm::bench::FrameProfile;
using fm::bench::FrameTimer;
using fm::bench::median;

double seconds(const QElapsedTimer& clock) {
  return static_cast<double>(clock.nsecsElapsed()) * 1e-9;
}

// Resident memory of this process, bytes.
long residentBytes() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  long pages = 0, resident = 0;
  if (f) {
    if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
    std::fclose(f);
  }
  return resident * 4096;
}

int snapshotMemory(double h, bool snapshots) {
  const long before = residentBytes();
  auto domain = std::make_shared<const fm::Domain>(fm::test::squareMinusCircle(h));
  auto topology = std::make_shared<const fm::DomainTopology>(fm::analyseTopology(*domain));
  fm::SizeOptions sizeOptions;
  sizeOptions.automatic = false;
  sizeOptions.h = h;
  std::shared_ptr<const fm::SizeField> size = fm::makeSizeField(*domain, *topology, sizeOptions);
  fm::TimelineOptions options;
  if (!snapshots) {
    options.snapshotInterval = std::int64_t{1} << 40;
    options.maxSnapshots = 1;
  }
  fm::StepTimeline timeline(
      [domain, topology, size] {
        return std::make_unique<fm::AdvancingFront>(*domain, *topology, size, fm::FrontOptions{});
      },
      options);
  QElapsedTimer clock;
  clock.start();
  while (!timeline.done()) timeline.advance(100000);
  const double seconds = static_cast<double>(clock.nsecsElapsed()) * 1e-9;
  const long after = residentBytes();
  std::printf(
      "{\"triangles\": %d, \"steps\": %lld, \"snapshots\": %d, \"rss_before_mb\": %.1f, "
      "\"rss_after_mb\": %.1f, \"rss_growth_mb\": %.1f, \"run_s\": %.2f}\n",
      timeline.operation().mesh().numTriangles(), static_cast<long long>(timeline.position()),
      timeline.snapshotCount(), static_cast<double>(before) / 1e6, static_cast<double>(after) / 1e6,
      static_cast<double>(after - before) / 1e6, seconds);
  return 0;
}

std::string profileFrames(fm::ui::MainWindow& window) {
  constexpr int kFrames = 9;
  fm::ui::VtkView& view = window.view();
  fm::ui::MeshLayer& mesh = window.meshLayer();
  fm::ui::StepOverlayLayer& overlay = window.stepper().overlay();
  std::string out = "{";
  auto add = [&out](const char* name, double ms) {
    char buffer[96];
    std::snprintf(buffer, sizeof buffer, "%s\"%s\": %.1f", out.size() > 1 ? ", " : "", name, ms);
    out += buffer;
  };
  QElapsedTimer clock;
  FrameTimer timer(view);
  timer.frames(2, true);  // fills the cached scene
  const long redraws = view.sceneCache().cacheRedraws();
  const FrameProfile quick = timer.frames(kFrames, true);
  add("quick_frame_ms", quick.frameMs);
  add("quick_vtk_render_ms", quick.renderMs);
  add("quick_frames_redrawing_the_cache",
      static_cast<double>(view.sceneCache().cacheRedraws() - redraws));
  {
    // A step and its quick frame, with the docks it updated painted in the same pass.
    std::vector<double> stepFrames;
    for (int i = 0; i < kFrames; ++i) {
      clock.restart();
      window.stepper().controller().step();
      timer.frame();
      stepFrames.push_back(static_cast<double>(clock.nsecsElapsed()) * 1e-6);
    }
    add("quick_step_and_frame_ms", median(stepFrames));
  }
  // The still picture, drawn by the renderer's own path.
  const FrameProfile all = timer.frames(kFrames);
  add("frame_ms", all.frameMs);
  add("vtk_render_ms", all.renderMs);
  add("blit_compose_swap_ms", all.frameMs - all.renderMs);
  const bool fxaa = view.antialiasing();
  view.setAntialiasing(false);
  add("render_without_fxaa_ms", timer.frames(kFrames).renderMs);
  mesh.setEdgesVisible(false);
  add("render_without_fxaa_edges_ms", timer.frames(kFrames).renderMs);
  mesh.setVisible(false);
  add("render_without_fxaa_mesh_ms", timer.frames(kFrames).renderMs);
  overlay.setVisible(false);
  add("render_without_fxaa_mesh_overlay_ms", timer.frames(kFrames).renderMs);
  std::vector<bool> shown;
  for (vtkRenderer* r : {view.renderer()}) {
    vtkPropCollection* props = r->GetViewProps();
    props->InitTraversal();
    while (vtkProp* prop = props->GetNextProp()) {
      shown.push_back(prop->GetVisibility());
      prop->SetVisibility(false);
    }
  }
  const FrameProfile empty = timer.frames(kFrames);
  add("empty_frame_ms", empty.frameMs);
  add("empty_render_ms", empty.renderMs);
  view.renderer()->GradientBackgroundOff();
  add("empty_render_flat_background_ms", timer.frames(kFrames).renderMs);
  view.renderer()->GradientBackgroundOn();
  {
    vtkPropCollection* props = view.renderer()->GetViewProps();
    props->InitTraversal();
    size_t i = 0;
    while (vtkProp* prop = props->GetNextProp()) prop->SetVisibility(shown[i++]);
  }
  overlay.setVisible(true);
  mesh.setVisible(true);
  mesh.setEdgesVisible(true);
  view.setAntialiasing(fxaa);
  return out + "}";
}

}  // namespace

int main(int argc, char** argv) {
  fm::ui::useVtkSurfaceFormat();
  QApplication app(argc, argv);
  fm::ui::applyLightTheme(app);

  long triangles = 100000;
  int steps = 300;
  int width = 1600, height = 1000;
  bool profile = false;
  bool memory = false;
  bool snapshots = true;
  for (int i = 1; i < argc; ++i) {
    const bool value = i + 1 < argc;
    if (!std::strcmp(argv[i], "--profile"))
      profile = true;
    else if (!std::strcmp(argv[i], "--snapshot-memory"))
      memory = true;
    else if (!std::strcmp(argv[i], "--no-snapshots"))
      snapshots = false;
    else if (value && !std::strcmp(argv[i], "--triangles"))
      triangles = std::stol(argv[++i]);
    else if (value && !std::strcmp(argv[i], "--steps"))
      steps = std::stoi(argv[++i]);
    else if (value && !std::strcmp(argv[i], "--size"))
      std::sscanf(argv[++i], "%dx%d", &width, &height);
  }
  const double area = 1.0 - std::numbers::pi * 0.0625;
  const double h = std::sqrt(area / (0.4330127 * 1.25 * static_cast<double>(triangles)));
  if (memory) return snapshotMemory(h, snapshots);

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

  std::string frameProfile;
  if (profile) {
    wait.restart();
    while (wait.elapsed() < 500) QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    frameProfile = profileFrames(window);
  }

  // The parts: a step with its panels and overlay updated but no render, and a frame of an
  // unchanged scene. A frame is what the event loop paints after update(): the view and any
  // dock a step changed, in one composition of the window (QWidget::repaint() of a
  // QOpenGLWidget is not reliably synchronous in Qt 6).
  clock.restart();
  for (int i = 0; i < 20; ++i) controller.step();
  const double stepOnly = seconds(clock) / 20;
  double renderOnly = 0.0;
  double perRedraw = 0.0;
  double perFollowedRedraw = 0.0;
  long followRedraws = 0;
  double perGrab = 0.0;
  {
    FrameTimer timer(window.view());
    clock.restart();
    for (int i = 0; i < 20; ++i) timer.frame();
    renderOnly = seconds(clock) / 20;
    // One step, one frame, the whole domain in view; then following the step, which moves the
    // camera (and redraws the cached mesh) whenever the step leaves the middle of the view.
    QAction* follow = window.findChild<QAction*>("actionFollowStep");
    follow->setChecked(false);
    window.view().fitToData();
    timer.frame();
    clock.restart();
    for (int i = 0; i < steps; ++i) {
      controller.step();
      timer.frame();
    }
    perRedraw = seconds(clock);
    follow->setChecked(true);
    const long redrawsBefore = window.view().sceneCache().cacheRedraws();
    clock.restart();
    for (int i = 0; i < steps; ++i) {
      controller.step();
      timer.frame();
    }
    perFollowedRedraw = seconds(clock);
    followRedraws = window.view().sceneCache().cacheRedraws() - redrawsBefore;
  }
  // The view's frame alone, into its framebuffer, without the window's composition.
  clock.restart();
  for (int i = 0; i < steps; ++i) {
    controller.step();
    (void)window.view().grabFramebuffer();
  }
  perGrab = seconds(clock);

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
      "\"steps_per_s_with_redraw\": %.1f, \"steps_per_s_with_redraw_following\": %.1f, "
      "\"following_cache_redraws\": %ld, \"steps_per_s_with_view_grab\": %.1f, "
      "\"play_steps_per_s\": %.0f, \"play_frames_per_s\": %.1f, \"seek_half_back_s\": %.4f, "
      "\"seek_forward_s\": %.4f, \"back_one_s\": %.4f, \"snapshots\": %d}\n",
      controller.operation().mesh().numTriangles(), h, window.view().width(),
      window.view().height(), fastForward, stepOnly, renderOnly, steps / perRedraw,
      steps / perFollowedRedraw, followRedraws, steps / perGrab,
      static_cast<double>(playSteps) / played, playFrames / played, seekHalf, seekForward, back,
      controller.timeline().snapshotCount());
  if (profile) std::printf("%s\n", frameProfile.c_str());
  return 0;
}
