// Finding a problem by its numbers: hovering a boundary vertex, segment or hole names it as the
// file numbers it, with its coordinates to the view's scale, and the Display dock's Vertex
// Numbers labels the vertices once the view is zoomed in to few enough of them.
#include <QApplication>
#include <QLabel>
#include <QMouseEvent>
#include <QTest>

#include "support/editor_window.h"
#include "ui/document/document.h"
#include "ui/editor/pick_text.h"
#include "ui/layers/vertex_number_layer.h"
#include "ui/view/vtk_view.h"

using namespace fm;
using namespace fm::ui;

namespace {

// A square numbered from 1, as a .poly that counts from 1, with a hole point in the middle of a
// square hole.
Domain numberedSquare() {
  Domain d;
  d.idBase = 1;
  d.addLoop({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  d.addLoop({{0.4, 0.4}, {0.4, 0.6}, {0.6, 0.6}, {0.6, 0.4}});
  d.holes.push_back(Vec2(0.5, 0.5));
  return d;
}

}  // namespace

class TestVertexNumbers : public QObject, private test::EditorWindow {
  Q_OBJECT

  QString hoverText() { return window_->findChild<QLabel*>("hoverLabel")->text(); }
  VtkView& view() { return window_->view(); }

  // Sent to the view itself, not through the display's pointer, which other tests on the same
  // display may move.
  void hover(const Vec2& world) {
    const QPointF local = view().toWidget(world);
    QMouseEvent move(QEvent::MouseMove, local, view().mapToGlobal(local), Qt::NoButton,
                     Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(&view(), &move);
  }

 private slots:
  void initTestCase() { QVERIFY(showEditorWindow()); }
  void cleanupTestCase() { closeEditorWindow(); }
  void init() {
    window_->document().reset(numberedSquare(), nullptr, {}, "/somewhere/square.poly");
    // [-0.5, 1.5] in view: about 0.005 per pixel, so two or three decimals.
    view().setView(Vec2(0.5, 0.5), 2.0 / view().height());
  }

  void hoverNamesWhatIsUnderTheCursor() {
    hover(Vec2(1, 0));
    QCOMPARE(hoverText(), QString("vertex 2 (1, 0)"));
    // The bottom side, vertex 1 to 2, is segment 1 in the file.
    hover(Vec2(0.5, 0.0));
    QCOMPARE(hoverText(), QString("segment 1: vertices 1 (0, 0) and 2 (1, 0)"));
    hover(Vec2(0.5, 0.5));
    QCOMPARE(hoverText(), QString("hole 1 (0.5, 0.5)"));
    // Nothing there: nothing named.
    hover(Vec2(0.25, 0.75));
    QVERIFY2(hoverText().isEmpty(), qPrintable(hoverText()));
    // A hole vertex, numbered after the outer loop's four.
    hover(Vec2(0.6, 0.6));
    QCOMPARE(hoverText(), QString("vertex 7 (0.6, 0.6)"));
  }

  // Coordinates carry as many decimals as the view's scale tells apart.
  void hoverCoordinatesFollowTheScale() {
    const Domain d = numberedSquare();
    DomainPick pick;
    pick.kind = DomainPick::Kind::Vertex;
    pick.id = 4;  // (0.4, 0.4)
    Domain shifted = d;
    shifted.vertices[4].position = Vec2(0.4123456789, 0.4);
    QCOMPARE(pickText(shifted, pick, 1e-2), QString("vertex 5 (0.41, 0.4)"));
    QCOMPARE(pickText(shifted, pick, 1e-5), QString("vertex 5 (0.41235, 0.4)"));
    Domain zeroBased = d;
    zeroBased.idBase = 0;
    QCOMPARE(pickText(zeroBased, pick, 1e-2), QString("vertex 4 (0.4, 0.4)"));
  }

  void vertexNumbersShowWhenZoomedIn() {
    auto* layer = view().findChild<VertexNumberLayer*>();
    if (!layer) layer = window_->findChild<VertexNumberLayer*>();
    QVERIFY(layer);
    QVERIFY(layer->labelled().empty());  // off by default
    trigger("actionShowVertexNumbers");
    QCOMPARE(layer->labelled().size(), size_t(8));
    // Zoomed in on one corner: only what is in view.
    view().setView(Vec2(1, 1), 0.0005);
    QCOMPARE(layer->labelled(), std::vector<int>{2});
    // A domain with more vertices in view than can be read: none until zoomed in.
    Domain dense;
    std::vector<Vec2> loop;
    for (int i = 0; i < 4 * VertexNumberLayer::kMaxLabels; ++i) {
      const double t = 2 * 3.14159265358979 * i / (4 * VertexNumberLayer::kMaxLabels);
      loop.push_back(Vec2(std::cos(t), std::sin(t)));
    }
    dense.addLoop(loop);
    window_->document().reset(dense, nullptr, {}, {});
    view().fitToData();
    QVERIFY(layer->labelled().empty());
    view().setView(Vec2(1, 0), 0.0005);
    QVERIFY(!layer->labelled().empty());
    QVERIFY(static_cast<int>(layer->labelled().size()) <= VertexNumberLayer::kMaxLabels);
    trigger("actionShowVertexNumbers");
    QVERIFY(layer->labelled().empty());
  }
};

QTEST_MAIN(TestVertexNumbers)
#include "test_vertex_numbers.moc"
