// frontmesh: the interactive editor.
//   frontmesh [FILE] [--mesh] [--steps N|end] [--algorithm af|dc] [--leaf-size N]
//             [--colour-by MODE] [--export OUT] [--screenshot PNG] [--size WxH] [--recover]
//             [--projection equirect|utm|utm:ZONE]
//   frontmesh FILE --compare A,B [--view-box X0,Y0,X1,Y1] [--screenshot PNG] [--size WxH]
// With --export or --screenshot it runs without a user: it does what was asked, prints any
// error to stderr and exits (0 ok, 1 failed, 2 usage).
#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QRegularExpression>
#include <QWindow>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string_view>
#include <vector>

#include "core/geometry/bbox.h"
#include "core/io/geojson_format.h"
#include "core/pipeline/mesh_options.h"
#include "ui/compare/compare_side.h"
#include "ui/compare/compare_window.h"
#include "ui/document/document.h"
#include "ui/main_window.h"
#include "ui/stepper/step_controller.h"
#include "ui/stepper/stepper.h"
#include "ui/style/theme.h"
#include "ui/view/vtk_surface_format.h"

namespace {

// The sample opened when no file is given: the installed copy beside the program (cmake
// --install), else the source tree's when the program runs from its build tree.
QString defaultSample() {
  const QDir exe(QCoreApplication::applicationDirPath());
  for (const QString& directory : {exe.filePath(QString::fromUtf8(FRONTMESH_SAMPLES_FROM_BIN)),
                                   QString::fromUtf8(FRONTMESH_SOURCE_SAMPLES)}) {
    const QString path = QDir(directory).filePath(QStringLiteral("plate_with_holes.poly"));
    if (QFileInfo::exists(path)) return QFileInfo(path).absoluteFilePath();
  }
  return {};
}

// Lets the window map, lay out and paint (its VTK views render on their first paint).
void settle(QWidget& window) {
  QElapsedTimer clock;
  clock.start();
  while (clock.elapsed() < 5000 && !(window.windowHandle() && window.windowHandle()->isExposed()))
    QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
  for (int i = 0; i < 5; ++i) QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
}

// Qt's xcb platform aborts when there is no display; --help and --version need none.
bool startsWithoutDisplay(int argc, char** argv) {
  if (!qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") || !qEnvironmentVariableIsEmpty("DISPLAY") ||
      !qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY"))
    return false;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg(argv[i]);
    if (arg == "-platform" || arg == "--platform") return false;  // Qt's own choice of platform
    if (arg == "-h" || arg == "--help" || arg == "--help-all" || arg == "-v" ||
        arg == "--version") {
      qputenv("QT_QPA_PLATFORM", "offscreen");
      return false;
    }
  }
  std::fprintf(stderr,
               "frontmesh: no display to open a window on (DISPLAY is not set); run it in a "
               "desktop session, or without one under xvfb-run, e.g. xvfb-run -a frontmesh FILE "
               "--screenshot out.png\n");
  return true;
}

int usage(const QString& message) {
  std::fprintf(stderr, "frontmesh: %s\nTry 'frontmesh --help'.\n",
               message.toLocal8Bit().constData());
  return 2;
}

// --compare: the compare view of the opened file's domain; with a screenshot, written and exit
// (1 when a side failed, its error on stderr).
int compare(fm::ui::MainWindow& window, const std::vector<fm::ui::CompareSideOptions>& sides,
            const fm::BBox& box, const QSize& size, bool headless, const QString& screenshot,
            QApplication& app) {
  auto* view = new fm::ui::CompareWindow(window.document(), &window);
  view->setSides(sides[0], sides[1]);
  view->showBox(box);
  view->resize(size.isValid() ? size : QSize(1280, 800));
  view->show();
  settle(*view);
  if (!headless) {
    view->meshBoth();
    return app.exec();
  }
  const bool ok = view->meshAndWait();
  for (int i = 0; i < 2; ++i)
    if (!view->side(i).mesh())
      std::fprintf(stderr, "frontmesh: --compare: %s: %s\n",
                   view->side(i).label().toLocal8Bit().constData(),
                   view->side(i).error().toLocal8Bit().constData());
  settle(*view);
  if (!view->exportImage(screenshot)) {
    std::fprintf(stderr, "frontmesh: %s: cannot write the screenshot\n",
                 screenshot.toLocal8Bit().constData());
    return 1;
  }
  return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  fm::ui::useVtkSurfaceFormat();

  if (startsWithoutDisplay(argc, argv)) return 1;
  QApplication app(argc, argv);
  QApplication::setApplicationName("FrontMesh");
  QApplication::setOrganizationName("FrontMesh");
  QApplication::setApplicationVersion("0.1.0");
  fm::ui::applyLightTheme(app);

  QCommandLineParser parser;
  parser.setApplicationDescription("FrontMesh: interactive 2D triangle mesh editor.");
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument(
      "FILE",
      "A domain, mesh, outline or project to open (.poly .node .ele .msh .fmproj .geojson .svg).",
      "[FILE]");
  const QCommandLineOption meshOption("mesh", "Mesh the file with the saved (or default) options.");
  const QCommandLineOption exportOption("export",
                                        "Write the mesh (or domain) to OUT, by extension "
                                        "(.vtu .msh .ele .poly .svg .png .fmproj), then exit.",
                                        "OUT");
  const QCommandLineOption screenshotOption("screenshot",
                                            "Render the whole window to PNG, then exit.", "PNG");
  const QCommandLineOption stepsOption(
      "steps",
      "Step the mesher N steps on the file's domain and show that step (end: the whole run): "
      "the advancing front one triangle a step, divide and conquer (--algorithm dc) one "
      "partition event a step.",
      "N");
  const QCommandLineOption sizeOption("size", "Window size, e.g. 1600x1000.", "WxH");
  const QCommandLineOption algorithmOption(
      "algorithm", "Mesh with this algorithm: af (advancing front) or dc (divide and conquer).",
      "NAME");
  const QCommandLineOption leafSizeOption(
      "leaf-size", "Divide and conquer: cut until a part should hold at most N triangles.", "N");
  const QCommandLineOption colourOption("colour-by",
                                        "Colour the mesh by quality, flat or partition.", "MODE");
  const QCommandLineOption recoverOption(
      "recover",
      "Recover the document autosaved by an editor that did not close properly, without asking "
      "(instead of FILE).");
  const QCommandLineOption compareOption(
      "compare",
      "Mesh the file with two meshers side by side (View > Compare): A,B among af, "
      "af-min-angle, dc, cdt, ruppert, hybrid; ruppert and af-min-angle take @DEGREES "
      "(default 30). With --screenshot, the compare view is the image.",
      "A,B");
  const QCommandLineOption viewBoxOption(
      "view-box", "With --compare: the world box both views show, e.g. -0.1,-0.3,1.1,0.3.",
      "X0,Y0,X1,Y1");
  const QCommandLineOption projectionOption(
      "projection",
      "How a .geojson FILE's lon/lat become km, without asking: equirect (about the centroid), "
      "utm (the centroid's zone) or utm:ZONE (as utm:33N).",
      "NAME");
  parser.addOptions({meshOption, stepsOption, exportOption, screenshotOption, sizeOption,
                     algorithmOption, leafSizeOption, colourOption, recoverOption, compareOption,
                     viewBoxOption, projectionOption});
  parser.process(app);

  const QStringList files = parser.positionalArguments();
  if (files.size() > 1) return usage("only one FILE can be opened");
  QSize size;
  if (parser.isSet(sizeOption)) {
    const auto match = QRegularExpression("^(\\d+)x(\\d+)$").match(parser.value(sizeOption));
    if (!match.hasMatch()) return usage("--size takes WxH, e.g. 1600x1000");
    size = QSize(match.captured(1).toInt(), match.captured(2).toInt());
    if (size.width() < 200 || size.height() < 150 || size.width() > 16384 || size.height() > 16384)
      return usage("--size must be between 200x150 and 16384x16384");
  }
  const bool headless = parser.isSet(exportOption) || parser.isSet(screenshotOption);
  if (parser.isSet(meshOption) && files.isEmpty()) return usage("--mesh needs a FILE");
  qlonglong steps = -1;
  if (parser.isSet(stepsOption)) {
    bool ok = false;
    const QString value = parser.value(stepsOption);
    steps = value == QLatin1String("end") ? std::numeric_limits<qlonglong>::max() / 2
                                          : value.toLongLong(&ok);
    if (value == QLatin1String("end")) ok = true;
    if (!ok || steps < 0) return usage("--steps takes a number of steps, 0 or more, or end");
    if (parser.isSet(meshOption)) return usage("--steps and --mesh cannot be combined");
  }
  std::optional<fm::Algorithm> algorithm;
  if (parser.isSet(algorithmOption)) {
    algorithm = fm::parseAlgorithm(parser.value(algorithmOption).toStdString());
    if (!algorithm) return usage("--algorithm takes af or dc");
  }
  double leafSize = 0.0;
  if (parser.isSet(leafSizeOption)) {
    bool ok = false;
    leafSize = parser.value(leafSizeOption).toDouble(&ok);
    if (!ok || !(leafSize >= 1.0)) return usage("--leaf-size takes a number of triangles >= 1");
  }
  std::optional<fm::ui::MeshLayer::Colouring> colouring;
  if (parser.isSet(colourOption)) {
    const QString mode = parser.value(colourOption);
    if (mode == "quality") colouring = fm::ui::MeshLayer::Colouring::Quality;
    if (mode == "flat") colouring = fm::ui::MeshLayer::Colouring::Flat;
    if (mode == "partition") colouring = fm::ui::MeshLayer::Colouring::Partition;
    if (!colouring) return usage("--colour-by takes quality, flat or partition");
  }

  fm::BBox viewBox;
  if (parser.isSet(viewBoxOption)) {
    if (!parser.isSet(compareOption)) return usage("--view-box goes with --compare");
    const QStringList parts = parser.value(viewBoxOption).split(QLatin1Char(','));
    std::vector<double> v;
    for (const QString& part : parts) {
      bool ok = false;
      v.push_back(part.toDouble(&ok));
      if (!ok || !std::isfinite(v.back())) v.clear();
      if (v.empty()) break;
    }
    if (v.size() != 4 || parts.size() != 4 || !(v[2] > v[0]) || !(v[3] > v[1]))
      return usage("--view-box takes X0,Y0,X1,Y1 with X1 > X0 and Y1 > Y0");
    viewBox.extend(fm::Vec2(v[0], v[1]));
    viewBox.extend(fm::Vec2(v[2], v[3]));
  }
  std::vector<fm::ui::CompareSideOptions> compareSides;
  if (parser.isSet(compareOption)) {
    const QStringList names = parser.value(compareOption).split(QLatin1Char(','));
    if (names.size() != 2) return usage("--compare takes two meshers, e.g. --compare af,ruppert");
    for (const QString& name : names) {
      QString error;
      const auto side = fm::ui::parseCompareSide(name, &error);
      if (!side) return usage("--compare: " + error);
      compareSides.push_back(*side);
    }
    if (files.isEmpty()) return usage("--compare needs a FILE");
    for (const QCommandLineOption* other :
         {&meshOption, &stepsOption, &exportOption, &algorithmOption, &leafSizeOption,
          &colourOption, &recoverOption})
      if (parser.isSet(*other))
        return usage(QString("--compare and --%1 cannot be combined").arg(other->names().front()));
  }

  std::optional<fm::GeoJsonOptions> projection;
  if (parser.isSet(projectionOption)) {
    fm::GeoJsonOptions options;
    std::string error;
    if (!fm::parseGeoProjection(parser.value(projectionOption).toStdString(), options, &error))
      return usage(QString("--projection: ") + QString::fromStdString(error));
    projection = options;
  }

  // Figures are made with the default layout, whatever the user's saved one is.
  fm::ui::MainWindow window(!parser.isSet(screenshotOption));
  window.setInteractive(!headless);
  if (projection) window.setGeoJsonProjection(*projection);
  if (size.isValid()) window.resize(size);
  window.show();
  settle(window);

  // After a crash: the autosaved document, offered to a user, taken when asked for.
  const bool recover = parser.isSet(recoverOption);
  const bool recovered = (recover || !headless) && window.recoverCrashedSession(!recover);
  if (recover && !recovered) {
    std::fprintf(stderr, "frontmesh: there is no autosaved document to recover\n");
    if (headless) return 1;
  }
  const QString file = files.isEmpty() ? defaultSample() : files.front();
  if (!recovered && !file.isEmpty() && !window.openFile(file) && headless) return 1;
  if (!compareSides.empty())
    return compare(window, compareSides, viewBox, size, headless, parser.value(screenshotOption),
                   app);
  if (algorithm || leafSize > 0) {
    fm::MeshOptions options = window.document().options();
    if (algorithm) options.algorithm = *algorithm;
    if (leafSize > 0) options.partition.leafTriangles = leafSize;
    window.document().setOptions(options);
  }
  if (parser.isSet(meshOption) && !window.meshNow() && headless) return 1;
  if (steps >= 0) {
    fm::ui::Stepper& stepper = window.stepper();
    if (!stepper.startFromDocument()) return headless ? 1 : app.exec();
    stepper.controller().seek(steps);
    if (stepper.controller().position() < steps && parser.value(stepsOption) != "end")
      std::fprintf(stderr, "frontmesh: the run ended after %lld steps\n",
                   static_cast<long long>(stepper.controller().position()));
  }
  // After the stepper, which shows a partition coloured by partition unless told otherwise.
  if (colouring) window.setColouring(*colouring);
  if (parser.isSet(exportOption) && !window.exportTo(parser.value(exportOption))) return 1;
  if (parser.isSet(screenshotOption)) {
    settle(window);
    const QString out = parser.value(screenshotOption);
    if (!window.windowImage().save(out, "PNG")) {
      std::fprintf(stderr, "frontmesh: %s: cannot write the screenshot\n",
                   out.toLocal8Bit().constData());
      return 1;
    }
  }
  if (headless) return 0;
  return app.exec();
}
