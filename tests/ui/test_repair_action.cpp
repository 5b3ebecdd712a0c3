// Repair in the editor: Edit > Repair Domain (and the Problems dock's button) fixes a domain's
// errors as one undo step and lists each change it made, numbered as the file numbers them.
#include <QDoubleSpinBox>
#include <QLabel>
#include <QListWidget>
#include <QTest>
#include <QToolButton>

#include "core/domain/validate.h"
#include "support/editor_window.h"
#include "ui/document/document.h"
#include "ui/panels/problems_panel.h"
#include "ui/view/vtk_view.h"

using namespace fm;
using namespace fm::ui;

namespace {

// A bow tie closed through a copy of its first vertex: segments 1 and 3 cross at (0.5, 0.5), and
// vertex 5 lies on vertex 1 (numbered from 1, as in a .poly that counts from 1).
Domain crossingWithDuplicate() {
  Domain d;
  d.idBase = 1;
  for (Vec2 p : {Vec2(0, 0), Vec2(1, 1), Vec2(1, 0), Vec2(0, 1), Vec2(0, 0)}) d.addVertex(p);
  for (int i = 0; i < 4; ++i) d.addSegment(i, i + 1);
  return d;
}

// The unit square with a gap of 0.01 at its first corner: its last segment ends at (0, 0.01).
Domain squareWithGap() {
  Domain d;
  for (Vec2 p : {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1), Vec2(0, 0.01)}) d.addVertex(p);
  for (int i = 0; i < 4; ++i) d.addSegment(i, i + 1);
  return d;
}

QStringList texts(const QListWidget& list) {
  QStringList lines;
  for (int i = 0; i < list.count(); ++i) lines << list.item(i)->text();
  return lines;
}

}  // namespace

class TestRepairAction : public QObject, private test::EditorWindow {
  Q_OBJECT

  QString statusText() { return window_->findChild<QLabel*>("messageLabel")->text(); }
  QListWidget& repairList() {
    return *window_->problemsPanel().findChild<QListWidget*>("repairList");
  }

 private slots:
  void initTestCase() { QVERIFY(showEditorWindow()); }
  void cleanupTestCase() { closeEditorWindow(); }

  void repairIsOneUndoStep() {
    const Domain original = crossingWithDuplicate();
    Document& document = window_->document();
    document.reset(original, nullptr, {}, "/somewhere/bowtie.poly");
    window_->validateNow();
    QVERIFY(hasErrors(window_->issues()));
    QAction* repair = window_->action("actionRepair");
    QVERIFY(repair->isEnabled());
    // The Problems dock's button is the same action.
    auto* button = window_->problemsPanel().findChild<QToolButton*>("repairButton");
    QVERIFY(button);
    QCOMPARE(button->defaultAction(), repair);
    QVERIFY(repairList().isHidden());

    button->click();
    QVERIFY(!hasErrors(validate(document.domain())));
    QVERIFY(!hasErrors(window_->issues()));
    QCOMPARE(document.undoStack()->count(), 1);
    QVERIFY(!repair->isEnabled());
    // Every change, located, with the file's numbers.
    const QStringList changes = texts(repairList());
    QCOMPARE(window_->problemsPanel().repairChangeCount(), changes.size());
    QVERIFY(!repairList().isHidden());
    QVERIFY2(changes.filter("merged vertices 1 and 5").size() == 1, qPrintable(changes.join('\n')));
    QVERIFY2(changes.filter("split segments 1 and 3").size() == 1, qPrintable(changes.join('\n')));
    QVERIFY2(changes.filter("(0.5, 0.5)").size() == 1, qPrintable(changes.join('\n')));
    QCOMPARE(changes.size(), 2);
    QCOMPARE(statusText(), QString("Repaired: 2 changes; the domain is valid."));

    // Clicking a change shows where it was made.
    repairList().scrollToItem(repairList().item(0));
    const QRect row = repairList().visualItemRect(repairList().item(0));
    QTest::mouseClick(repairList().viewport(), Qt::LeftButton, {}, row.center());
    QVERIFY(window_->view().visibleBox().diagonal() < 0.5 * original.bounds().diagonal());

    // Undone: the domain as it was, its errors back, the list of changes gone with the repair.
    document.undoStack()->undo();
    QVERIFY(sameDomain(document.domain(), original));
    window_->validateNow();
    QVERIFY(hasErrors(window_->issues()));
    QVERIFY(repair->isEnabled());
    QVERIFY(repairList().isHidden());
    document.undoStack()->redo();
    QVERIFY(!hasErrors(validate(document.domain())));
  }

  // The gap tolerance beside Repair: none by default (the gap stays, and the status line says
  // how to close it); above the gap's width the repair joins the loose ends.
  void closesAGapUnderTheTolerance() {
    const Domain original = squareWithGap();
    Document& document = window_->document();
    document.reset(original, nullptr, {}, "/somewhere/gap.poly");
    window_->validateNow();
    QVERIFY(hasErrors(window_->issues()));
    auto* tolerance = window_->problemsPanel().findChild<QDoubleSpinBox*>("repairToleranceBox");
    QVERIFY(tolerance);
    QCOMPARE(tolerance->value(), 0.0);
    QCOMPARE(window_->problemsPanel().repairTolerance(), 0.0);
    trigger("actionRepair");
    QVERIFY(sameDomain(document.domain(), original));
    QCOMPARE(document.undoStack()->count(), 0);
    QVERIFY2(statusText().contains("Close gaps under"), qPrintable(statusText()));

    // Below the gap's width: still nothing; above it, one undo step that closes the loop.
    tolerance->setValue(0.005);
    trigger("actionRepair");
    QCOMPARE(document.undoStack()->count(), 0);
    tolerance->setValue(0.02);
    QCOMPARE(window_->problemsPanel().repairTolerance(), 0.02);
    trigger("actionRepair");
    QCOMPARE(document.undoStack()->count(), 1);
    QVERIFY(!hasErrors(validate(document.domain())));
    const QStringList changes = texts(repairList());
    QVERIFY2(changes.filter("gap").size() == 1, qPrintable(changes.join('\n')));
    document.undoStack()->undo();
    QVERIFY(sameDomain(document.domain(), original));
    tolerance->setValue(0.0);
  }

  void aValidDomainIsLeftAlone() {
    QVERIFY(window_->openFile(FRONTMESH_SAMPLES "/plate_with_holes.poly"));
    QVERIFY(!window_->action("actionRepair")->isEnabled());
    const Domain before = window_->document().domain();
    QVERIFY(!window_->repair());
    QVERIFY(sameDomain(window_->document().domain(), before));
    QCOMPARE(window_->document().undoStack()->count(), 0);
    QVERIFY2(statusText().contains("Nothing to repair"), qPrintable(statusText()));
  }
};

QTEST_MAIN(TestRepairAction)
#include "test_repair_action.moc"
