// The Improve dock: each operation run from its step controls raises the histogram, Apply makes
// it one undoable command, and undo gives back the very mesh it started from; stepping, playing
// and running end where a batch run of the same operation ends; the run steps back and scrubs,
// and the view draws the run's mesh, updated step by step, exactly as the operation has it.
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <QAction>
#include <QCheckBox>
#include <QDockWidget>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QSlider>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include "core/improve/improvement.h"
#include "core/mesh/verify_topology.h"
#include "core/quality/triangle_quality.h"
#include "support/image_compare.h"
#include "support/test_meshes.h"
#include "ui/document/document.h"
#include "ui/layers/mesh_layer.h"
#include "ui/main_window.h"
#include "ui/panels/before_after_histogram.h"
#include "ui/stepper/improve_display.h"
#include "ui/stepper/improve_overlay_layer.h"
#include "ui/stepper/improve_panel.h"
#include "ui/stepper/step_controller.h"
#include "ui/stepper/step_panel.h"
#include "ui/stepper/stepper.h"
#include "ui/view/vtk_view.h"

using namespace fm;
using namespace fm::ui;

namespace {

TriMesh jitteredGrid(int n, std::uint32_t seed) {
  TriMesh mesh = test::structuredRectangle(n, n);
  test::jitterInterior(mesh, 0.45, seed);
  mesh.buildAdjacency();
  return mesh;
}

std::shared_ptr<const TriMesh> jitteredMesh(std::uint32_t seed) {
  return std::make_shared<const TriMesh>(jitteredGrid(14, seed));
}

// The histogram of a mesh over the bins of another.
QualityHistogram histogramLike(const TriMesh& mesh, const QualityHistogram& bins) {
  return qualityHistogram(qualityValues(mesh, Metric::RadiusRatio), Metric::RadiusRatio,
                          bins.bins(), std::make_pair(bins.lo, bins.hi));
}

bool sameMesh(const TriMesh& a, const TriMesh& b) {
  return a.points == b.points && a.triangles == b.triangles;
}

// Presses one of the dock's step controls (an action shown as a button); the test fails if
// there is none or it is disabled.
void press(ImprovePanel& panel, const char* name) {
  auto* a = panel.findChild<QAction*>(name);
  QVERIFY2(a, name);
  QVERIFY2(a->isEnabled(), name);
  a->trigger();
}

// Runs the open run (opening one) to its end and applies it.
void runAndApply(ImprovePanel& panel) {
  press(panel, "improveRunToEnd");
  QTRY_VERIFY_WITH_TIMEOUT(panel.controller().done(), 30000);
  press(panel, "improveApply");
  QVERIFY(!panel.isOpen());
}

const TriMesh& runMesh(ImprovePanel& panel) {
  return panel.controller().operation().mesh();
}

// The mesh layer's drawn points, triangles and colours are the mesh's, exactly.
QString drawnDifference(const MeshLayer& layer, const TriMesh& mesh) {
  vtkPolyData* faces = layer.drawnFaces();
  if (faces->GetNumberOfPoints() != mesh.numPoints())
    return QString("%1 points drawn, %2 in the mesh")
        .arg(faces->GetNumberOfPoints())
        .arg(mesh.numPoints());
  if (faces->GetNumberOfPolys() != mesh.numTriangles())
    return QString("%1 triangles drawn, %2 in the mesh")
        .arg(faces->GetNumberOfPolys())
        .arg(mesh.numTriangles());
  for (int v = 0; v < mesh.numPoints(); ++v) {
    double p[3];
    faces->GetPoint(v, p);
    if (p[0] != mesh.point(v).x() || p[1] != mesh.point(v).y())
      return QString("point %1 is drawn at (%2, %3), not where it is").arg(v).arg(p[0]).arg(p[1]);
  }
  vtkCellArray* polys = faces->GetPolys();
  vtkDataArray* values = faces->GetCellData()->GetScalars();
  for (int t = 0; t < mesh.numTriangles(); ++t) {
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    polys->GetCellAtId(t, n, ids);
    const Triangle& tri = mesh.triangle(t);
    if (n != 3 || ids[0] != tri[0] || ids[1] != tri[1] || ids[2] != tri[2])
      return QString("triangle %1 is drawn with other corners").arg(t);
    const auto rho =
        static_cast<float>(radiusRatio(mesh.point(tri[0]), mesh.point(tri[1]), mesh.point(tri[2])));
    if (static_cast<float>(values->GetTuple1(t)) != rho)
      return QString("triangle %1 is coloured for another shape").arg(t);
  }
  return {};
}

#define VERIFY_DRAWN(layer, mesh)                         \
  do {                                                    \
    const QString problem = drawnDifference(layer, mesh); \
    QVERIFY2(problem.isEmpty(), qPrintable(problem));     \
  } while (false)

}  // namespace

