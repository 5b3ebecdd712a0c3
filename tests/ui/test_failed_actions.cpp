// A failed open, mesh or improvement never changes the document: its domain, mesh, options,
// file, history and modified state are what they were before.
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include "support/editor_window.h"
#include "ui/document/document.h"
#include "ui/document/document_commands.h"
#include "ui/panels/mesher_panel.h"
#include "ui/stepper/improve_panel.h"

using namespace fm;
using namespace fm::ui;

class TestFailedActions : public QObject, private test::EditorWindow {
  Q_OBJECT

  struct Snapshot {
    Domain domain;
    std::shared_ptr<const TriMesh> mesh;
    MeshOptions options;
    QString filePath;
    int undoIndex = 0;
    int undoCount = 0;
    bool modified = false;
  };

  Snapshot snapshot() {
    Document& d = window_->document();
    return {d.domain(),
            d.mesh(),
            d.options(),
            d.filePath(),
            d.undoStack()->index(),
            d.undoStack()->count(),
            d.isModified()};
  }

  void verifyUnchanged(const Snapshot& before) {
    const Snapshot now = snapshot();
    QVERIFY(sameDomain(now.domain, before.domain));
    QCOMPARE(now.mesh, before.mesh);
    QCOMPARE(now.options.algorithm, before.options.algorithm);
    QCOMPARE(now.options.size.h, before.options.size.h);
    QCOMPARE(now.filePath, before.filePath);
    QCOMPARE(now.undoIndex, before.undoIndex);
    QCOMPARE(now.undoCount, before.undoCount);
    QCOMPARE(now.modified, before.modified);
  }

  // The plate, meshed, with one vertex moved after: a mesh, a history and unsaved changes.
  void editedPlate() {
    QVERIFY(window_->openFile(FRONTMESH_SAMPLES "/plate_with_holes.poly"));
    QVERIFY(window_->meshNow());
    Document& d = window_->document();
    const Vec2 p = d.domain().point(0);
    d.undoStack()->push(
        new MovePointsCommand(d, {0}, {}, {p}, {p + Vec2(0.01, 0.0)}, nextDragId()));
    QVERIFY(d.isModified());
  }

 private slots:
  void initTestCase() { QVERIFY(showEditorWindow()); }
  void cleanupTestCase() { closeEditorWindow(); }

  void failedOpen() {
    editedPlate();
    const Snapshot before = snapshot();
    QTemporaryDir dir;
    const QString bad = dir.filePath("bad.poly");
    QFile file(bad);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("4 2 0 0\n1 0 0\n2 1 0\nnot a vertex\n");
    file.close();
    QVERIFY(!window_->openFile(bad));
    verifyUnchanged(before);
    QVERIFY(!window_->openFile(dir.filePath("missing.poly")));
    verifyUnchanged(before);
  }

  void refusedMesh() {
    QVERIFY(window_->openFile(FRONTMESH_TEST_DATA "/bowtie.poly"));
    // The options as the Mesher dock shows them (a run takes the dock's options first).
    MeshOptions options = window_->document().options();
    options.size.h = 0.05;
    window_->document().setOptions(options);
    const Snapshot before = snapshot();
    QVERIFY(!window_->meshNow());
    verifyUnchanged(before);
    // On the worker, as the Mesh button runs it.
    window_->mesherPanel().startMeshing();
    QTRY_VERIFY_WITH_TIMEOUT(!window_->mesherPanel().isMeshing(), 60000);
    verifyUnchanged(before);
  }

  void refusedMeshKeepsTheOldMesh() {
    editedPlate();
    // An edit that makes the domain invalid: one vertex dragged across the plate.
    Document& d = window_->document();
    const Vec2 p = d.domain().point(0);
    const BBox box = d.domain().bounds();
    d.undoStack()->push(
        new MovePointsCommand(d, {0}, {}, {p}, {box.max + box.size()}, nextDragId()));
    window_->validateNow();
    const Snapshot before = snapshot();
    QVERIFY(before.mesh);
    window_->mesherPanel().startMeshing();
    QTRY_VERIFY_WITH_TIMEOUT(!window_->mesherPanel().isMeshing(), 60000);
    verifyUnchanged(before);
  }

  void failedOpenLeavesAnImprovementRunOpen() {
    editedPlate();
    const Snapshot before = snapshot();
    ImprovePanel& improve = window_->improvePanel();
    improve.setOperation("smart");
    QVERIFY(improve.open());
    improve.step();
    QVERIFY(!window_->openFile("/no/such/file.poly"));
    QVERIFY(improve.isOpen());
    verifyUnchanged(before);
    // Applied, the run is one step; undone, the document is as before it.
    improve.apply();
    QCOMPARE(window_->document().undoStack()->count(), before.undoCount + 1);
    window_->document().undoStack()->undo();
    QCOMPARE(window_->document().mesh(), before.mesh);
    QCOMPARE(window_->document().undoStack()->index(), before.undoIndex);
  }
};

QTEST_MAIN(TestFailedActions)
#include "test_failed_actions.moc"
