// The front-Delaunay hybrid in the editor: chosen in the Mesher dock with its options, meshed,
// its size field offered to the front, and stepped with the Teaching dock following its phases.
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QRadioButton>
#include <QSpinBox>
#include <QTest>
#include <set>

#include "core/hybrid/hybrid_mesher.h"
#include "core/mesh/verify_topology.h"
#include "support/editor_window.h"
#include "ui/document/document.h"
#include "ui/main_window.h"
#include "ui/panels/mesher_panel.h"
#include "ui/stepper/step_controller.h"
#include "ui/stepper/stepper.h"
#include "ui/stepper/teaching_panel.h"

using namespace fm;
using fm::ui::Stepper;

class TestHybridDock : public QObject, test::EditorWindow {
  Q_OBJECT

  template <class W>
  W* dockChild(const char* name) {
    auto* w = window_->mesherPanel().findChild<W*>(name);
    if (!w) qWarning("no %s", name);
    return w;
  }

  void openWith(const char* sample, Algorithm algorithm) {
    stepper().endSession();
    QVERIFY(window_->openFile(QStringLiteral(FRONTMESH_SAMPLES "/") + sample));
    auto* box = dockChild<QComboBox>("algorithmBox");
    QVERIFY(box);
    const int index = box->findData(QString::fromUtf8(algorithmName(algorithm).data()));
    QVERIFY(index >= 0);
    box->setCurrentIndex(index);
    QCOMPARE(window_->document().options().algorithm, algorithm);
  }

  const HybridMesher& hybrid() {
    return dynamic_cast<const HybridMesher&>(controller().operation());
  }

 private slots:
  void initTestCase() { QVERIFY(showEditorWindow()); }
  void cleanupTestCase() { closeEditorWindow(); }

  void meshesWithTheHybridAndItsOptions() {
    openWith("square_circle_hole.poly", Algorithm::Hybrid);
    // Its own options show; the front's size choices do not (it sizes from the boundary).
    auto* areaFactor = dockChild<QDoubleSpinBox>("hybridAreaFactorBox");
    auto* sweeps = dockChild<QSpinBox>("hybridSweepsBox");
    QVERIFY(areaFactor && sweeps);
    QVERIFY(areaFactor->isVisible());
    QVERIFY(sweeps->isVisible());
    QVERIFY(!dockChild<QRadioButton>("hybridSizeButton")->isVisible());
    QCOMPARE(areaFactor->value(), HybridOptions{}.areaFactor);
    QVERIFY(window_->meshNow());
    const int coarse = window_->document().mesh()->numTriangles();
    QVERIFY(verifyTopology(*window_->document().mesh(), window_->document().domain()).ok());

    // A smaller area factor asks for more centroids: more triangles.
    areaFactor->setValue(2.0);
    QCOMPARE(window_->document().options().hybrid.areaFactor, 2.0);
    sweeps->setValue(4);
    QCOMPARE(window_->document().options().hybrid.sweepsPerRound, 4);
    QVERIFY(window_->meshNow());
    const TriMesh& fine = *window_->document().mesh();
    QVERIFY(verifyTopology(fine, window_->document().domain()).ok());
    QVERIFY2(fine.numTriangles() > coarse,
             qPrintable(QString("%1 vs %2").arg(fine.numTriangles()).arg(coarse)));
  }

  void theFrontSizedByTheHybridField() {
    openWith("square_circle_hole.poly", Algorithm::AdvancingFront);
    auto* hybridSize = dockChild<QRadioButton>("hybridSizeButton");
    QVERIFY(hybridSize->isVisible());
    QVERIFY(!dockChild<QDoubleSpinBox>("hybridAreaFactorBox")->isVisible());
    hybridSize->click();
    QVERIFY(window_->document().options().size.automatic);
    QVERIFY(window_->document().options().size.hybrid);
    // The field is the hybrid's, so its options apply.
    QVERIFY(dockChild<QDoubleSpinBox>("hybridAreaFactorBox")->isVisible());
    QVERIFY(window_->meshNow());
    QVERIFY(verifyTopology(*window_->document().mesh(), window_->document().domain()).ok());
    dockChild<QRadioButton>("automaticSizeButton")->click();
    QVERIFY(!window_->document().options().size.hybrid);
  }

  void stepsWithTheTeachingTextFollowingThePhase() {
    openWith("square_circle_hole.poly", Algorithm::Hybrid);
    ui::TeachingPanel& teaching = stepper().teaching();
    const QString idle = teaching.explanation();
    QVERIFY(idle.contains("hybrid"));
    trigger("actionStep");
    QCOMPARE(stepper().source(), Stepper::Source::Hybrid);
    QCOMPARE(hybrid().lastStepPhase(), HybridMesher::Phase::Triangulate);
    const QString triangulating = teaching.explanation();
    QVERIFY2(triangulating.contains("boundary nodes only"), qPrintable(triangulating));
    const std::vector<int> triangulateLines = teaching.litLines();
    QVERIFY(!triangulateLines.empty());

    // On through the phases: each one's lesson and lines in turn.
    std::set<HybridMesher::Phase> seen{HybridMesher::Phase::Triangulate};
    std::map<HybridMesher::Phase, std::vector<int>> lines{
        {HybridMesher::Phase::Triangulate, triangulateLines}};
    const std::map<HybridMesher::Phase, QString> lesson{{HybridMesher::Phase::Insert, "centroid"},
                                                        {HybridMesher::Phase::Smooth, "Laplacian"},
                                                        {HybridMesher::Phase::Reconnect, "flips"}};
    for (int i = 0; i < 20000 && seen.size() < 4 && !controller().done(); ++i) {
      controller().step();
      const HybridMesher::Phase phase = hybrid().lastStepPhase();
      if (phase == HybridMesher::Phase::Triangulate) continue;
      const QString text = teaching.explanation();
      QVERIFY2(text.contains(lesson.at(phase)), qPrintable(text));
      QVERIFY2(text.contains(QStringLiteral("Round %1").arg(hybrid().round())), qPrintable(text));
      if (seen.insert(phase).second) lines[phase] = teaching.litLines();
    }
    QCOMPARE(seen.size(), size_t{4});
    // Every phase lights its own lines.
    std::set<std::vector<int>> distinct;
    for (const auto& [phase, lit] : lines) {
      QVERIFY(!lit.empty());
      distinct.insert(lit);
    }
    QCOMPARE(distinct.size(), size_t{4});
    stepper().endSession();
  }
};

QTEST_MAIN(TestHybridDock)
#include "test_hybrid_dock.moc"
