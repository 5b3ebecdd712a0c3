// The Improve dock: each operation run from its buttons raises the histogram, is one undoable
// command, and undo gives back the very mesh it started from; stepping and animating end where
// a batch run of the same operation ends.
#include <QAction>
#include <QCheckBox>
#include <QDockWidget>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include "core/improve/improvement.h"
#include "core/mesh/verify_topology.h"
#include "support/test_meshes.h"
#include "ui/document/document.h"
#include "ui/main_window.h"
#include "ui/panels/before_after_histogram.h"
#include "ui/panels/improve_panel.h"

using namespace fm;
using namespace fm::ui;

namespace {

std::shared_ptr<const TriMesh> jitteredMesh(std::uint32_t seed) {
  TriMesh mesh = test::structuredRectangle(14, 14);
  test::jitterInterior(mesh, 0.45, seed);
  mesh.buildAdjacency();
  return std::make_shared<const TriMesh>(std::move(mesh));
}

// The histogram of a mesh over the bins of another.
QualityHistogram histogramLike(const TriMesh& mesh, const QualityHistogram& bins) {
  return qualityHistogram(qualityValues(mesh, Metric::RadiusRatio), Metric::RadiusRatio,
                          bins.bins(), std::make_pair(bins.lo, bins.hi));
}

bool sameMesh(const TriMesh& a, const TriMesh& b) {
  return a.points == b.points && a.triangles == b.triangles;
}

void click(ImprovePanel& panel, const char* button) {
  auto* b = panel.findChild<QPushButton*>(button);
  QVERIFY2(b, button);
  QVERIFY2(b->isEnabled(), button);
  QTest::mouseClick(b, Qt::LeftButton);
}

}  // namespace

class TestImprovePanel : public QObject {
  Q_OBJECT

 private:
  Document document_;
  std::shared_ptr<const TriMesh> original_;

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

    click(panel, "improveRun");
    QTRY_VERIFY(!panel.isOpen());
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

  void stepsOneAtATimeAndStopMakesOneCommand() {
    ImprovePanel panel(document_);
    panel.setOperation("smart");
    click(panel, "improveStep");
    QVERIFY(panel.isOpen());
    QCOMPARE(panel.report()->steps, std::int64_t(1));
    QCOMPARE(document_.undoStack()->count(), 0);
    int moved = 0;
    for (int v = 0; v < original_->numPoints(); ++v)
      moved += document_.mesh()->point(v) != original_->point(v);
    QCOMPARE(moved, static_cast<int>(panel.report()->counts.moves));
    QVERIFY(moved <= 1);
    for (int i = 0; i < 9; ++i) click(panel, "improveStep");
    QCOMPARE(panel.report()->steps, std::int64_t(10));

    click(panel, "improveStop");
    QVERIFY(!panel.isOpen());
    QCOMPARE(document_.undoStack()->count(), 1);
    QCOMPARE(panel.report()->steps, std::int64_t(10));
    document_.undoStack()->undo();
    QCOMPARE(document_.mesh(), original_);
  }

  void animationEndsWhereABatchRunEnds() {
    ImprovePanel panel(document_);
    panel.setOperation("optimize");
    panel.setIterations(2);
    panel.setStepsPerFrame(40);
    click(panel, "improveAnimate");
    QVERIFY(panel.isAnimating());
    QTRY_VERIFY(panel.report()->steps > 40);
    QVERIFY(panel.isOpen());
    QVERIFY(!sameMesh(*document_.mesh(), *original_));  // the mesh shows the run as it goes
    QCOMPARE(document_.undoStack()->count(), 0);
    QTRY_VERIFY_WITH_TIMEOUT(!panel.isOpen(), 30000);
    QCOMPARE(document_.undoStack()->count(), 1);

    TriMesh batch = *original_;
    improveMesh(batch, panel.plan());
    QVERIFY(sameMesh(*document_.mesh(), batch));
  }

  void pausedAnimationGoesOnWithRun() {
    ImprovePanel panel(document_);
    panel.setOperation("delaunay");
    panel.setStepsPerFrame(1);
    click(panel, "improveAnimate");
    QTRY_VERIFY(panel.report()->steps >= 2);
    click(panel, "improveAnimate");  // pause
    QVERIFY(!panel.isAnimating());
    QVERIFY(panel.isOpen());
    click(panel, "improveRun");
    QTRY_VERIFY(!panel.isOpen());
    QCOMPARE(document_.undoStack()->count(), 1);
    TriMesh batch = *original_;
    improveMesh(batch, panel.plan());
    QVERIFY(sameMesh(*document_.mesh(), batch));
  }

  void anotherMeshEndsTheRunWithoutACommand() {
    ImprovePanel panel(document_);
    panel.setOperation("smart");
    click(panel, "improveStep");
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
      panel.setStepsPerFrame(123);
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
    QCOMPARE(restored.findChild<QSpinBox*>("improveStepsPerFrame")->value(), 123);
  }

  void withoutAMeshNothingStarts() {
    document_.reset(Domain{}, nullptr, MeshOptions{}, QString());
    ImprovePanel panel(document_);
    QVERIFY(!panel.findChild<QPushButton*>("improveRun")->isEnabled());
    panel.run();
    QVERIFY(!panel.isOpen());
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
    click(panel, "improveRun");
    QTRY_VERIFY(!panel.isOpen());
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

  void screenshot() {
    ImprovePanel panel(document_);
    panel.setOperation("optimize");
    panel.resize(340, 520);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    panel.run();
    QTRY_VERIFY(!panel.isOpen());
    QTest::qWait(100);
    const QString path = QDir::temp().filePath("frontmesh_improve_panel.png");
    QVERIFY(panel.grab().save(path));
    qInfo("improve dock: %s", qPrintable(path));
  }
};

QTEST_MAIN(TestImprovePanel)
#include "test_improve_panel.moc"