class TestImprovePanel : public QObject {
  Q_OBJECT

 private:
  Document document_;
  std::shared_ptr<const TriMesh> original_;

  // An editor window showing the document's mesh, as a user would see it.
  static std::unique_ptr<MainWindow> editorOn(std::shared_ptr<const TriMesh> mesh) {
    auto window = std::make_unique<MainWindow>(false);
    window->setInteractive(false);
    window->resize(1400, 900);
    window->show();
    if (!QTest::qWaitForWindowExposed(window.get())) return nullptr;
    Domain domain = test::domainOf(*mesh);
    window->document().reset(std::move(domain), std::move(mesh), MeshOptions{}, QString());
    window->view().fitToData();
    window->findChild<QDockWidget*>("improveDock")->raise();
    return window;
  }

 private slots:
  void init() {
    original_ = jitteredMesh(11);
    document_.reset(Domain{}, original_, MeshOptions{}, QString());
  }

  void runRaisesTheHistogramAndUndoRestoresTheExactMesh_data() {
    QTest::addColumn<QString>("operation");
    for (const char* op :
         {"smart", "weighted", "optimize", "spring", "delaunay", "maxmin", "minmax", "cleanup"})
      QTest::newRow(op) << QString(op);
  }
  void runRaisesTheHistogramAndUndoRestoresTheExactMesh() {
    QFETCH(QString, operation);
    ImprovePanel panel(document_);
    panel.setOperation(operation);
    QVERIFY(!panel.histogram().before());
    const QualityHistogram original = panel.histogram().after();
    QCOMPARE(original.counts, histogramLike(*original_, original).counts);
    QCOMPARE(original.hi, 1.0);
    QVERIFY(original.lo <= measureQuality(*original_).minRadiusRatio);

    runAndApply(panel);
    QCOMPARE(document_.undoStack()->count(), 1);
    const std::shared_ptr<const TriMesh> improved = document_.mesh();
    QVERIFY(!sameMesh(*improved, *original_));
    const TopologyReport topology = verifyTopology(*improved, test::domainOf(*original_));
    QVERIFY2(topology.ok(), topology.summary().c_str());

    // The histogram overlays the mesh before the run and the mesh now, and they differ.
    QVERIFY(panel.histogram().before());
    QCOMPARE(panel.histogram().before()->counts, original.counts);
    QCOMPARE(panel.histogram().after().counts, histogramLike(*improved, original).counts);
    QVERIFY(panel.histogram().after().counts != original.counts);
    const ImproveReport report = *panel.report();
    QVERIFY2(report.after.meanRadiusRatio > report.before.meanRadiusRatio,
             qPrintable(QString("%1 -> %2")
                            .arg(report.before.meanRadiusRatio)
                            .arg(report.after.meanRadiusRatio)));
    QCOMPARE(report.after.inverted, 0);

    document_.undoStack()->undo();
    QCOMPARE(document_.mesh(), original_);
    QVERIFY(sameMesh(*document_.mesh(), *jitteredMesh(11)));
    QVERIFY(!panel.histogram().before());
    QCOMPARE(panel.histogram().after().counts, original.counts);
    document_.undoStack()->redo();
    QCOMPARE(document_.mesh(), improved);
  }

