// Refining a selection in the editor: the worst histogram bar's triangles, or a box of the
// Select Triangles tool, refined by Mesh > Refine Selected Triangles as one undo step.
#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QTest>
#include <algorithm>
#include <limits>

#include "core/mesh/verify_topology.h"
#include "core/quality/triangle_quality.h"
#include "support/editor_window.h"
#include "ui/document/document.h"
#include "ui/editor/boundary_editor.h"
#include "ui/layers/mesh_layer.h"
#include "ui/panels/quality_panel.h"
#include "ui/view/vtk_view.h"

using namespace fm;
using namespace fm::ui;

namespace {

double smallestAngle(const TriMesh& mesh) {
  double least = std::numeric_limits<double>::infinity();
  for (const Triangle& t : mesh.triangles)
    least = std::min(least, minAngleDegrees(mesh.point(t[0]), mesh.point(t[1]), mesh.point(t[2])));
  return least;
}

bool sameMesh(const TriMesh& a, const TriMesh& b) {
  return a.points == b.points && a.triangles == b.triangles && a.tags == b.tags &&
         a.segments.size() == b.segments.size();
}

}  // namespace

class TestRefineSelection : public QObject, private test::EditorWindow {
  Q_OBJECT

  QualityPanel& panel() { return window_->qualityPanel(); }

  void meshSample(const char* name) {
    QVERIFY(window_->openFile(QStringLiteral(FRONTMESH_SAMPLES "/") + name));
    QVERIFY(window_->meshNow());
    QVERIFY(window_->document().hasMesh());
  }

  // The refined mesh conforms to its domain, keeps Rivara's angle bound, and undo puts back the
  // very mesh it replaced; redo the refined one.
  void checkRefinement(const std::shared_ptr<const TriMesh>& before, int selected) {
    Document& document = window_->document();
    const std::shared_ptr<const TriMesh> after = document.mesh();
    QVERIFY(after != before);
    QVERIFY2(
        after->numTriangles() >= before->numTriangles() + selected,
        qPrintable(QString("%1 -> %2").arg(before->numTriangles()).arg(after->numTriangles())));
    const TopologyReport topology = verifyTopology(*after, document.domain());
    QVERIFY2(topology.ok(), topology.summary(3).c_str());
    QVERIFY(smallestAngle(*after) >= 0.5 * smallestAngle(*before) - 1e-9);
    // The histogram counts the new mesh, and the selection is gone with the old one.
    QCOMPARE(panel().values().size(), static_cast<size_t>(after->numTriangles()));
    QVERIFY(panel().selectedTriangles().empty());
    QVERIFY(!window_->action("actionRefine")->isEnabled());

    trigger("actionUndo");
    QCOMPARE(document.mesh(), before);
    QVERIFY(sameMesh(*document.mesh(), *before));
    QCOMPARE(panel().values().size(), static_cast<size_t>(before->numTriangles()));
    trigger("actionRedo");
    QCOMPARE(document.mesh(), after);
  }

 private slots:
  void initTestCase() { QVERIFY(showEditorWindow()); }
  void cleanupTestCase() { closeEditorWindow(); }

  void refineTheWorstBar() {
    meshSample("plate_with_holes.poly");
    Document& document = window_->document();
    const std::shared_ptr<const TriMesh> before = document.mesh();
    QVERIFY(!window_->action("actionRefine")->isEnabled());
    // The radius ratio's worst bar is the lowest one that holds triangles.
    int worst = 0;
    while (worst < panel().histogram().bins() && panel().trianglesInBin(worst).empty()) ++worst;
    QVERIFY(worst < panel().histogram().bins());
    panel().selectBin(worst);
    const int selected = static_cast<int>(panel().trianglesInBin(worst).size());
    QCOMPARE(static_cast<int>(panel().selectedTriangles().size()), selected);
    // Shown in the view and counted in the dock.
    QCOMPARE(static_cast<int>(window_->meshLayer().highlight().size()), selected);
    auto* label = panel().findChild<QLabel*>("triangleSelectionLabel");
    QVERIFY(label->text().contains(QString::number(selected)));
    QVERIFY(panel().findChild<QPushButton*>("refineButton")->isEnabled());

    const int steps = document.undoStack()->count();
    trigger("actionRefine");
    QCOMPARE(document.undoStack()->count(), steps + 1);
    checkRefinement(before, selected);
  }

  void refineABoxByRedGreen() {
    meshSample("square_circle_hole.poly");
    Document& document = window_->document();
    const std::shared_ptr<const TriMesh> before = document.mesh();
    trigger("actionToolSelectTriangles");
    QCOMPARE(window_->editor().tool(), BoundaryEditor::Tool::SelectTriangles);
    // A box over the lower left quarter of the mesh, dragged in the view.
    const BBox bounds = before->bounds();
    const Vec2 a = bounds.min;
    const Vec2 b = bounds.min + 0.5 * (bounds.max - bounds.min);
    VtkView& view = window_->view();
    const QPoint pa = view.toWidget(a).toPoint() + QPoint(-2, 2);
    const QPoint pb = view.toWidget(b).toPoint();
    QTest::mousePress(&view, Qt::LeftButton, {}, pa);
    QTest::mouseMove(&view, (pa + pb) / 2);
    QTest::mouseMove(&view, pb);
    QTest::mouseRelease(&view, Qt::LeftButton, {}, pb);
    const std::vector<int> selected = panel().selectedTriangles();
    QVERIFY(!selected.empty());
    QVERIFY(static_cast<int>(selected.size()) < before->numTriangles());
    for (int t : selected) {
      const Triangle& c = before->triangle(t);
      const Vec2 centre = (before->point(c[0]) + before->point(c[1]) + before->point(c[2])) / 3.0;
      QVERIFY(centre.x() <= b.x() + 1e-6 * bounds.diagonal());
      QVERIFY(centre.y() <= b.y() + 1e-6 * bounds.diagonal());
    }
    // A click on one of them with Ctrl takes it out again.
    const Triangle& first = before->triangle(selected.front());
    const Vec2 inside =
        (before->point(first[0]) + before->point(first[1]) + before->point(first[2])) / 3.0;
    panel().selectTriangleAt(inside, true);
    QCOMPARE(panel().selectedTriangles().size(), selected.size() - 1);

    auto* method = panel().findChild<QComboBox*>("refineMethodBox");
    method->setCurrentIndex(method->findData(static_cast<int>(RefineMethod::RedGreen)));
    QCOMPARE(panel().refineMethod(), RefineMethod::RedGreen);
    const int count = static_cast<int>(panel().selectedTriangles().size());
    QTest::mouseClick(panel().findChild<QPushButton*>("refineButton"), Qt::LeftButton);
    // Red splits each selected triangle into four.
    QVERIFY(document.mesh()->numTriangles() >= before->numTriangles() + 3 * count);
    checkRefinement(before, count);
    trigger("actionToolSelect");
  }

  void nothingSelectedRefusesWithAMessage() {
    meshSample("e_shape.poly");
    const std::shared_ptr<const TriMesh> before = window_->document().mesh();
    QVERIFY(!panel().refineSelection());
    QCOMPARE(window_->document().mesh(), before);
  }
};

QTEST_MAIN(TestRefineSelection)
#include "test_refine_selection.moc"
