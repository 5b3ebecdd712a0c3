// Stepping the Delaunay meshers in the editor, as a user does: choose cdt or ruppert in the
// Mesher dock, Step, watch why each point goes in, run to the end, go back, keep the mesh.
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QTemporaryDir>
#include <QTest>

#include "core/io/triangle_format.h"
#include "core/mesh/verify_topology.h"
#include "core/quality/triangle_quality.h"
#include "support/editor_window.h"
#include "ui/document/document.h"
#include "ui/main_window.h"
#include "ui/panels/mesher_panel.h"
#include "ui/stepper/insertion_overlay_layer.h"
#include "ui/stepper/step_controller.h"
#include "ui/stepper/stepper.h"
#include "ui/stepper/teaching_panel.h"

using namespace fm;
using fm::ui::Stepper;

class TestDelaunayStepping : public QObject, test::EditorWindow {
  Q_OBJECT

  QTemporaryDir dir_;

  // Opens a sample (or a file) and picks the algorithm in the Mesher dock, as a user would.
  void openWith(const QString& sample, const char* algorithm) {
    stepper().endSession();
    QVERIFY(window_->openFile(
        sample.contains('/') ? sample : QStringLiteral(FRONTMESH_SAMPLES "/") + sample));
    auto* box = window_->mesherPanel().findChild<QComboBox*>();
    QVERIFY(box);
    const int index = box->findData(QString::fromLatin1(algorithm));
    QVERIFY2(index >= 0, algorithm);
    box->setCurrentIndex(index);
    QCOMPARE(algorithmName(window_->document().options().algorithm), std::string_view(algorithm));
  }

  void runToEnd() {
    controller().runToEnd();
    QTRY_VERIFY_WITH_TIMEOUT(controller().done() && !controller().running(), 30000);
  }

 private slots:
  void initTestCase() {
    QVERIFY(showEditorWindow());
    QVERIFY(dir_.isValid());
  }
  void cleanupTestCase() { closeEditorWindow(); }

  void constrainedDelaunayStepsVerticesSegmentsAndCarving() {
    openWith("e_shape.poly", "cdt");
    const Domain domain = window_->document().domain();
    trigger("actionStep");
    QCOMPARE(stepper().source(), Stepper::Source::Delaunay);
    // The first step inserts an input vertex: it is ringed and its lines of the code are lit.
    const auto* first = std::get_if<InsertionStep>(&controller().lastEvent());
    QVERIFY(first);
    QCOMPARE(first->reason, InsertionStep::Reason::InputVertex);
    QVERIFY(stepper().insertionOverlay().markedPoint().has_value());
    QVERIFY(!stepper().teaching().litLines().empty());
    QVERIFY2(stepper().stepCaptionText().contains("Input vertex"),
             qPrintable(stepper().stepCaptionText()));

    // Through the vertices to the first recovered segment, then on to the end.
    int recoveries = 0;
    while (!controller().done()) {
      controller().step();
      if (std::holds_alternative<SegmentRecovery>(controller().lastEvent())) {
        ++recoveries;
        QVERIFY(stepper().insertionOverlay().segmentMarked());
        QVERIFY(stepper().stepCaptionText().contains("egment"));
      }
    }
    QCOMPARE(recoveries, static_cast<int>(domain.segments.size()));
    // No Steiner points: the mesh's vertices are the domain's.
    QCOMPARE(steppedMesh().numPoints(), static_cast<int>(domain.vertices.size()));
    const TopologyReport report = verifyTopology(steppedMesh(), domain);
    QVERIFY2(report.ok(), report.summary().c_str());

    // Back one step (the carving undone) and forward again give the same mesh.
    const int triangles = steppedMesh().numTriangles();
    trigger("actionStepBack");
    QVERIFY(!controller().done());
    trigger("actionStep");
    QVERIFY(controller().done());
    QCOMPARE(steppedMesh().numTriangles(), triangles);

    QVERIFY(stepper().keepMesh());
    QCOMPARE(window_->document().mesh()->numTriangles(), triangles);
  }

