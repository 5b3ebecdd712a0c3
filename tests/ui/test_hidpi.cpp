// The view at a device pixel ratio of 2: VTK renders in device pixels, everything the user
// touches stays in logical pixels.
#include <vtkGenericOpenGLRenderWindow.h>

#include <QAction>
#include <QApplication>
#include <QStandardPaths>
#include <QTest>

#include "ui/document/document.h"
#include "ui/editor/boundary_editor.h"
#include "ui/main_window.h"
#include "ui/view/vtk_view.h"

using namespace fm;
using namespace fm::ui;

class TestHiDpi : public QObject {
  Q_OBJECT

  MainWindow* window_ = nullptr;
  VtkView& view() { return window_->view(); }
  QPoint at(const Vec2& p) { return view().toWidget(p).toPoint(); }

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    window_ = new MainWindow(false);
    window_->setInteractive(false);
    window_->resize(1200, 800);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_));
    QCOMPARE(view().devicePixelRatioF(), 2.0);
  }

  void cleanupTestCase() { delete window_; }

  void rendersInDevicePixels() {
    const QImage image = view().grabFramebuffer();
    QCOMPARE(image.size(), view().size() * 2);
    const int* size = view().renderWindow()->GetSize();
    QCOMPARE(size[0], 2 * view().width());
    QCOMPARE(size[1], 2 * view().height());
    // Text (colour bar, chart labels) scales with the ratio.
    QCOMPARE(view().renderWindow()->GetDPI(), 144);
  }

  void drawsAndPicksInLogicalPixels() {
    window_->document().reset({}, nullptr, {}, {});
    view().setView(Vec2(0.5, 0.5), 2.0 / view().height());
    window_->action("actionToolOuter")->trigger();
    for (const Vec2& p : {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1), Vec2(0, 0)})
      QTest::mouseClick(&view(), Qt::LeftButton, {}, at(p));
    const Domain& d = window_->document().domain();
    QCOMPARE(d.vertices.size(), size_t(4));
    const double slack = 2.0 * view().worldPerPixel();
    QVERIFY((d.point(2) - Vec2(1, 1)).norm() < slack);
    window_->action("actionToolSelect")->trigger();
    QTest::mouseClick(&view(), Qt::LeftButton, {}, at({1, 1}) + QPoint(5, 5));
    QCOMPARE(window_->editor().selection().vertices, std::set<int>{2});
    // The world under the cursor does not depend on the ratio: the view is 2 world units high.
    const Vec2 top = view().toWorld(QPointF(view().width() / 2.0, 0));
    const Vec2 bottom = view().toWorld(QPointF(view().width() / 2.0, view().height()));
    QVERIFY(std::abs((top - bottom).norm() - 2.0) < 1e-9);
  }
};

int main(int argc, char** argv) {
  // Must be set before the application exists.
  qputenv("QT_SCALE_FACTOR", "2");
  QApplication app(argc, argv);
  TestHiDpi test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_hidpi.moc"