  void stepsOneAtATimeAndApplyMakesOneCommand() {
    ImprovePanel panel(document_);
    panel.setOperation("smart");
    press(panel, "improveStep");
    QVERIFY(panel.isOpen());
    QCOMPARE(panel.report()->steps, std::int64_t(1));
    QCOMPARE(document_.undoStack()->count(), 0);
    // The run has a mesh of its own; the document keeps the one it started from.
    QCOMPARE(document_.mesh(), original_);
    int moved = 0;
    for (int v = 0; v < original_->numPoints(); ++v)
      moved += runMesh(panel).point(v) != original_->point(v);
    QCOMPARE(moved, static_cast<int>(panel.report()->counts.moves));
    QVERIFY(moved <= 1);
    for (int i = 0; i < 9; ++i) press(panel, "improveStep");
    QCOMPARE(panel.report()->steps, std::int64_t(10));
    const TriMesh tenSteps = runMesh(panel);

    press(panel, "improveApply");
    QVERIFY(!panel.isOpen());
    QCOMPARE(document_.undoStack()->count(), 1);
    QCOMPARE(panel.report()->steps, std::int64_t(10));
    QVERIFY(sameMesh(*document_.mesh(), tenSteps));
    document_.undoStack()->undo();
    QCOMPARE(document_.mesh(), original_);
  }

  void stepsBackAndScrubs() {
    ImprovePanel panel(document_);
    panel.setOperation("optimize");
    // The mesh after each step of a run, stepping forwards.
    std::vector<TriMesh> after{*original_};
    for (int i = 0; i < 40; ++i) {
      press(panel, "improveStep");
      after.push_back(runMesh(panel));
    }
    QCOMPARE(panel.controller().position(), std::int64_t(40));
    press(panel, "improveBack");
    QCOMPARE(panel.controller().position(), std::int64_t(39));
    QVERIFY(sameMesh(runMesh(panel), after[39]));
    QCOMPARE(panel.report()->steps, std::int64_t(39));

    QSlider* timeline = panel.controls().timeline();
    QVERIFY(timeline->isEnabled());
    QCOMPARE(timeline->maximum(), 40);
    QCOMPARE(timeline->value(), 39);
    for (int k : {10, 33, 0, 40, 21}) {
      timeline->setValue(k);
      QCOMPARE(panel.controller().position(), std::int64_t(k));
      QVERIFY2(sameMesh(runMesh(panel), after[static_cast<size_t>(k)]),
               qPrintable(QString("scrubbed to step %1").arg(k)));
    }
    press(panel, "improveReset");
    QCOMPARE(panel.controller().position(), std::int64_t(0));
    QVERIFY(sameMesh(runMesh(panel), *original_));
    QVERIFY(!panel.findChild<QAction*>("improveBack")->isEnabled());
    // Forward again from the start: the same steps.
    for (int i = 0; i < 12; ++i) press(panel, "improveStep");
    QVERIFY(sameMesh(runMesh(panel), after[12]));

    // Applied at its start, a run closes and leaves the mesh as it was.
    press(panel, "improveReset");
    press(panel, "improveApply");
    QVERIFY(!panel.isOpen());
    QCOMPARE(document_.mesh(), original_);
    QCOMPARE(document_.undoStack()->count(), 0);
  }

  void playEndsWhereABatchRunEnds() {
    ImprovePanel panel(document_);
    panel.setOperation("optimize");
    panel.setIterations(2);
    panel.setSpeed(2000);
    press(panel, "improvePlay");
    QVERIFY(panel.isPlaying());
    QTRY_VERIFY(panel.report()->steps > 40);
    QVERIFY(panel.isOpen());
    QVERIFY(!sameMesh(runMesh(panel), *original_));  // the run goes on as it plays
    QCOMPARE(document_.undoStack()->count(), 0);
    QTRY_VERIFY_WITH_TIMEOUT(panel.controller().done(), 30000);
    QVERIFY(!panel.isPlaying());
    QVERIFY(panel.isOpen());  // the end stays open: back and the timeline still work
    press(panel, "improveApply");
    QCOMPARE(document_.undoStack()->count(), 1);

    TriMesh batch = *original_;
    improveMesh(batch, panel.plan());
    QVERIFY(sameMesh(*document_.mesh(), batch));
  }

