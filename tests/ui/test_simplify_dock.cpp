// Simplifying loops from the Boundary dock: the selected loops or all of them, within the
// tolerance, as one undo step with a report of what went; a refusal when nothing can be done.
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QRadioButton>
#include <QSignalSpy>
#include <QTest>
#include <cmath>

#include "core/domain/validate.h"
#include "support/editor_window.h"
#include "ui/document/document.h"
#include "ui/editor/boundary_editor.h"
#include "ui/panels/boundary_panel.h"

using namespace fm;
using namespace fm::ui;

namespace {

// The unit square whose bottom edge runs through 9 collinear vertices (13 in all), and a square
// hole whose sides each have a collinear midpoint (8 in all): 21 vertices, 13 of them removable.
Domain detailedSquareWithHole() {
  Domain d;
  std::vector<Vec2> outer;
  for (int i = 0; i < 10; ++i) outer.push_back(Vec2(0.1 * i, 0));
  for (Vec2 p : {Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)}) outer.push_back(p);
  d.addLoop(outer, 1);
  d.addLoop({Vec2(0.4, 0.4), Vec2(0.4, 0.5), Vec2(0.4, 0.6), Vec2(0.5, 0.6), Vec2(0.6, 0.6),
             Vec2(0.6, 0.5), Vec2(0.6, 0.4), Vec2(0.5, 0.4)},
            2);
  d.holes.push_back(Vec2(0.5, 0.5));
  return d;
}

}  // namespace

class TestSimplifyDock : public QObject, private test::EditorWindow {
  Q_OBJECT

  BoundaryPanel& panel() { return *window_->findChild<BoundaryPanel*>(); }
  template <class W>
  W& child(const char* name) {
    auto* w = panel().findChild<W*>(name);
    if (!w) qFatal("no %s", name);
    return *w;
  }
  QString report() { return child<QLabel>("simplifyReport").text(); }

 private slots:
  void initTestCase() { QVERIFY(showEditorWindow()); }
  void cleanupTestCase() { closeEditorWindow(); }

  // Until set, the tolerance is 0.2% of the domain's diagonal; once set, it stays.
  void theToleranceFollowsTheDomainUntilSet() {
    Document& document = window_->document();
    Domain big;
    big.addLoop({Vec2(0, 0), Vec2(300, 0), Vec2(300, 400), Vec2(0, 400)}, 1);
    document.reset(big, nullptr, {}, QString());
    auto& tolerance = child<QDoubleSpinBox>("simplifyToleranceBox");
    QCOMPARE(tolerance.value(), 1.0);
    document.reset(detailedSquareWithHole(), nullptr, {}, QString());
    QVERIFY(std::abs(tolerance.value() - 0.002 * std::sqrt(2.0)) < 1e-6);  // 6 decimals shown
    tolerance.setValue(0.5);
    document.reset(big, nullptr, {}, QString());
    QCOMPARE(tolerance.value(), 0.5);
  }

  void simplifiesTheSelectedLoopThenAll() {
    const Domain original = detailedSquareWithHole();
    QVERIFY(!hasErrors(validate(original)));
    Document& document = window_->document();
    document.reset(original, nullptr, {}, "/somewhere/detailed.poly");
    child<QDoubleSpinBox>("simplifyToleranceBox").setValue(0.001);

    // Only the hole: one of its vertices selected.
    DomainSelection hole;
    hole.vertices.insert(15);
    window_->editor().setSelection(hole);
    child<QRadioButton>("simplifySelectedLoops").click();
    child<QPushButton>("simplifyButton").click();
    QCOMPARE(document.domain().vertices.size(), size_t{17});
    QCOMPARE(document.undoStack()->count(), 1);
    QVERIFY2(report().contains("Removed 4 of 21 vertices from 1 loop"), qPrintable(report()));
    QVERIFY(child<QLabel>("simplifyReport").isVisible());
    QVERIFY(!hasErrors(validate(document.domain())));
    QCOMPARE(document.domain().holes, original.holes);

    document.undoStack()->undo();
    QVERIFY(sameDomain(document.domain(), original));
    child<QRadioButton>("simplifyAllLoops").click();
    child<QPushButton>("simplifyButton").click();
    QCOMPARE(document.domain().vertices.size(), size_t{8});
    QCOMPARE(document.domain().segments.size(), size_t{8});
    QVERIFY2(report().contains("Removed 13 of 21 vertices from 2 loops"), qPrintable(report()));
    QCOMPARE(document.undoStack()->count(), 1);
  }

  void refusesWithAMessageWhenNothingCanGo() {
    Document& document = window_->document();
    document.reset(detailedSquareWithHole(), nullptr, {}, "/somewhere/detailed.poly");
    QSignalSpy failed(&panel(), &BoundaryPanel::failed);
    // "Selected loops" with nothing selected.
    window_->editor().clearSelection();
    child<QRadioButton>("simplifySelectedLoops").click();
    QVERIFY(!panel().simplify());
    QCOMPARE(failed.count(), 1);
    QVERIFY(failed.last().at(1).toString().contains("Select a vertex or segment"));
    // Once simplified, nothing is left within the tolerance.
    child<QRadioButton>("simplifyAllLoops").click();
    QVERIFY(panel().simplify());
    const Domain simplified = document.domain();
    QVERIFY(!panel().simplify());
    QCOMPARE(failed.count(), 2);
    QVERIFY2(failed.last().at(1).toString().contains("Nothing to simplify"),
             qPrintable(failed.last().at(1).toString()));
    QVERIFY(sameDomain(document.domain(), simplified));
    QCOMPARE(document.undoStack()->count(), 1);
  }
};

QTEST_MAIN(TestSimplifyDock)
#include "test_simplify_dock.moc"
