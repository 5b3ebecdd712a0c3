// The divide-and-conquer partition animated on the step controls: started from the Mesher dock,
// each event shows the cuts made so far (the newest highlighted), the box of the node at work,
// its triangles in its partition colour, the legend counting the nodes made, and says what it
// is; back then forward and the timeline land on the straight run's mesh and picture; a golden
// image of a mid-run step; the editor's command line.
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QListWidget>
#include <QProcess>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>

#include "core/domain/domain_topology.h"
#include "core/mesh/verify_topology.h"
#include "core/partition/divide_and_conquer.h"
#include "core/sizing/domain_size_field.h"
#include "support/editor_window.h"
#include "support/image_compare.h"
#include "ui/document/document.h"
#include "ui/layers/mesh_layer.h"
#include "ui/layers/partition_layer.h"
#include "ui/main_window.h"
#include "ui/panels/mesher_panel.h"
#include "ui/stepper/step_controller.h"
#include "ui/stepper/step_panel.h"
#include "ui/stepper/stepper.h"
#include "ui/stepper/teaching_panel.h"
#include "ui/style/theme.h"

using namespace fm;
using fm::ui::Stepper;

namespace {

// The events of a run of the same options outside the GUI.
std::vector<PartitionEvent> straightEvents(const Domain& domain, const MeshOptions& options) {
  const DomainTopology topology = analyseTopology(domain);
  DivideAndConquer dc(domain, topology, makeSizeField(domain, topology, options.size),
                      options.front, options.partition, options.threads);
  std::vector<PartitionEvent> events;
  while (!dc.done()) {
    StepEvent event = dc.step();
    if (auto* p = std::get_if<PartitionEvent>(&event)) events.push_back(std::move(*p));
  }
  return events;
}

}  // namespace

class TestPartitionAnimation : public QObject, test::EditorWindow {
  Q_OBJECT

  QTemporaryDir dir_;

  // Opens a sample set to mesh by divide and conquer with this leaf size.
  void openForPartition(const QString& sample, double leafTriangles) {
    stepper().endSession();
    QVERIFY(window_->openFile(QStringLiteral(FRONTMESH_SAMPLES "/") + sample));
    MeshOptions options = window_->document().options();
    options.algorithm = Algorithm::DivideAndConquer;
    options.partition.leafTriangles = leafTriangles;
    window_->document().setOptions(options);
  }

 private slots:
  void initTestCase() {
    QVERIFY(showEditorWindow());
    QVERIFY(dir_.isValid());
  }

  void cleanupTestCase() { closeEditorWindow(); }

  void animateInTheMesherDockPlaysThePartition() {
    QVERIFY(window_->openFile(QStringLiteral(FRONTMESH_SAMPLES "/plate_with_holes.poly")));
    window_->setColouring(ui::MeshLayer::Colouring::Quality);
    auto* algorithm = window_->mesherPanel().findChild<QComboBox*>();
    QVERIFY(algorithm);
    algorithm->setCurrentIndex(algorithm->findData(QStringLiteral("dc")));
    QCOMPARE(window_->document().options().algorithm, Algorithm::DivideAndConquer);
    auto* leafSize = window_->mesherPanel().findChild<QSpinBox*>("leafSizeBox");
    QVERIFY(leafSize && leafSize->isVisibleTo(&window_->mesherPanel()));
    leafSize->setValue(400);
    QCOMPARE(window_->document().options().partition.leafTriangles, 400.0);
    auto* animate = window_->mesherPanel().findChild<QPushButton*>("animateButton");
    QVERIFY(animate && animate->isEnabled());
    animate->click();
    QVERIFY(controller().active());
    QCOMPARE(stepper().source(), Stepper::Source::Partition);
    QVERIFY(dynamic_cast<const DivideAndConquer*>(&controller().operation()));
    QVERIFY(controller().playing());
    // The whole run is on the timeline from the start.
    const auto events = static_cast<std::int64_t>(
        static_cast<const DivideAndConquer&>(controller().operation()).eventCount());
    QVERIFY(controller().lengthKnown());
    QCOMPARE(controller().knownLength(), events);
    QCOMPARE(stepper().panel().timeline()->maximum(), static_cast<int>(events));
    QCOMPARE(window_->meshLayer().colouring(), ui::MeshLayer::Colouring::Partition);
    QVERIFY(window_->action("actionShowPartitionCuts")->isEnabled());
    QVERIFY(window_->meshLayer().legend().isVisible());
    QTRY_VERIFY(controller().position() >= 2);
    trigger("actionPlay");  // pause
    QVERIFY(!controller().playing());
    // Leaving the session gives back the document's mesh (none) and the colouring chosen.
    stepper().endSession();
    QCOMPARE(window_->meshLayer().colouring(), ui::MeshLayer::Colouring::Quality);
    QCOMPARE(window_->meshLayer().mesh(), nullptr);
    QCOMPARE(window_->partitionLayer().cutCount(), 0);
    QVERIFY(!window_->action("actionShowPartitionCuts")->isEnabled());
  }