  void pausedPlayGoesOnToTheEnd() {
    ImprovePanel panel(document_);
    panel.setOperation("delaunay");
    panel.setSpeed(20);
    press(panel, "improvePlay");
    QTRY_VERIFY(panel.report()->steps >= 2);
    press(panel, "improvePlay");  // pause
    QVERIFY(!panel.isPlaying());
    QVERIFY(panel.isOpen());
    runAndApply(panel);
    QCOMPARE(document_.undoStack()->count(), 1);
    TriMesh batch = *original_;
    improveMesh(batch, panel.plan());
    QVERIFY(sameMesh(*document_.mesh(), batch));
  }

  void anotherMeshEndsTheRunWithoutACommand() {
    ImprovePanel panel(document_);
    panel.setOperation("smart");
    press(panel, "improveStep");
    QVERIFY(panel.isOpen());
    const auto other = jitteredMesh(12);
    document_.setMesh(other);
    QVERIFY(!panel.isOpen());
    QCOMPARE(document_.mesh(), other);
    QCOMPARE(document_.undoStack()->count(), 0);
    QVERIFY(!panel.histogram().before());
    QCOMPARE(panel.histogram().after().counts,
             histogramLike(*other, panel.histogram().after()).counts);
  }

  void optionsSurviveARestart() {
    QTemporaryDir dir;
    QSettings settings(dir.filePath("improve.ini"), QSettings::IniFormat);
    {
      ImprovePanel panel(document_);
      panel.setOperation("cleanup");
      panel.setIterations(7);
      panel.setSpeed(123);
      panel.findChild<QCheckBox*>("improveValence3")->setChecked(false);
      panel.writeSettings(settings);
    }
    ImprovePanel restored(document_);
    QCOMPARE(restored.plan().stages.size(), size_t(1));
    QVERIFY(std::holds_alternative<SmoothingOptions>(restored.plan().stages.front()));
    restored.readSettings(settings);
    const auto* cleanup = std::get_if<CleanupOptions>(&restored.plan().stages.front());
    QVERIFY(cleanup);
    QVERIFY(!cleanup->removeValence3);
    QVERIFY(cleanup->collapseTinyEdges);
    restored.setOperation("smart");
    QCOMPARE(std::get<SmoothingOptions>(restored.plan().stages.front()).iterations, 7);
    // The speed slider has a thousand steps from 1 to 5000 steps per second.
    QVERIFY(std::abs(restored.controller().speed() - 123) < 1.0);
  }

  void withoutAMeshNothingStarts() {
    document_.reset(Domain{}, nullptr, MeshOptions{}, QString());
    ImprovePanel panel(document_);
    for (const char* name : {"improveStep", "improvePlay", "improveRunToEnd", "improveBack"})
      QVERIFY2(!panel.findChild<QAction*>(name)->isEnabled(), name);
    QVERIFY(!panel.findChild<QAction*>("improveApply")->isEnabled());
    panel.runToEnd();
    QVERIFY(!panel.isOpen());
  }

