// The editor on a large mesh, in the real window: the unit square minus a circle of radius 0.25
// at a uniform size giving about N triangles (1M by default), written once as .msh and .ele
// into a work folder (kept, so that later runs skip the meshing). Times, the median of several
// runs each, opening each file (read to the first rendered frame), the Quality dock's refresh
// (its histogram, summary and worst list), its worst list alone, a change of the metric and of
// the mesh's colouring (each to its rendered frame), and the core's parts of the refresh; prints
// one table with the machine's load before and after. Run under xvfb-run; llvmpipe renders on
// the CPU.
//
//   bench_editor [--triangles N] [--runs R] [--size WxH] [--work DIR] [--only TEXT]
//
// --only times only the rows whose name holds TEXT (the mesh is still opened first): for
// profiling one of them, e.g. under perf record.
#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QWindow>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "bench/ui/frame_timer.h"
#include "core/io/file_io.h"
#include "core/pipeline/mesh_pipeline.h"
#include "core/quality/quality_stats.h"
#include "support/test_domains.h"
#include "ui/document/autosave.h"
#include "ui/document/document.h"
#include "ui/document/document_io.h"
#include "ui/layers/mesh_layer.h"
#include "ui/main_window.h"
#include "ui/panels/quality_panel.h"
#include "ui/style/quality_colours.h"
#include "ui/style/theme.h"
#include "ui/view/vtk_surface_format.h"
#include "ui/view/vtk_view.h"

