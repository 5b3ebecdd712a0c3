// Messages belong to the state they describe: the Mesher dock's result goes with the mesh it
// counts (New, Open, undo), a refusal of an invalid domain and the status line naming its errors
// go when an undo makes the domain valid, and End Stepping asks before it throws a stepped mesh
// away (Keep / Discard / Cancel), saying no more that it could be kept.
#include <QLabel>
#include <QListWidget>
#include <QMessageBox>
#include <QPushButton>
#include <QTest>
#include <QTimer>

#include "support/editor_window.h"
#include "ui/document/document.h"
#include "ui/document/document_commands.h"
#include "ui/panels/mesher_panel.h"
#include "ui/stepper/teaching_panel.h"
#include "ui/view/coordinate_text.h"
#include "ui/view/vtk_view.h"

using namespace fm;
using namespace fm::ui;

class TestWindowMessages : public QObject, private test::EditorWindow {
  Q_OBJECT

  QLabel* mesherResult() { return window_->mesherPanel().findChild<QLabel*>("resultLabel"); }
  QString statusText() { return window_->findChild<QLabel*>("messageLabel")->text(); }
  QString problemText() { return window_->findChild<QLabel*>("problemLabel")->text(); }
  QString shownResult() {
    QLabel* label = mesherResult();
    return label->isVisibleTo(&window_->mesherPanel()) ? label->text() : QString();
  }

  void meshOnTheWorker() {
    window_->mesherPanel().startMeshing();
    QTRY_VERIFY_WITH_TIMEOUT(!window_->mesherPanel().isMeshing(), 60000);
  }

  // Answers the next message box with the button of this text; the box's question is kept.
  void answerNextBox(const QString& button, QString* question) {
    QTimer::singleShot(0, this, [button, question] {
      auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
      QVERIFY(box);
      *question = box->text();
      for (QAbstractButton* b : box->buttons())
        if (b->text().remove('&') == button) {
          b->click();
          return;
        }
      QFAIL(qPrintable("no button " + button));
    });
  }

  // A stepping session on the plate, some triangles made.
  void stepSome(int steps) {
    QVERIFY(window_->openFile(FRONTMESH_SAMPLES "/plate_with_holes.poly"));
    QVERIFY(stepper().startFromDocument());
    controller().seek(steps);
    QCOMPARE(controller().position(), steps);
    QVERIFY(steppedMesh().numTriangles() > 0);
  }

 private slots:
  void initTestCase() { QVERIFY(showEditorWindow()); }
  void cleanupTestCase() { closeEditorWindow(); }
  void cleanup() { window_->setInteractive(false); }

  void mesherResultGoesWithItsMesh() {
    QVERIFY(window_->openFile(FRONTMESH_SAMPLES "/plate_with_holes.poly"));
    QVERIFY(shownResult().isEmpty());
    meshOnTheWorker();
    QVERIFY2(shownResult().contains("triangles"), qPrintable(shownResult()));
    // Another file: the count was of the other file's mesh.
    QVERIFY(window_->openFile(FRONTMESH_SAMPLES "/e_shape.poly"));
    QVERIFY2(shownResult().isEmpty(), qPrintable(shownResult()));
    meshOnTheWorker();
    const QString count = shownResult();
    QVERIFY(count.contains("triangles"));
    // Undo takes the mesh away and its count with it.
    window_->document().undoStack()->undo();
    QVERIFY(!window_->document().hasMesh());
    QVERIFY2(shownResult().isEmpty(), qPrintable(shownResult()));
    // A new document has no mesh to count.
    meshOnTheWorker();
    QVERIFY(!shownResult().isEmpty());
    window_->action("actionNew")->trigger();
    QVERIFY2(shownResult().isEmpty(), qPrintable(shownResult()));
  }

  void validationMessagesGoAfterTheUndoThatFixesThem() {
    QVERIFY(window_->openFile(FRONTMESH_SAMPLES "/plate_with_holes.poly"));
    // A segment across the whole plate crosses its boundary: an invalid domain.
    Domain bad = window_->document().domain();
    const BBox box = bad.bounds();
    const double y = 0.5 * (box.min.y() + box.max.y());
    const int a = bad.addVertex(Vec2(box.min.x() - 1.0, y));
    const int b = bad.addVertex(Vec2(box.max.x() + 1.0, y));
    bad.addSegment(a, b);
    window_->document().undoStack()->push(
        new EditDomainCommand(window_->document(), "cross", std::move(bad)));
    window_->validateNow();
    QVERIFY(!problemText().isEmpty());
    meshOnTheWorker();
    QVERIFY2(shownResult().contains("not valid"), qPrintable(shownResult()));
    const QString refusal = statusText();
    QVERIFY(!refusal.isEmpty());

    window_->document().undoStack()->undo();
    window_->validateNow();
    QVERIFY2(shownResult().isEmpty(), qPrintable(shownResult()));
    QVERIFY2(problemText().isEmpty(), qPrintable(problemText()));
    QVERIFY2(statusText() != refusal, qPrintable(statusText()));
  }