  void theViewDrawsTheRunStepByStep_data() {
    QTest::addColumn<QString>("operation");
    QTest::newRow("smart") << QString("smart");
    QTest::newRow("delaunay") << QString("delaunay");
    QTest::newRow("cleanup") << QString("cleanup");
  }
  void theViewDrawsTheRunStepByStep() {
    // The cleanup collapses, removes and renumbers: a mesh with work for it.
    QFETCH(QString, operation);
    const auto start = std::make_shared<const TriMesh>(
        operation == "cleanup" ? test::crowdedMesh(4) : jitteredGrid(40, 13));
    const std::unique_ptr<MainWindow> window = editorOn(start);
    QVERIFY(window);
    ImprovePanel& panel = window->improvePanel();
    ImproveDisplay& display = window->improveDisplay();
    MeshLayer& layer = window->meshLayer();
    panel.setOperation(operation);

    press(panel, "improveStep");
    const long rebuilds = display.rebuilds();
    QCOMPARE(layer.mesh(), &runMesh(panel));
    VERIFY_DRAWN(layer, runMesh(panel));
    // Steps one by one and in frames of many: each frame tells the layer what changed.
    for (int i = 0; i < 30; ++i) {
      press(panel, "improveStep");
      VERIFY_DRAWN(layer, runMesh(panel));
      const StepEvent& last = panel.controller().lastEvent();
      if (const auto* move = std::get_if<VertexMove>(&last))
        QCOMPARE(display.overlay().markedPoint(),
                 std::optional(move->accepted ? move->to : move->from));
      if (const auto* flip = std::get_if<EdgeFlip>(&last))
        QCOMPARE(display.overlay().markedEdge(), std::optional(std::pair{flip->c, flip->d}));
    }
    // Frames of many steps (as playing makes them, but as many on a loaded machine), none of
    // which changes half of the small mesh (that frame would draw it whole).
    const int perFrame = operation == "cleanup" ? 8 : 40;
    for (int i = 0; i < 5 && !panel.controller().done(); ++i) {
      panel.controller().stepMany(perFrame);
      VERIFY_DRAWN(layer, runMesh(panel));
    }
    QCOMPARE(display.rebuilds(), rebuilds);
    QVERIFY(display.updates() > 20);
    if (operation == "cleanup") {
      QVERIFY(runMesh(panel).numTriangles() < start->numTriangles());
      QVERIFY(runMesh(panel).numPoints() < start->numPoints());
    }

    // Seeking redraws from the run's mesh at the step sought; stepping on is incremental again.
    const std::int64_t reached = panel.controller().position();
    for (std::int64_t k : {reached / 2, std::int64_t(3), reached - 1}) {
      panel.controls().timeline()->setValue(static_cast<int>(k));
      QCOMPARE(panel.controller().position(), k);
      VERIFY_DRAWN(layer, runMesh(panel));
    }
    press(panel, "improveBack");
    VERIFY_DRAWN(layer, runMesh(panel));
    const long afterSeeks = display.rebuilds();
    for (int i = 0; i < 5 && !panel.controller().done(); ++i) {
      press(panel, "improveStep");
      VERIFY_DRAWN(layer, runMesh(panel));
    }
    QCOMPARE(display.rebuilds(), afterSeeks);

    // A run to the end draws the mesh whole a few times a second, and its end when it stops.
    if (!panel.controller().done()) press(panel, "improveRunToEnd");
    QTRY_VERIFY_WITH_TIMEOUT(panel.controller().done() && !panel.controller().running(), 30000);
    VERIFY_DRAWN(layer, runMesh(panel));

    // Applied, the document has the run's mesh and the layer draws it.
    const TriMesh shown = runMesh(panel);
    press(panel, "improveApply");
    QVERIFY(sameMesh(*window->document().mesh(), shown));
    QCOMPARE(layer.mesh(), window->document().mesh().get());
    VERIFY_DRAWN(layer, shown);
    QVERIFY(!display.overlay().markedPoint() && !display.overlay().markedEdge());
  }

  void framesOfARunMatchAFullRedraw_data() { theViewDrawsTheRunStepByStep_data(); }
  void framesOfARunMatchAFullRedraw() {
    QFETCH(QString, operation);
    const std::unique_ptr<MainWindow> window =
        editorOn(operation == "cleanup" ? std::make_shared<const TriMesh>(test::crowdedMesh(4))
                                        : jitteredMesh(14));
    QVERIFY(window);
    ImprovePanel& panel = window->improvePanel();
    VtkView& view = window->view();
    panel.setOperation(operation);
    press(panel, "improveStep");
    // Draws the mesh into the cache (the colour bar's text settles in the first frames).
    for (int i = 0; i < 3; ++i) {
      view.setMoving();
      (void)view.grabFramebuffer();
    }
    const long redraws = view.sceneCache().cacheRedraws();
    for (int i = 0; i < 25 && !panel.controller().done(); ++i) {
      press(panel, "improveStep");
      view.setMoving();  // a slow machine may have settled the view between two steps
      (void)view.grabFramebuffer();
    }
    // Every step was drawn over the cached mesh: only the triangles it changed were drawn.
    QCOMPARE(view.sceneCache().cacheRedraws(), redraws);
    window->improveDisplay().overlay().setVisible(false);
    view.setMoving();
    const QImage quick = view.grabFramebuffer();
    QCoreApplication::processEvents();  // the event loop runs before the view settles
    view.settle();
    const QImage still = view.grabFramebuffer();
    // The same mesh drawn whole (a new mesh redraws the cache).
    const long beforeWhole = view.sceneCache().cacheRedraws();
    window->meshLayer().rebuildFrom(runMesh(panel));
    view.setMoving();
    const QImage quickWhole = view.grabFramebuffer();
    QCOMPARE(view.sceneCache().cacheRedraws(), beforeWhole + 1);
    view.settle();
    const QImage stillWhole = view.grabFramebuffer();
    // A changed triangle covers the region of the ones it replaced; the ends of the old edges
    // may leave a stray pixel or two where they met another edge.
    const test::ImageDifference d = test::compareImages(quick, quickWhole);
    QVERIFY2(
        d.differingFraction < 1e-4,
        qPrintable(
            QString("%1% of pixels differ, mean %2").arg(100 * d.differingFraction).arg(d.mean)));
    // The full-quality picture after the run's frames is the one of the mesh drawn whole.
    const test::ImageDifference s = test::compareImages(still, stillWhole);
    QVERIFY2(
        s.mean == 0.0,
        qPrintable(
            QString("%1% of pixels differ, mean %2").arg(100 * s.differingFraction).arg(s.mean)));
    window->improveDisplay().overlay().setVisible(true);
  }