namespace {

using fm::bench::FrameTimer;
using fm::bench::median;

std::string load() {
  std::FILE* f = std::fopen("/proc/loadavg", "r");
  char buffer[64] = "?";
  if (f) {
    if (!std::fgets(buffer, sizeof buffer, f)) buffer[0] = '\0';
    std::fclose(f);
  }
  std::string s(buffer);
  while (!s.empty() && s.back() == '\n') s.pop_back();
  return s;
}

// The median of `runs` timings of `work` (ms), each after `before` (untimed).
double medianMs(int runs, const std::function<void()>& work,
                const std::function<void()>& before = {}) {
  std::vector<double> ms;
  QElapsedTimer clock;
  for (int i = 0; i < runs; ++i) {
    if (before) before();
    clock.restart();
    work();
    ms.push_back(static_cast<double>(clock.nsecsElapsed()) * 1e-6);
  }
  return median(ms);
}

struct Row {
  std::string what;
  double ms;
  double targetMs;  // 0: none (a part of a row above)
};

// The mesh files, made once: .msh and the .node/.ele pair.
bool makeFiles(const QString& base, double h, long triangles) {
  if (QFileInfo::exists(base + ".msh") && QFileInfo::exists(base + ".ele")) return true;
  std::fprintf(stderr, "bench_editor: meshing about %ld triangles into %s.{msh,ele}\n", triangles,
               qPrintable(base));
  fm::MeshOptions options;
  options.size.automatic = false;
  options.size.h = h;
  fm::Project project;
  project.domain = fm::test::squareMinusCircle(h);
  fm::MeshResult result = fm::meshDomain(project.domain, options);
  if (!result.ok()) {
    std::fprintf(stderr, "bench_editor: meshing failed\n");
    return false;
  }
  project.mesh = std::move(result.mesh);
  project.options = options;
  fm::writeFile((base + ".msh").toStdString(), project);
  fm::writeFile((base + ".ele").toStdString(), project);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  fm::ui::useVtkSurfaceFormat();
  QApplication app(argc, argv);
  fm::ui::applyLightTheme(app);

  long triangles = 1000000;
  int runs = 5;
  int width = 1600, height = 1000;
  QString work = QDir::temp().filePath("frontmesh-bench-editor");
  std::string only;
  for (int i = 1; i < argc; ++i) {
    const bool value = i + 1 < argc;
    if (value && !std::strcmp(argv[i], "--triangles"))
      triangles = std::stol(argv[++i]);
    else if (value && !std::strcmp(argv[i], "--runs"))
      runs = std::max(1, std::stoi(argv[++i]));
    else if (value && !std::strcmp(argv[i], "--size"))
      std::sscanf(argv[++i], "%dx%d", &width, &height);
    else if (value && !std::strcmp(argv[i], "--work"))
      work = QString::fromLocal8Bit(argv[++i]);
    else if (value && !std::strcmp(argv[i], "--only"))
      only = argv[++i];
    else {
      std::fprintf(stderr,
                   "usage: bench_editor [--triangles N] [--runs R] [--size WxH] [--work DIR] "
                   "[--only TEXT]\n");
      return 2;
    }
  }
  const std::string loadBefore = load();
  const double area = 1.0 - std::numbers::pi * 0.0625;
  // A uniform mesh of equilateral triangles of side h has area / (0.433 h^2) of them.
  const double h = std::sqrt(area / (0.4330127 * static_cast<double>(triangles)));
  if (!QDir().mkpath(work)) {
    std::fprintf(stderr, "bench_editor: cannot make %s\n", qPrintable(work));
    return 1;
  }
  const QString base = QDir(work).filePath(QStringLiteral("square-circle-%1").arg(triangles));
  if (!makeFiles(base, h, triangles)) return 1;

  fm::ui::MainWindow window(false);
  window.setInteractive(false);
  window.resize(width, height);
  window.show();
  QElapsedTimer wait;
  wait.start();
  while (wait.elapsed() < 5000 && !(window.windowHandle() && window.windowHandle()->isExposed()))
    QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
  fm::ui::VtkView& view = window.view();
  fm::ui::QualityPanel& quality = window.qualityPanel();
  FrameTimer frames(view);
  FrameTimer chartFrames(quality.chartView());

  std::vector<Row> rows;
  // A row timed by `time` (ms), unless --only leaves it out.
  auto row = [&](const std::string& what, double targetMs, const std::function<double()>& time) {
    if (only.empty() || what.find(only) != std::string::npos)
      rows.push_back({what, time(), targetMs});
  };
  // The rows after the opening ones need a mesh.
  if (!only.empty()) {
    if (!window.openFile(base + ".msh")) return 1;
    frames.frame();
  }
  for (const char* suffix : {"msh", "ele"}) {
    const QString path = base + "." + suffix;
    row(std::string("open .") + suffix + " (read to first frame)", 1000, [&] {
      return medianMs(runs, [&] {
        if (!window.openFile(path)) std::exit(1);
        frames.frame();
      });
    });
    row(std::string("  the file read alone (loadFile)"), 0, [&] {
      return medianMs(runs, [&] {
        if (!fm::ui::loadFile(path).file) std::exit(1);
      });
    });
  }
  const fm::TriMesh& mesh = *window.document().mesh();
  const int shown = mesh.numTriangles();
  frames.frames(3);
  fm::bench::FrameProfile still;
  row("frame of the unchanged view", 0, [&] {
    still = frames.frames(runs);
    return still.frameMs;
  });
  row("  its Render() (VTK)", 0, [&] { return still.renderMs; });

  row("quality refresh (histogram, summary, worst list, chart frame)", 100, [&] {
    return medianMs(runs, [&] {
      quality.refresh();
      chartFrames.frame();
    });
  });
  const fm::Metric metric = quality.metric();
  std::vector<double> values = fm::qualityValues(mesh, metric);
  row("  qualityValues (core)", 0,
      [&] { return medianMs(runs, [&] { values = fm::qualityValues(mesh, metric); }); });
  row("  summarizeQuality (core)", 0, [&] {
    return medianMs(runs,
                    [&] { (void)fm::summarizeQuality(values, fm::defaultThreshold(metric)); });
  });
  row("  qualityHistogram (core)", 0, [&] {
    return medianMs(runs, [&] {
      (void)fm::qualityHistogram(values, metric, quality.bins(), fm::ui::metricRange(metric));
    });
  });
  int worst = quality.worstCount();
  row("worst-triangle list (20 rows)", 100, [&] {
    return medianMs(runs, [&] {
      // Alternating the count redoes the list each time.
      worst = worst == 20 ? 21 : 20;
      quality.setWorstCount(worst);
    });
  });

  bool minAngle = false;
  std::vector<double> metricRenders;
  row("metric change (dock, mesh colours, frame)", 100, [&] {
    return medianMs(runs, [&] {
      minAngle = !minAngle;
      quality.setMetric(minAngle ? fm::Metric::MinAngle : fm::Metric::RadiusRatio);
      metricRenders.push_back(frames.frame().renderMs);
    });
  });
  row("  its frame's Render() (VTK)", 0, [&] { return median(metricRenders); });
  // The mesh layer alone, out of step with the dock for a moment.
  fm::ui::MeshLayer& meshLayer = window.meshLayer();
  row("  the mesh layer's part (values, colours)", 0, [&] {
    return medianMs(runs, [&] {
      minAngle = !minAngle;
      meshLayer.setMetric(minAngle ? fm::Metric::MinAngle : fm::Metric::RadiusRatio);
    });
  });
  meshLayer.setMetric(quality.metric());
  if (quality.metric() != fm::Metric::RadiusRatio) quality.setMetric(fm::Metric::RadiusRatio);
  // As the Display dock's "Colour by" does.
  auto colourBy = [&](fm::ui::MeshLayer::Colouring c) { window.setColouring(c); };
  for (auto [c, name] :
       {std::pair{fm::ui::MeshLayer::Colouring::Flat, "colour by flat (to its frame)"},
        std::pair{fm::ui::MeshLayer::Colouring::Quality, "colour by quality (to its frame)"}}) {
    const auto other = c == fm::ui::MeshLayer::Colouring::Flat
                           ? fm::ui::MeshLayer::Colouring::Quality
                           : fm::ui::MeshLayer::Colouring::Flat;
    row(name, 100, [&] {
      return medianMs(
          runs,
          [&] {
            colourBy(c);
            frames.frame();
          },
          [&] {
            colourBy(other);
            frames.frame();
          });
    });
  }

  // The autosave of the modified document: what the UI thread spends, and the whole write.
  fm::ui::Autosave& autosave = window.autosave();
  const fm::MeshOptions saved = window.document().options();
  bool changed = false;
  auto modify = [&] {
    // An options change is a change the recovery file does not hold yet.
    changed = !changed;
    fm::MeshOptions options = saved;
    if (changed) options.size.h *= 1.01;
    window.document().setOptions(options);
  };
  row("autosave: the UI thread's part (snapshot, write started)", 100, [&] {
    return medianMs(
        runs, [&] { autosave.saveInBackground(); },
        [&] {
          autosave.waitForWrite();
          modify();
        });
  });
  autosave.waitForWrite();
  row("  the whole write, waited for (saveNow)", 0, [&] {
    return medianMs(
        runs, [&] { autosave.saveNow(); }, modify);
  });

  // The camera: a pan and a zoom each to its frame, then the view zoomed in until the triangles
  // are drawn as triangles (not as an image).
  bool left = false;
  row("pan by 8 px (to its frame)", 100, [&] {
    return medianMs(runs, [&] {
      left = !left;
      view.panByPixels(QPointF(left ? -8 : 8, 0));
      frames.frame();
    });
  });
  bool in = false;
  row("zoom by a wheel notch (to its frame)", 100, [&] {
    return medianMs(runs, [&] {
      in = !in;
      if (in)
        view.zoomIn();
      else
        view.zoomOut();
      frames.frame();
    });
  });
  view.fitToData();
  const double fitted = view.worldPerPixel();
  // Sides of 3 times the image's limit, as the mesh layer estimates them (h).
  const double zoom = 3.0 * fm::ui::MeshLayer::kMaxPixelsForImage * fitted / h;
  view.setView(view.viewCenter(), fitted / zoom);
  frames.frames(2);
  row("frame zoomed in until the triangles are drawn (sides of 6 px)", 0,
      [&] { return frames.frames(runs).frameMs; });
  row("  colour by flat there (to its frame)", 0, [&] {
    return medianMs(
        runs,
        [&] {
          colourBy(fm::ui::MeshLayer::Colouring::Flat);
          frames.frame();
        },
        [&] {
          colourBy(fm::ui::MeshLayer::Colouring::Quality);
          frames.frame();
        });
  });
  view.fitToData();

  std::printf("bench_editor: %d triangles (h %.6g), view %dx%d, median of %d runs\n", shown, h,
              view.width(), view.height(), runs);
  std::printf("load before: %s   after: %s\n", loadBefore.c_str(), load().c_str());
  std::printf("%-64s %10s %10s\n", "", "median ms", "target ms");
  for (const Row& r : rows) {
    if (r.targetMs > 0)
      std::printf("%-64s %10.1f %10.0f %s\n", r.what.c_str(), r.ms, r.targetMs,
                  r.ms <= r.targetMs ? "ok" : "OVER");
    else
      std::printf("%-64s %10.1f\n", r.what.c_str(), r.ms);
  }
  return 0;
}