  void endSteppingWithoutAUserDoesNotWait() {
    stepSome(30);
    const auto mesh = window_->document().mesh();
    trigger("actionEndStepping");
    QVERIFY(!controller().active());
    QCOMPARE(window_->document().mesh(), mesh);
    QVERIFY2(!statusText().contains("Keep Stepped Mesh"), qPrintable(statusText()));
  }

  void endSteppingAsksBeforeDiscarding() {
    stepSome(30);
    window_->setInteractive(true);
    QString question;
    // Cancel: the session goes on.
    answerNextBox("Cancel", &question);
    trigger("actionEndStepping");
    QVERIFY2(question.contains(QString("%1 triangles").arg(steppedMesh().numTriangles())),
             qPrintable(question));
    QVERIFY(controller().active());
    QCOMPARE(controller().position(), 30);
    // Discard: the session ends, the document keeps no stepped mesh.
    answerNextBox("Discard", &question);
    trigger("actionEndStepping");
    QVERIFY(!controller().active());
    QVERIFY(!window_->document().hasMesh());
    QVERIFY2(!statusText().contains("Keep Stepped Mesh"), qPrintable(statusText()));
  }

  void endSteppingCanKeepAFinishedMesh() {
    QVERIFY(window_->openFile(FRONTMESH_SAMPLES "/e_shape.poly"));
    QVERIFY(stepper().startFromDocument());
    controller().runToEnd();
    QTRY_VERIFY_WITH_TIMEOUT(controller().done(), 60000);
    const int triangles = steppedMesh().numTriangles();
    QVERIFY2(statusText().contains("Keep Stepped Mesh"), qPrintable(statusText()));
    window_->setInteractive(true);
    QString question;
    answerNextBox("Keep", &question);
    trigger("actionEndStepping");
    QVERIFY2(question.contains("finished"), qPrintable(question));
    QVERIFY(!controller().active());
    QVERIFY(window_->document().hasMesh());
    QCOMPARE(window_->document().mesh()->numTriangles(), triangles);
    QVERIFY2(!statusText().contains("Keep Stepped Mesh"), qPrintable(statusText()));
  }

  void coordinatesHaveTheDigitsTheViewNeeds() {
    const QString message = "segments 3 and 4 cross at (0.30000000000000004, -1.2345678901234567)";
    QCOMPARE(roundCoordinates(message, 1e-3), QString("segments 3 and 4 cross at (0.3, -1.235)"));
    QCOMPARE(roundCoordinates(message, 1e-7),
             QString("segments 3 and 4 cross at (0.3, -1.2345679)"));
    QCOMPARE(roundCoordinates("vertex 7 at (2e-05, 12)", 0.01), QString("vertex 7 at (0, 12)"));
    // The Problems dock and the status line as the view is zoomed now.
    QVERIFY(window_->openFile(FRONTMESH_SAMPLES "/plate_with_holes.poly"));
    Domain bad = window_->document().domain();
    const BBox box = bad.bounds();
    const double y = box.min.y() + (box.max.y() - box.min.y()) / 3.0;  // many digits
    const int a = bad.addVertex(Vec2(box.min.x() - 1.0, y));
    const int b = bad.addVertex(Vec2(box.max.x() + 1.0, y));
    bad.addSegment(a, b);
    window_->document().undoStack()->push(
        new EditDomainCommand(window_->document(), "cross", std::move(bad)));
    window_->validateNow();
    const int decimals = coordinateDecimals(window_->view().worldPerPixel());
    QVERIFY(decimals < 6);
    static const QRegularExpression longNumber(QString(R"(\d\.\d{%1})").arg(decimals + 1));
    QVERIFY(!problemText().isEmpty());
    QVERIFY2(!problemText().contains(longNumber), qPrintable(problemText()));
    window_->document().undoStack()->undo();
  }

  void teachingShowsTheSelectedAlgorithmBeforeAnyStep() {
    QVERIFY(window_->openFile(FRONTMESH_SAMPLES "/e_shape.poly"));
    QVERIFY(!controller().active());
    auto* code = stepper().teaching().findChild<QListWidget*>("pseudoCode");
    QVERIFY(code && code->count() > 0);
    MeshOptions options = window_->document().options();
    options.algorithm = Algorithm::DivideAndConquer;
    window_->document().setOptions(options);
    QVERIFY2(code->item(0)->text().startsWith("divide("), qPrintable(code->item(0)->text()));
    options.algorithm = Algorithm::AdvancingFront;
    window_->document().setOptions(options);
    QVERIFY2(code->item(0)->text().startsWith("front"), qPrintable(code->item(0)->text()));
  }
};

QTEST_MAIN(TestWindowMessages)
#include "test_window_messages.moc"