  void eachEventShowsWhatItMade_data() {
    QTest::addColumn<QString>("sample");
    QTest::addColumn<double>("leafTriangles");
    QTest::newRow("plate with holes, leaf 400") << "plate_with_holes.poly" << 400.0;
    QTest::newRow("square with a hole, leaf 400") << "square_circle_hole.poly" << 400.0;
  }

  void eachEventShowsWhatItMade() {
    QFETCH(QString, sample);
    QFETCH(double, leafTriangles);
    openForPartition(sample, leafTriangles);
    const Domain& domain = window_->document().domain();
    const std::vector<PartitionEvent> expected =
        straightEvents(domain, window_->document().options());
    trigger("actionStep");  // starts the session on the document's algorithm
    QCOMPARE(stepper().source(), Stepper::Source::Partition);
    const PartitionTree& tree = *stepper().partitionTree();
    QVERIFY2(tree.leafCount() >= 8 && tree.leafCount() <= 16,
             qPrintable(QString("%1 leaves").arg(tree.leafCount())));
    QCOMPARE(static_cast<const DivideAndConquer&>(controller().operation()).eventCount(),
             static_cast<int>(expected.size()));
    const ui::MeshLayer& meshLayer = window_->meshLayer();
    const ui::PartitionLayer& cuts = window_->partitionLayer();
    int cutsSoFar = 0, triangles = 0, leavesMade = 0;
    for (size_t i = 0; i < expected.size(); ++i) {
      if (i > 0) trigger("actionStep");
      const PartitionEvent& want = expected[i];
      const auto* event = std::get_if<PartitionEvent>(&controller().lastEvent());
      QVERIFY(event);
      QCOMPARE(controller().position(), static_cast<std::int64_t>(i + 1));
      QCOMPARE(static_cast<int>(event->kind), static_cast<int>(want.kind));
      QCOMPARE(event->node, want.node);
      const QString said = stepper().teaching().explanation();
      const QString where = QString("event %1 (node %2): %3").arg(i).arg(want.node).arg(said);
      // The partition's pseudo-code is shown with the event's lines lit.
      static const char* const litWords[] = {"leaf size", "a leaf", "walls", "merge",
                                             "root closes"};
      const std::vector<int> lit = stepper().teaching().litLines();
      QCOMPARE(lit.size(), size_t{want.kind == PartitionEvent::Kind::Cut ? 4u : 1u});
      const auto* code = stepper().teaching().findChild<QListWidget*>("pseudoCode");
      QVERIFY(code && code->item(lit.front()));
      QVERIFY2(code->item(lit.front())->text().contains(litWords[static_cast<int>(want.kind)]),
               qPrintable(code->item(lit.front())->text()));
      switch (want.kind) {
        case PartitionEvent::Kind::Cut:
          ++cutsSoFar;
          QCOMPARE(cuts.highlightedCut(), want.node);
          QVERIFY(cuts.progress().focus.empty());
          QVERIFY2(said.contains(
                       QString("Cut %1: %2 = ").arg(cutsSoFar).arg(want.axis == 0 ? "x" : "y")),
                   qPrintable(where));
          break;
        case PartitionEvent::Kind::LeafStart:
        case PartitionEvent::Kind::MergeStart:
          QCOMPARE(cuts.highlightedCut(), -1);
          QCOMPARE(cuts.progress().focus.min, want.box.min);
          QCOMPARE(cuts.progress().focus.max, want.box.max);
          QCOMPARE(cuts.progress().front.size(), 2 * want.front.size());
          QVERIFY2(said.contains(
                       QString("%1 %2 starts")
                           .arg(want.kind == PartitionEvent::Kind::LeafStart ? "Leaf" : "Merge")
                           .arg(want.node)),
                   qPrintable(where));
          break;
        case PartitionEvent::Kind::LeafEnd:
        case PartitionEvent::Kind::MergeEnd: {
          triangles += want.trianglesMade;
          const bool leaf = want.kind == PartitionEvent::Kind::LeafEnd;
          leavesMade += leaf && want.trianglesMade > 0 ? 1 : 0;
          // The node outlined, but for the last: the finished run is shown plain.
          if (i + 1 < expected.size())
            QCOMPARE(cuts.progress().focus.min, want.box.min);
          else
            QVERIFY(cuts.progress().focus.empty() && cuts.progress().front.empty());
          QVERIFY2(said.contains(QString("%1 %2: %3 triangles")
                                     .arg(leaf ? "Leaf" : "Merge")
                                     .arg(want.node)
                                     .arg(QLocale().toString(want.trianglesMade))),
                   qPrintable(where));
          // Its triangles are drawn in its partition colour.
          const ui::PartitionPalette& palette = meshLayer.partitionPalette();
          const QColor colour = palette.colours[static_cast<size_t>(palette.indexOfTag(want.node))];
          for (int t : want.triangleIds) QCOMPARE(meshLayer.triangleColour(t).rgb(), colour.rgb());
          break;
        }
      }
      // The cuts made so far, and the triangles of the nodes that ended.
      QCOMPARE(cuts.cutCount(), cutsSoFar);
      QCOMPARE(steppedMesh().numTriangles(), triangles);
      QCOMPARE(meshLayer.mesh(), &steppedMesh());
      QCOMPARE(meshLayer.legend().rows().front().text,
               QString("Leaves: %1/%2").arg(leavesMade).arg(tree.leafCount()));
    }
    QVERIFY(controller().done());
    QVERIFY(!window_->action("actionStep")->isEnabled());
    const TopologyReport report = verifyTopology(steppedMesh(), domain);
    QVERIFY2(report.ok(), report.summary().c_str());
    // Kept, the mesh keeps its cut tree: still coloured by partition, the cuts all shown.
    QVERIFY(stepper().keepMesh());
    QVERIFY(window_->document().partition());
    QCOMPARE(window_->document().mesh()->numTriangles(), triangles);
    QCOMPARE(meshLayer.legend().rows().front().text, QString("Leaves: %1").arg(leavesMade));
    int inner = 0;
    for (const PartitionNode& node : tree.nodes) inner += node.leaf() ? 0 : 1;
    QCOMPARE(cuts.cutCount(), inner);
    QCOMPARE(cuts.highlightedCut(), -1);
    window_->document().undoStack()->undo();
  }