  void ruppertShowsWhyEachPointWentIn() {
    openWith("square_circle_hole.poly", "ruppert");
    auto* minAngle = window_->mesherPanel().findChild<QDoubleSpinBox*>("minAngleBox");
    QVERIFY(minAngle);
    QVERIFY(minAngle->isVisible());
    minAngle->setValue(25.0);
    QCOMPARE(window_->document().options().delaunay.minAngle, 25.0);
    const Domain domain = window_->document().domain();

    trigger("actionStep");
    QCOMPARE(stepper().source(), Stepper::Source::Delaunay);
    bool sawBadAngle = false;
    while (!controller().done()) {
      controller().step();
      const auto* s = std::get_if<InsertionStep>(&controller().lastEvent());
      if (!s || s->reason == InsertionStep::Reason::InputVertex) continue;
      QVERIFY(stepper().insertionOverlay().markedPoint().has_value());
      if (s->reason == InsertionStep::Reason::BadAngle) {
        sawBadAngle = true;
        QVERIFY(stepper().insertionOverlay().badTriangleMarked());
        QVERIFY2(stepper().stepCaptionText().contains("circumcentre"),
                 qPrintable(stepper().stepCaptionText()));
      }
      if (s->reason == InsertionStep::Reason::EncroachedSegment ||
          s->reason == InsertionStep::Reason::RejectedCentre)
        QVERIFY(stepper().insertionOverlay().segmentMarked());
      QVERIFY(!stepper().teaching().litLines().empty());
    }
    QVERIFY(sawBadAngle);
    const TriMesh& mesh = steppedMesh();
    const TopologyReport report = verifyTopology(mesh, domain);
    QVERIFY2(report.ok(), report.summary().c_str());
    // The sample has no input angle below 25 degrees: every triangle meets the bound.
    for (const Triangle& t : mesh.triangles)
      QVERIFY(minAngleDegrees(mesh.point(t[0]), mesh.point(t[1]), mesh.point(t[2])) >= 25.0 - 1e-9);

    // Scrub back half way and run to the end again: the same mesh.
    const int triangles = mesh.numTriangles();
    controller().seek(controller().position() / 2);
    QVERIFY(!controller().done());
    runToEnd();
    QCOMPARE(steppedMesh().numTriangles(), triangles);
    stepper().endSession();
  }

  void ruppertSplitsEncroachedSegments() {
    // A long thin rectangle of four vertices: its long sides are encroached at once.
    Domain thin;
    thin.addLoop({{0, 0}, {6, 0}, {6, 1}, {0, 1}});
    const QString path = dir_.filePath("thin.poly");
    writePoly(path.toStdString(), thin);
    openWith(path, "ruppert");
    trigger("actionStep");
    bool sawEncroached = false;
    while (!controller().done()) {
      controller().step();
      const auto* s = std::get_if<InsertionStep>(&controller().lastEvent());
      if (!s || s->reason != InsertionStep::Reason::EncroachedSegment) continue;
      sawEncroached = true;
      QVERIFY(stepper().insertionOverlay().segmentMarked());
      QVERIFY2(stepper().stepCaptionText().contains("encroached"),
               qPrintable(stepper().stepCaptionText()));
    }
    QVERIFY(sawEncroached);
    const TopologyReport report = verifyTopology(steppedMesh(), window_->document().domain());
    QVERIFY2(report.ok(), report.summary().c_str());
    stepper().endSession();
  }

  void theFrontWithTheGuaranteeMeetsTheBound() {
    openWith("square_circle_hole.poly", "af");
    auto* guarantee = window_->mesherPanel().findChild<QCheckBox*>("guaranteeBox");
    auto* minAngle = window_->mesherPanel().findChild<QDoubleSpinBox*>("minAngleBox");
    QVERIFY(guarantee && minAngle);
    QVERIFY(!minAngle->isVisible());
    guarantee->setChecked(true);
    QVERIFY(minAngle->isVisible());
    minAngle->setValue(28.0);
    QVERIFY(window_->document().options().minAngleGuarantee);
    QVERIFY(window_->meshNow());
    const TriMesh& mesh = *window_->document().mesh();
    const TopologyReport report = verifyTopology(mesh, window_->document().domain());
    QVERIFY2(report.ok(), report.summary().c_str());
    // Every input angle is 90 degrees or more: no triangle is below the bound.
    for (const Triangle& t : mesh.triangles)
      QVERIFY(minAngleDegrees(mesh.point(t[0]), mesh.point(t[1]), mesh.point(t[2])) >= 28.0 - 1e-9);
    guarantee->setChecked(false);
  }

  void theDockShowsOnlyTheOptionsOfTheChosenMesher() {
    openWith("e_shape.poly", "cdt");
    auto* minAngle = window_->mesherPanel().findChild<QDoubleSpinBox*>("minAngleBox");
    QVERIFY(minAngle);
    QVERIFY(!minAngle->isVisible());
    openWith("e_shape.poly", "af");
    QVERIFY(!minAngle->isVisible());
    openWith("e_shape.poly", "ruppert");
    QVERIFY(minAngle->isVisible());
  }
};

QTEST_MAIN(TestDelaunayStepping)
#include "test_delaunay_stepping.moc"