  void oneUndoStepUndoesTheWholeRun() {
    const std::unique_ptr<MainWindow> window =
        editorOn(std::make_shared<const TriMesh>(jitteredGrid(40, 15)));
    QVERIFY(window);
    Document& document = window->document();
    const std::shared_ptr<const TriMesh> before = document.mesh();
    const int commands = document.undoStack()->count();
    ImprovePanel& panel = window->improvePanel();
    panel.setOperation("spring");
    for (int i = 0; i < 20; ++i) press(panel, "improveStep");
    panel.controls().timeline()->setValue(5);
    panel.setSpeed(5000);
    press(panel, "improvePlay");
    QTRY_VERIFY(panel.controller().position() > 300);
    press(panel, "improvePlay");  // pause
    QVERIFY(!panel.isPlaying());
    press(panel, "improveBack");
    const TriMesh kept = runMesh(panel);
    press(panel, "improveApply");
    QCOMPARE(document.undoStack()->count(), commands + 1);
    QVERIFY(sameMesh(*document.mesh(), kept));
    window->action("actionUndo")->trigger();
    QCOMPARE(document.mesh(), before);
    QCOMPARE(window->meshLayer().mesh(), before.get());
    VERIFY_DRAWN(window->meshLayer(), *before);
    window->action("actionRedo")->trigger();
    QVERIFY(sameMesh(*document.mesh(), kept));
  }

  void frontSteppingAndAnImprovementRunTakeTurns() {
    // The view shows one of them: front stepping applies the open run, and a run ends the
    // front's session.
    MainWindow window(false);
    window.setInteractive(false);
    window.resize(1400, 900);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.openFile(FRONTMESH_SAMPLES "/square_circle_hole.poly"));
    QVERIFY(window.meshNow());
    const int commands = window.document().undoStack()->count();
    ImprovePanel& panel = window.improvePanel();
    panel.setOperation("smart");
    for (int i = 0; i < 5; ++i) press(panel, "improveStep");
    const TriMesh stepped = runMesh(panel);

    QVERIFY(window.stepper().startFromDocument());
    QVERIFY(window.stepper().controller().active());
    QVERIFY(!panel.isOpen());
    QCOMPARE(window.document().undoStack()->count(), commands + 1);
    QVERIFY(sameMesh(*window.document().mesh(), stepped));
    window.stepper().controller().stepMany(10);
    QCOMPARE(window.meshLayer().mesh(), &window.stepper().controller().operation().mesh());