  void backThenForwardMatchesAStraightRun() {
    openForPartition("plate_with_holes.poly", 400);
    QVERIFY(stepper().startFromDocument());
    const auto events = static_cast<const DivideAndConquer&>(controller().operation()).eventCount();
    const std::int64_t k = events * 2 / 3;  // among the merges
    for (std::int64_t i = 0; i < k; ++i) controller().step();
    const TriMesh straight = steppedMesh();
    const QImage straightImage = window_->viewImage();
    const QString straightCaption = stepper().stepCaptionText();
    auto sameAsStraight = [&](const char* how) {
      QCOMPARE(controller().position(), k);
      QCOMPARE(steppedMesh().points, straight.points);
      QCOMPARE(steppedMesh().triangles, straight.triangles);
      QCOMPARE(steppedMesh().tags, straight.tags);
      QCOMPARE(steppedMesh().neighbours, straight.neighbours);
      QCOMPARE(stepper().stepCaptionText(), straightCaption);
      const test::ImageDifference d = test::compareImages(window_->viewImage(), straightImage);
      QVERIFY2(
          d.differingFraction == 0.0,
          qPrintable(QString("%1: %2% of pixels differ").arg(how).arg(100 * d.differingFraction)));
    };
    for (int i = 0; i < 12; ++i) trigger("actionStepBack");
    QCOMPARE(controller().position(), k - 12);
    QVERIFY(steppedMesh().numTriangles() < straight.numTriangles());
    for (int i = 0; i < 12; ++i) trigger("actionStep");
    sameAsStraight("back 12, forward 12");
    QSlider* timeline = stepper().panel().timeline();
    timeline->setValue(3);
    QCOMPARE(window_->partitionLayer().cutCount(), 3);
    QCOMPARE(steppedMesh().numTriangles(), 0);
    timeline->setValue(static_cast<int>(k));
    sameAsStraight("scrubbed to 3 and back");
    trigger("actionStepReset");
    QCOMPARE(window_->partitionLayer().cutCount(), 0);
    controller().seek(k);
    sameAsStraight("reset, then seek");
    stepper().endSession();
  }

