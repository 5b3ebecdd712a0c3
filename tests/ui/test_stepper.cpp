// The front stepper as a user drives it: the step actions, the Inspector, the Teaching panel,
// the front debugger, traces, front states, images and the command line.
#include <QApplication>
#include <QDir>
#include <QListWidget>
#include <QProcess>
#include <QSignalSpy>
#include <QSlider>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <fstream>

#include "core/domain/domain.h"
#include "core/io/step_trace.h"
#include "core/io/triangle_format.h"
#include "core/mesh/verify_topology.h"
#include "support/editor_window.h"
#include "support/image_compare.h"
#include "ui/document/document.h"
#include "ui/layers/mesh_layer.h"
#include "ui/main_window.h"
#include "ui/stepper/debugger_panel.h"
#include "ui/stepper/inspector_panel.h"
#include "ui/stepper/step_controller.h"
#include "ui/stepper/step_legend.h"
#include "ui/stepper/step_overlay_layer.h"
#include "ui/stepper/step_panel.h"
#include "ui/stepper/stepper.h"
#include "ui/stepper/teaching_panel.h"
#include "ui/style/theme.h"
#include "ui/view/vtk_view.h"

using namespace fm;
using fm::ui::Stepper;

namespace {

// Two counter-clockwise squares that overlap: every node balanced, but four edges cross.
Domain overlappingSquares() {
  Domain d;
  d.addLoop({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  d.addLoop({{0.5, 0.5}, {1.5, 0.5}, {1.5, 1.5}, {0.5, 1.5}});
  return d;
}

}  // namespace

class TestStepper : public QObject, test::EditorWindow {
  Q_OBJECT

  QTemporaryDir dir_;

  void open(const QString& sample) {
    stepper().endSession();
    QVERIFY(window_->openFile(QStringLiteral(FRONTMESH_SAMPLES "/") + sample));
  }
  void setFollow(bool on) {
    QAction* a = window_->findChild<QAction*>("actionFollowStep");
    QVERIFY(a);
    a->setChecked(on);
  }

 private slots:
  void initTestCase() {
    QVERIFY(showEditorWindow());
    QVERIFY(dir_.isValid());
  }

  void cleanupTestCase() { closeEditorWindow(); }

  void init() { stepper().setHaltOnProblem(false); }

  void stepsMakeTrianglesAndRows_data() {
    QTest::addColumn<QString>("sample");
    QTest::addColumn<int>("steps");
    QTest::newRow("e shape, 1") << "e_shape.poly" << 1;
    QTest::newRow("e shape, 25") << "e_shape.poly" << 25;
    QTest::newRow("square with a hole, 40") << "square_circle_hole.poly" << 40;
    QTest::newRow("plate with holes, 60") << "plate_with_holes.poly" << 60;
    QTest::newRow("airfoil, 30") << "naca0012.poly" << 30;
  }

  void stepsMakeTrianglesAndRows() {
    QFETCH(QString, sample);
    QFETCH(int, steps);
    open(sample);
    for (int i = 1; i <= steps; ++i) {
      trigger("actionStep");
      QCOMPARE(controller().position(), std::int64_t{i});
      QCOMPARE(steppedMesh().numTriangles(), i);
      QCOMPARE(stepper().inspector().historyRows(), i);
      const auto* step = std::get_if<FrontStep>(&controller().lastEvent());
      QVERIFY(step);
      QVERIFY(!step->candidates.empty());
      QCOMPARE(stepper().inspector().rowCount(), static_cast<int>(step->candidates.size()));
      // Each single step shows its own record at once.
      QVERIFY(stepper().inspector().summary().contains(QStringLiteral("Step %1</b>").arg(i)));
      QVERIFY(
          stepper().teaching().explanation().startsWith(QStringLiteral("<b>Step %1.</b>").arg(i)));
    }
    // The mesh view draws the operation's own mesh, all of it.
    QCOMPARE(window_->meshLayer().mesh(), &steppedMesh());
    QVERIFY(stepper().teaching().explanation().contains("is the shortest"));
    QVERIFY(stepper().overlay().labelCount() >= 3);  // A, B and the candidates
    stepper().endSession();
    QVERIFY(!controller().active());
    QCOMPARE(window_->meshLayer().mesh(), nullptr);
  }

  void incrementalDrawingMatchesARebuild() {
    open("plate_with_holes.poly");
    QVERIFY(stepper().startFromDocument());
    for (int i = 0; i < 60; ++i) controller().stepMany(7);  // the mesh grows in 60 updates
    stepper().overlay().setVisible(false);
    const QImage incremental = window_->viewImage();
    window_->meshLayer().setMesh(std::make_shared<TriMesh>(steppedMesh()));
    const QImage rebuilt = window_->viewImage();
    stepper().overlay().setVisible(true);
    const test::ImageDifference d = test::compareImages(incremental, rebuilt);
    QVERIFY2(d.differingFraction == 0.0,
             qPrintable(QString("%1% of pixels differ").arg(100 * d.differingFraction)));
    stepper().endSession();
  }

  void quickFramesMatchAFullRedraw() {
    open("plate_with_holes.poly");
    setFollow(false);  // the camera stays: every step can be drawn from the cache
    QVERIFY(stepper().startFromDocument());
    controller().stepMany(40);
    ui::VtkView& view = window_->view();
    QVERIFY(view.moving());
    (void)view.grabFramebuffer();  // draws the mesh into the cache
    const long redraws = view.sceneCache().cacheRedraws();
    const long cached = view.sceneCache().cachedFrames();
    QImage quick;
    for (int i = 0; i < 25; ++i) {
      controller().step();
      view.setMoving();  // a slow machine may have settled the view between two steps
      quick = view.grabFramebuffer();
    }
    // Every step was drawn from the cache: only its new triangle and the overlay were drawn.
    QCOMPARE(view.sceneCache().cacheRedraws(), redraws);
    QCOMPARE(view.sceneCache().cachedFrames(), cached + 25);
    // The same scene drawn whole (a new mesh redraws the cache).
    window_->meshLayer().setMesh(std::make_shared<TriMesh>(steppedMesh()));
    const QImage whole = view.grabFramebuffer();
    QCOMPARE(view.sceneCache().cacheRedraws(), redraws + 1);
    const test::ImageDifference d = test::compareImages(quick, whole);
    QVERIFY2(
        d.mean == 0.0,
        qPrintable(
            QString("%1% of pixels differ, mean %2").arg(100 * d.differingFraction).arg(d.mean)));
    // And as the renderer's own path draws it without FXAA (but for the colour bar, which lays
    // its labels out again when the renderer changes and may land a pixel or two apart).
    window_->meshLayer().setColourBarVisible(false);
    view.setMoving();
    const QImage quickWithoutBar = view.grabFramebuffer();
    const bool fxaa = view.antialiasing();
    view.setAntialiasing(false);
    view.settle();
    const QImage still = view.grabFramebuffer();
    view.setAntialiasing(fxaa);
    window_->meshLayer().setColourBarVisible(true);
    const test::ImageDifference s = test::compareImages(quickWithoutBar, still);
    QVERIFY2(
        s.mean == 0.0,
        qPrintable(
            QString("%1% of pixels differ, mean %2").arg(100 * s.differingFraction).arg(s.mean)));
    stepper().endSession();
    setFollow(true);
  }

  void followingZoomsToTheStep() {
    open("e_shape.poly");
    ui::VtkView& view = window_->view();
    view.fitToData();
    const double fitted = view.worldPerPixel();
    QVERIFY(stepper().startFromDocument());
    controller().seek(30);
    QTest::qWait(20);
    const auto* step = std::get_if<FrontStep>(&controller().lastEvent());
    QVERIFY(step);
    const Vec2 a = steppedMesh().point(step->base.first);
    const Vec2 b = steppedMesh().point(step->base.second);
    // The base edge is in the part of the view the legend and the colour bar leave free, and
    // drawn several times larger than in the whole-domain view.
    const BBox free = view.unobstructedBox();
    QVERIFY(free.contains(a) && free.contains(b));
    const double pixels = (b - a).norm() / view.worldPerPixel();
    QVERIFY2(pixels > 2.5 * (b - a).norm() / fitted && pixels > 25,
             qPrintable(QString("the base edge is %1 pixels long").arg(pixels)));
    // The next step close by keeps the zoom.
    const double zoom = view.worldPerPixel();
    controller().step();
    QCOMPARE(view.worldPerPixel(), zoom);
    // Not following: the view stays where the user put it.
    setFollow(false);
    view.fitToData();
    const Vec2 centre = view.viewCenter();
    controller().step();
    QCOMPARE(view.viewCenter(), centre);
    setFollow(true);
    stepper().endSession();
  }

  void labelsDoNotCollide() {
    open("narrow_slit.poly");
    setFollow(false);
    QVERIFY(stepper().startFromDocument());
    window_->view().fitToData();
    // A step with several candidates, so several labels about one spot.
    const ui::StepOverlayLayer& overlay = stepper().overlay();
    while (overlay.labelCount() < 5 && !controller().done()) controller().step();
    QVERIFY(overlay.labelCount() >= 5);
    auto overlapping = [](const std::vector<QRectF>& boxes) {
      for (size_t i = 0; i < boxes.size(); ++i)
        for (size_t j = i + 1; j < boxes.size(); ++j)
          if (boxes[i].intersects(boxes[j])) return true;
      return false;
    };
    // The whole domain: the step is a few pixels across, so labels are left out.
    QVERIFY(!overlay.labelBoxes().empty());
    QVERIFY(static_cast<int>(overlay.labelBoxes().size()) < overlay.labelCount());
    QVERIFY(!overlapping(overlay.labelBoxes()));
    // Following the step: all of them, still apart.
    setFollow(true);
    QCOMPARE(static_cast<int>(overlay.labelBoxes().size()), overlay.labelCount());
    QVERIFY(!overlapping(overlay.labelBoxes()));
    stepper().endSession();
  }

  void backThenForwardIsExact() {
    open("plate_with_holes.poly");
    QVERIFY(stepper().startFromDocument());
    controller().stepMany(120);
    const TriMesh at120 = steppedMesh();
    trigger("actionStepBack");
    QCOMPARE(steppedMesh().numTriangles(), 119);
    QCOMPARE(stepper().inspector().historyRows(), 119);
    trigger("actionStep");
    QCOMPARE(steppedMesh().points, at120.points);
    QCOMPARE(steppedMesh().triangles, at120.triangles);
    QCOMPARE(steppedMesh().neighbours, at120.neighbours);
    // Scrubbing the timeline back and forth lands on the same meshes.
    QSlider* timeline = stepper().panel().timeline();
    QCOMPARE(timeline->maximum(), 120);
    timeline->setValue(10);
    QCOMPARE(controller().position(), std::int64_t{10});
    QCOMPARE(steppedMesh().numTriangles(), 10);
    timeline->setValue(120);
    QCOMPARE(steppedMesh().triangles, at120.triangles);
    trigger("actionStepReset");
    QCOMPARE(steppedMesh().numTriangles(), 0);
    QVERIFY(!window_->action("actionStepBack")->isEnabled());
    stepper().endSession();
  }

  void playPauseAndRunToTheEnd() {
    open("e_shape.poly");
    QSlider* speed = stepper().panel().speedSlider();
    speed->setValue(speed->maximum());
    QCOMPARE(controller().speed(), ui::StepController::kMaxSpeed);
    trigger("actionPlay");
    QVERIFY(controller().playing());
    QTRY_VERIFY(controller().position() > 100);
    trigger("actionPlay");  // pause
    QVERIFY(!controller().playing());
    const std::int64_t paused = controller().position();
    QTest::qWait(100);
    QCOMPARE(controller().position(), paused);
    QSignalSpy finished(&controller(), &ui::StepController::finished);
    trigger("actionRunToEnd");
    QTRY_VERIFY(controller().done());
    QCOMPARE(finished.count(), 1);
    QVERIFY(controller().lengthKnown());
    QCOMPARE(static_cast<std::int64_t>(steppedMesh().numTriangles()), controller().position());
    QVERIFY(verifyTopology(steppedMesh(), window_->document().domain()).ok());
    QVERIFY(!window_->action("actionStep")->isEnabled());
    const int triangles = steppedMesh().numTriangles();
    QVERIFY(stepper().keepMesh());
    QVERIFY(!controller().active());
    QCOMPARE(window_->document().mesh()->numTriangles(), triangles);
    window_->document().undoStack()->undo();
    QVERIFY(!window_->document().mesh());
  }

  // While a run plays, the docks show about ten steps a second; when it stops (paused, or at
  // the step it ran to) they show the step it stopped at.
  void theDocksShowTheStepARunStoppedAt() {
    open("plate_with_holes.poly");
    QSlider* speed = stepper().panel().speedSlider();
    speed->setValue(speed->maximum());
    auto docksShowTheCurrentStep = [this] {
      const std::int64_t position = controller().position();
      const auto* step = std::get_if<FrontStep>(&controller().lastEvent());
      return step && stepper().inspector().historyRows() == static_cast<int>(position) &&
             stepper().inspector().rowCount() == static_cast<int>(step->candidates.size()) &&
             stepper().inspector().summary().contains(
                 QStringLiteral("Step %1</b>").arg(position)) &&
             stepper().teaching().explanation().startsWith(
                 QStringLiteral("<b>Step %1.</b>").arg(position));
    };
    trigger("actionPlay");
    QTRY_VERIFY(controller().position() > 100);
    trigger("actionPlay");  // pause
    QVERIFY(!controller().running());
    QVERIFY(docksShowTheCurrentStep());
    const std::int64_t target = controller().position() + 120;
    controller().runTo(target);
    QTRY_VERIFY(!controller().running());
    QVERIFY(controller().position() == target || controller().done());
    QVERIFY(docksShowTheCurrentStep());
    stepper().endSession();
  }

  void goldenImageOfStepTwenty() {
    open("e_shape.poly");
    QVERIFY(stepper().startFromDocument());
    controller().seek(20);
    QTest::qWait(50);
    const QImage image = stepper().stepImage();
    QVERIFY(!image.isNull());
    stepper().endSession();
    FM_VERIFY_GOLDEN("step_20", image);
  }

  void aCandidateRejectedForCrossingIsMarked() {
    open("narrow_slit.poly");
    QVERIFY(stepper().startFromDocument());
    // The first step where a candidate crosses the front.
    std::int64_t found = -1;
    while (found < 0 && !controller().done()) {
      controller().step();
      const auto* s = std::get_if<FrontStep>(&controller().lastEvent());
      QVERIFY(s);
      for (const Candidate& c : s->candidates)
        if (c.verdict == Verdict::CrossesFront) found = controller().position();
    }
    QVERIFY2(found > 0, "no candidate crossed the front on the narrow slit");
    QVERIFY(stepper().overlay().crossingMarks() > 0);
    QVERIFY(stepper().teaching().explanation().contains("crosses the front"));
    // For a human to look at: the step, zoomed on its base edge.
    const auto& s = std::get<FrontStep>(controller().lastEvent());
    BBox box;
    for (const Candidate& c : s.candidates) box.extend(c.position);
    box.extend(steppedMesh().point(s.base.first));
    window_->resize(1800, 1100);
    QTest::qWait(100);
    window_->view().fitTo(box.inflated(0.6 * box.diagonal()));
    QTest::qWait(50);
    QVERIFY(
        stepper().stepImage().save(QCoreApplication::applicationDirPath() + "/step_crossing.png"));
    window_->resize(1280, 800);
    QTest::qWait(100);
    window_->view().fitToData();
    stepper().endSession();
  }

  void theLegendListsWhatTheStepShows() {
    open("e_shape.poly");
    setFollow(false);
    QVERIFY(stepper().startFromDocument());
    window_->view().fitToData();
    const ui::StepLegendWidget& legend = stepper().legend();
    auto listed = [&legend] { return ui::stepLegendTexts(legend.content()); };
    const QString crossingMark = "where a rejected side crosses the front";
    const QString picked = "candidate picked in the Inspector";
    // A step whose only candidate is Opt, accepted.
    auto optOnly = [](const FrontStep& s) {
      return s.candidates.size() == 1 && s.candidates.front().vertex < 0 &&
             s.candidates.front().verdict == Verdict::Accepted;
    };
    const FrontStep* step = nullptr;
    while (!controller().done()) {
      controller().step();
      step = std::get_if<FrontStep>(&controller().lastEvent());
      if (step && optOnly(*step)) break;
    }
    QVERIFY2(step && optOnly(*step), "no step of the e shape has Opt as its only candidate");
    QVERIFY(listed().contains(ui::verdictTitle(Verdict::Accepted)));
    for (int v = 0; v < ui::kVerdictCount; ++v)
      if (static_cast<Verdict>(v) != Verdict::Accepted)
        QVERIFY2(!listed().contains(ui::verdictTitle(static_cast<Verdict>(v))),
                 qPrintable(ui::verdictTitle(static_cast<Verdict>(v))));
    QVERIFY(!listed().contains(crossingMark));
    QVERIFY(!listed().contains(picked));
    QVERIFY(!listed().contains("front problem"));
    // The fixed entries, in the full legend's order.
    const QStringList full = ui::stepLegendTexts(ui::StepLegendContent::full());
    QCOMPARE(listed(), full.mid(0, 8) + QStringList{ui::verdictTitle(Verdict::Accepted)});
    // Short on such a step; the fit keeps the full legend's room whatever the step lists, so
    // the camera does not move as the legend lengthens.
    QVERIFY(legend.isVisible());
    const QSize fullSize = ui::stepLegendSize(legend.font(), ui::StepLegendContent::full());
    QCOMPARE(legend.size(), ui::stepLegendSize(legend.font(), legend.content()));
    QVERIFY(legend.height() < fullSize.height() / 2);
    const QMargins room = stepper().overlay().fitMargins();
    QVERIFY(room.left() >= fullSize.width() || room.top() >= fullSize.height());
    const double zoom = window_->view().worldPerPixel();
    const Vec2 centre = window_->view().viewCenter();
    const int shortHeight = legend.height();
    while (legend.height() == shortHeight && !controller().done()) controller().step();
    QVERIFY(legend.height() > shortHeight);
    QCOMPARE(stepper().overlay().fitMargins(), room);
    QCOMPARE(window_->view().worldPerPixel(), zoom);
    QCOMPARE(window_->view().viewCenter(), centre);
    stepper().endSession();

    // A rejected candidate's side crosses the front: its verdict and the crossing mark, in the
    // full legend's order.
    open("narrow_slit.poly");
    QVERIFY(stepper().startFromDocument());
    while (stepper().overlay().crossingMarks() == 0 && !controller().done()) controller().step();
    QVERIFY(stepper().overlay().crossingMarks() > 0);
    QVERIFY(listed().contains("crosses the front"));
    QVERIFY(listed().contains(crossingMark));
    QVERIFY(listed().indexOf("crosses the front") < listed().indexOf(crossingMark));
    QVERIFY(!listed().contains(picked));
    stepper().endSession();
    setFollow(true);
  }

  void clickingACandidateHighlightsIt() {
    open("e_shape.poly");
    QVERIFY(stepper().startFromDocument());
    while (controller().position() < 200) {
      controller().step();
      const auto* s = std::get_if<FrontStep>(&controller().lastEvent());
      if (s && s->candidates.size() >= 2) break;
    }
    QTableWidget* table = stepper().inspector().table();
    QVERIFY(table->rowCount() >= 2);
    QCOMPARE(stepper().overlay().selectedCandidate(), -1);
    const QString picked = "candidate picked in the Inspector";
    QVERIFY(!ui::stepLegendTexts(stepper().legend().content()).contains(picked));
    stepper().inspector().parentWidget()->parentWidget()->show();
    const QRect cell = table->visualItemRect(table->item(1, 4));
    QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, cell.center());
    QCOMPARE(stepper().inspector().selectedCandidate(), 1);
    QCOMPARE(stepper().overlay().selectedCandidate(), 1);
    QVERIFY(ui::stepLegendTexts(stepper().legend().content()).contains(picked));
    stepper().endSession();
  }

  void teachingWalksThroughTheStep() {
    open("square_circle_hole.poly");
    trigger("actionStep");
    ui::TeachingPanel& teaching = stepper().teaching();
    QCOMPARE(teaching.phase(), ui::StepPhase::UpdateFront);
    QCOMPARE(teaching.litLines().size(), size_t{1});
    teaching.nextPhase();
    QCOMPARE(teaching.phase(), ui::StepPhase::SelectEdge);
    QVERIFY(teaching.explanation().contains("shortest"));
    const std::vector<int> selectLines = teaching.litLines();
    teaching.nextPhase();
    QCOMPARE(teaching.phase(), ui::StepPhase::PlaceOpt);
    QVERIFY(teaching.litLines() != selectLines);
    QVERIFY(teaching.explanation().contains("Opt"));
    // Before Emit the overlay shows no new triangle; the labels name A, B and Opt.
    QVERIFY(stepper().overlay().labelCount() >= 3);
    for (int i = 0; i < 10 && teaching.phase() != ui::StepPhase::UpdateFront; ++i)
      teaching.nextPhase();
    QCOMPARE(teaching.phase(), ui::StepPhase::UpdateFront);
    stepper().endSession();
  }

  void haltsOnAConstructedBadFront() {
    const QString path = dir_.filePath("overlapping.poly");
    writePoly(path.toStdString(), overlappingSquares());
    QVERIFY(stepper().startFromFrontState(path));
    // The starting front is checked whole: its crossings are there before any step.
    const std::vector<FrontProblem> atStart = stepper().problems();
    QCOMPARE(atStart.size(), size_t{2});
    for (const FrontProblem& p : atStart) {
      QCOMPARE(p.kind, FrontProblem::Kind::CrossingEdges);
      QCOMPARE(p.step, std::int64_t{-1});
    }
    QCOMPARE(stepper().debugger().list()->count(), 2);
    QVERIFY(ui::stepLegendTexts(stepper().legend().content()).contains("front problem"));
    // The mesher cannot close such a front: the run halts where it stalls, and says why.
    stepper().setHaltOnProblem(true);
    QSignalSpy halted(&controller(), &ui::StepController::halted);
    trigger("actionRunToEnd");
    QTRY_VERIFY(!controller().running());
    QCOMPARE(halted.count(), 1);
    const FrontProblem& last = stepper().problems().back();
    QCOMPARE(last.kind, FrontProblem::Kind::Stalled);
    QCOMPARE(last.step, controller().position() - 1);
    QCOMPARE(stepper().debugger().list()->count(), static_cast<int>(stepper().problems().size()));
    stepper().endSession();
  }

  void haltsOnABadStepOfAReplayedTrace() {
    // A trace of a mesher that went wrong: its first triangle pokes out of the unit square, so
    // the edges it adds cross the front; the second step crosses again.
    StepTrace trace;
    trace.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    trace.front = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
    FrontStep first;
    first.step = 0;
    first.base = {0, 1};
    first.chosen = 4;
    first.apex = Vec2(0.5, 1.5);
    first.newVertex = true;
    first.triangle = {0, 1, 4};
    first.removed = {{0, 1}};
    first.added = {{0, 4}, {4, 1}};
    FrontStep second;
    second.step = 1;
    second.base = {3, 0};
    second.chosen = 5;
    second.apex = Vec2(0.5, 0.5);
    second.newVertex = true;
    second.triangle = {3, 0, 5};
    second.removed = {{3, 0}};
    second.added = {{3, 5}, {5, 0}};
    const QString path = dir_.filePath("bad.jsonl");
    {
      std::ofstream out(path.toStdString());
      StepTraceWriter writer(out);
      writer.writeHeader(trace.points, trace.front);
      writer.write(first);
      writer.write(second);
    }
    QVERIFY(stepper().startFromTrace(path));
    QVERIFY(stepper().problems().empty());
    stepper().setHaltOnProblem(true);
    QSignalSpy halted(&controller(), &ui::StepController::halted);
    trigger("actionRunToEnd");
    QTRY_VERIFY(!controller().running());
    QCOMPARE(halted.count(), 1);
    QCOMPARE(controller().position(), std::int64_t{1});  // halted after the bad step
    QVERIFY(!stepper().problems().empty());
    for (const FrontProblem& p : stepper().problems()) {
      QCOMPARE(p.kind, FrontProblem::Kind::CrossingEdges);
      QCOMPARE(p.step, std::int64_t{0});
    }
    const size_t afterFirst = stepper().problems().size();
    // Without the halt it goes on; going back drops what was found after the new position.
    stepper().setHaltOnProblem(false);
    trigger("actionStep");
    QCOMPARE(controller().position(), std::int64_t{2});
    QVERIFY(stepper().problems().size() > afterFirst);
    trigger("actionStepBack");
    QCOMPARE(stepper().problems().size(), afterFirst);
    stepper().endSession();
  }

  void replaysACommandLineTrace() {
    const QString trace = dir_.filePath("e.jsonl");
    QProcess cli;
    cli.start(FRONTMESH_CLI, {"mesh", FRONTMESH_SAMPLES "/e_shape.poly", "-o",
                              dir_.filePath("e.msh"), "--trace", trace, "--no-cleanup"});
    QVERIFY(cli.waitForFinished(60000));
    QCOMPARE(cli.exitCode(), 0);
    QVERIFY(stepper().startFromTrace(trace));
    QCOMPARE(stepper().source(), Stepper::Source::Trace);
    trigger("actionRunToEnd");
    QTRY_VERIFY(controller().done());
    QFile file(trace);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const int lines = static_cast<int>(file.readAll().count('\n'));
    QCOMPARE(steppedMesh().numTriangles(), lines - 1);  // the header, then one line per step
    for (const FrontProblem& p : stepper().problems())
      QCOMPARE(p.kind, FrontProblem::Kind::Fallback);
    stepper().endSession();
  }

  void aSavedFrontStateMeshesTheRest() {
    open("e_shape.poly");
    QVERIFY(stepper().startFromDocument());
    controller().stepMany(150);
    const QString path = dir_.filePath("front150.poly");
    QVERIFY(stepper().saveFrontState(path));
    const int frontEdges = static_cast<int>(readPoly(path.toStdString()).segments.size());
    QVERIFY(stepper().startFromFrontState(path));
    QCOMPARE(stepper().source(), Stepper::Source::FrontState);
    QCOMPARE(controller().position(), std::int64_t{0});
    QVERIFY(stepper().problems().empty());
    QCOMPARE(static_cast<int>(window_->document().domain().segments.size()), frontEdges);
    stepper().setHaltOnProblem(true);
    trigger("actionRunToEnd");
    QTRY_VERIFY(!controller().running());
    QVERIFY(controller().done());
    QVERIFY(steppedMesh().numTriangles() > 0);
    stepper().endSession();
  }

  void exportsAFrameSequence() {
    open("e_shape.poly");
    const QString frames = dir_.filePath("frames");
    const int written = stepper().exportFrames(frames, 100);
    QVERIFY(controller().done());
    const std::int64_t end = controller().position();
    const int expected = static_cast<int>(end / 100) + 1 + (end % 100 != 0 ? 1 : 0);
    QCOMPARE(written, expected);
    const QStringList files = QDir(frames).entryList({"step_*.png"}, QDir::Files, QDir::Name);
    QCOMPARE(files.size(), expected);
    QCOMPARE(files.front(), QString("step_000000.png"));
    QCOMPARE(files.back(), QString("step_%1.png").arg(end, 6, 10, QLatin1Char('0')));
    QVERIFY(!QImage(QDir(frames).filePath(files.back())).isNull());
    stepper().endSession();
  }

  void commandLineStopsAfterNSteps() {
    QProcess app;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("XDG_CONFIG_HOME", dir_.path());
    app.setProcessEnvironment(env);
    const QString out = dir_.filePath("cli_step.png");
    app.start(QCoreApplication::applicationDirPath() + "/../app/frontmesh",
              {FRONTMESH_SAMPLES "/e_shape.poly", "--steps", "20", "--export", out});
    QVERIFY(app.waitForFinished(120000));
    QCOMPARE(app.exitCode(), 0);
    QVERIFY(!QImage(out).isNull());
    app.start(QCoreApplication::applicationDirPath() + "/../app/frontmesh",
              {FRONTMESH_SAMPLES "/e_shape.poly", "--steps", "many"});
    QVERIFY(app.waitForFinished(60000));
    QCOMPARE(app.exitCode(), 2);
  }
};

QTEST_MAIN(TestStepper)
#include "test_stepper.moc"