    press(panel, "improveStep");
    QVERIFY(panel.isOpen());
    QVERIFY(!window.stepper().controller().active());
    QCOMPARE(window.meshLayer().mesh(), &runMesh(panel));
    VERIFY_DRAWN(window.meshLayer(), runMesh(panel));
  }

  void improvesAMeshedSampleInTheEditor() {
    // As a user would: open a sample, mesh it without the cleanup, improve it, undo.
    MainWindow window(false);
    window.setInteractive(false);
    window.resize(1400, 900);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.openFile(FRONTMESH_SAMPLES "/square_circle_hole.poly"));
    MeshOptions options = window.document().options();
    options.cleanup = false;
    window.document().setOptions(options);
    QVERIFY(window.meshNow());
    const std::shared_ptr<const TriMesh> raw = window.document().mesh();
    QVERIFY(raw && raw->numTriangles() > 1000);
    const int commands = window.document().undoStack()->count();

    auto* dock = window.findChild<QDockWidget*>("improveDock");
    QVERIFY(dock);
    dock->raise();
    ImprovePanel& panel = window.improvePanel();
    panel.setOperation("optimize");
    runAndApply(panel);
    QCOMPARE(window.document().undoStack()->count(), commands + 1);
    const ImproveReport report = *panel.report();
    QVERIFY(report.after.minRadiusRatio > report.before.minRadiusRatio);
    QVERIFY(report.after.meanRadiusRatio > report.before.meanRadiusRatio);
    const TopologyReport topology =
        verifyTopology(*window.document().mesh(), *window.document().meshSource());
    QVERIFY2(topology.ok(), topology.summary().c_str());
    QTest::qWait(100);  // the layout follows the new report texts
    const QString path = QDir::temp().filePath("frontmesh_improve_window.png");
    QVERIFY(window.windowImage().save(path));
    qInfo("editor with the improve dock: %s", qPrintable(path));

    window.action("actionUndo")->trigger();
    QCOMPARE(window.document().mesh(), raw);
  }

  void theDockFitsTheWindow_data() {
    QTest::addColumn<QSize>("size");
    QTest::newRow("1600x1000") << QSize(1600, 1000);
    QTest::newRow("1400x900") << QSize(1400, 900);
    QTest::newRow("1024x700") << QSize(1024, 700);
  }
  void theDockFitsTheWindow() {
    // A run in the middle, in the default layout: the dock needs no horizontal scrolling, its
    // controls are inside its width, and the editor's window image is written for a person.
    QFETCH(QSize, size);
    MainWindow window(false);
    window.setInteractive(false);
    window.resize(size);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.openFile(FRONTMESH_SAMPLES "/square_circle_hole.poly"));
    MeshOptions options = window.document().options();
    options.cleanup = false;
    window.document().setOptions(options);
    QVERIFY(window.meshNow());
    auto* dock = window.findChild<QDockWidget*>("improveDock");
    dock->raise();
    ImprovePanel& panel = window.improvePanel();
    panel.setOperation("smart");
    for (int i = 0; i < 300; ++i) press(panel, "improveStep");
    QTest::qWait(200);
    auto* scroll = qobject_cast<QScrollArea*>(dock->widget());
    QVERIFY(scroll);
    QVERIFY2(!scroll->horizontalScrollBar()->isVisible(),
             qPrintable(QString("content %1 px wide in %2")
                            .arg(panel.minimumSizeHint().width())
                            .arg(scroll->viewport()->width())));
    for (QWidget* w : panel.findChildren<QWidget*>()) {
      if (!w->isVisible()) continue;
      const QRect r(w->mapTo(&panel, QPoint(0, 0)), w->size());
      QVERIFY2(r.right() < panel.width(),
               qPrintable(w->objectName() + " " + w->metaObject()->className()));
    }
    const QString path = QDir::temp().filePath(
        QString("frontmesh_improve_%1x%2.png").arg(size.width()).arg(size.height()));
    QVERIFY(window.windowImage().save(path));
    qInfo("%s", qPrintable(path));
  }

  void screenshot() {
    ImprovePanel panel(document_);
    panel.setOperation("optimize");
    panel.resize(340, 620);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    panel.runToEnd();
    QTRY_VERIFY_WITH_TIMEOUT(panel.controller().done(), 30000);
    QTest::qWait(100);
    const QString path = QDir::temp().filePath("frontmesh_improve_panel.png");
    QVERIFY(panel.grab().save(path));
    qInfo("improve dock: %s", qPrintable(path));
    panel.apply();
  }
};

QTEST_MAIN(TestImprovePanel)
#include "test_improve_panel.moc"