  void goldenImageOfAMidRunStep() {
    openForPartition("square_circle_hole.poly", 400);
    QVERIFY(stepper().startFromDocument());
    // The last leaf's end: every leaf in its colour, the merges still to come.
    const auto events = static_cast<const DivideAndConquer&>(controller().operation()).eventCount();
    std::int64_t lastLeafEnd = 0;
    for (std::int64_t i = 1; i <= events; ++i) {
      controller().seek(i);
      const auto* e = std::get_if<PartitionEvent>(&controller().lastEvent());
      QVERIFY(e);
      if (e->kind == PartitionEvent::Kind::LeafEnd) lastLeafEnd = i;
    }
    controller().seek(lastLeafEnd + 3);  // two merges begun, one finished
    QTest::qWait(50);
    const QImage image = stepper().stepImage();
    QVERIFY(!image.isNull());
    stepper().endSession();
    FM_VERIFY_GOLDEN("partition_step", image);
  }

  void commandLineShowsThePartitionAtStepN() {
    const QString exe = QCoreApplication::applicationDirPath() + "/../app/frontmesh";
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("XDG_CONFIG_HOME", dir_.path());
    for (const QString& steps : {QString("12"), QString("end")}) {
      QProcess app;
      app.setProcessEnvironment(env);
      const QString out = dir_.filePath("partition_" + steps + ".png");
      app.start(exe,
                {FRONTMESH_SAMPLES "/square_circle_hole.poly", "--algorithm", "dc", "--leaf-size",
                 "400", "--steps", steps, "--size", "1280x800", "--export", out});
      QVERIFY(app.waitForFinished(120000));
      QCOMPARE(app.exitCode(), 0);
      QVERIFY2(app.readAllStandardError().indexOf("the run ended") < 0, qPrintable(steps));
      QVERIFY(!QImage(out).isNull());
    }
    // The same run in a window of the same size: the same picture of the step.
    openForPartition("square_circle_hole.poly", 400);
    QVERIFY(stepper().startFromDocument());
    controller().seek(12);
    QTest::qWait(50);
    const QImage here = stepper().stepImage();
    const QImage there(dir_.filePath("partition_12.png"));
    stepper().endSession();
    QCOMPARE(there.size(), here.size());
    const test::ImageDifference d = test::compareImages(here, there);
    QVERIFY2(
        d.mean < 1.5 && d.differingFraction < 0.01,
        qPrintable(QString("mean %1, %2% of pixels").arg(d.mean).arg(100 * d.differingFraction)));
    QProcess app;
    app.setProcessEnvironment(env);
    app.start(exe, {FRONTMESH_SAMPLES "/square_circle_hole.poly", "--algorithm", "dc", "--steps",
                    "many"});
    QVERIFY(app.waitForFinished(60000));
    QCOMPARE(app.exitCode(), 2);
  }
};

QTEST_MAIN(TestPartitionAnimation)
#include "test_partition_animation.moc"
