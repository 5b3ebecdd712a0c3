// The view in small and normal windows: the default dock layout leaves the view most of a small
// window (a saved layout is kept while it leaves the view 40 % of the window, else it gives way
// to the default), the dock tabs' titles are whole at the default size, the colour bar and the
// partition legend sit in the view's top right corner on a backing that just holds them, the bar's
// length follows the view's height within bounds, the fitted mesh stays clear of them, and a view
// too small for both does not show them.
#include <QApplication>
#include <QDockWidget>
#include <QSettings>
#include <QStandardPaths>
#include <QTabBar>
#include <QTest>
#include <algorithm>
#include <memory>

#include "core/pipeline/mesh_pipeline.h"
#include "ui/document/document.h"
#include "ui/document/document_io.h"
#include "ui/layers/mesh_layer.h"
#include "ui/main_window.h"
#include "ui/view/vtk_view.h"

using namespace fm;
using namespace fm::ui;

namespace {

QSize parseSize(const char* text) {
  const QStringList parts = QString(text).split('x');
  return {parts[0].toInt(), parts[1].toInt()};
}

// The fitted mesh on screen, in the view's logical pixels.
QRectF meshOnScreen(const VtkView& view, const BBox& bounds) {
  const QPointF a = view.toWidget(bounds.min);
  const QPointF b = view.toWidget(bounds.max);
  return QRectF(a, b).normalized();
}

// The box of the dark pixels (text, outline, the bar's dark end) in `area` of the view's image.
QRect inkIn(const QImage& image, const QRect& area) {
  QRect ink;
  const QRect inside = area.intersected(image.rect());
  for (int y = inside.top(); y <= inside.bottom(); ++y)
    for (int x = inside.left(); x <= inside.right(); ++x)
      if (qGray(image.pixel(x, y)) < 140) ink |= QRect(x, y, 1, 1);
  return ink;
}

// What is drawn of a legend lies inside its backing, and reaches within a small padding of each
// of its sides: the backing fits what it holds.
// "x,y wxh", for failure messages.
QString rectText(const QRectF& r) {
  return QString("%1,%2 %3x%4").arg(r.x()).arg(r.y()).arg(r.width()).arg(r.height());
}

void checkFits(const QImage& image, const QRectF& box, double padding) {
  const QRect around = box.toAlignedRect().adjusted(-6, -6, 6, 6);
  const QRect ink = inkIn(image, around);
  QVERIFY(!ink.isEmpty());
  const QRect inside = box.toAlignedRect().adjusted(-1, -1, 1, 1);
  QVERIFY2(
      inside.contains(ink),
      qPrintable(QString("drawn %1 outside the backing %2").arg(rectText(ink), rectText(box))));
  const double gaps[4] = {ink.left() - box.left(), box.right() - (ink.right() + 1),
                          ink.top() - box.top(), box.bottom() - (ink.bottom() + 1)};
  for (double gap : gaps)
    QVERIFY2(gap <= padding, qPrintable(QString("%1 px between the backing and what it holds (at "
                                                "most %2): %3 %4 %5 %6")
                                            .arg(gap)
                                            .arg(padding)
                                            .arg(gaps[0])
                                            .arg(gaps[1])
                                            .arg(gaps[2])
                                            .arg(gaps[3])));
}

}  // namespace

class TestViewLayout : public QObject {
  Q_OBJECT

  std::unique_ptr<MainWindow> window_;

  // A window of this size with the default layout, showing the plate meshed.
  void openWindow(QSize size, Algorithm algorithm, MeshLayer::Colouring colouring) {
    window_ = std::make_unique<MainWindow>(false);
    window_->setInteractive(false);
    window_->resize(size);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QVERIFY(window_->openFile(FRONTMESH_SAMPLES "/plate_with_holes.poly"));
    MeshOptions options = window_->document().options();
    options.algorithm = algorithm;
    options.partition.leafTriangles = 400;
    window_->document().setOptions(options);
    QVERIFY(window_->meshNow());
    window_->setColouring(colouring);
    QTest::qWait(50);
    QVERIFY(window_->view().isFitted());
  }

  // The legend's box lies inside the view, clear of the fitted mesh.
  void checkBesideTheMesh(const QRectF& box) {
    const VtkView& view = window_->view();
    const QRectF mesh = meshOnScreen(view, window_->meshLayer().bounds());
    QVERIFY(QRectF(0, 0, view.width(), view.height()).contains(box));
    QVERIFY2(
        !box.intersects(mesh),
        qPrintable(QString("the legend %1 covers the mesh %2").arg(rectText(box), rectText(mesh))));
  }

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void cleanup() { window_.reset(); }

  void viewKeepsMostOfTheWindow_data() {
    QTest::addColumn<QSize>("size");
    for (const char* size : {"800x600", "1024x700", "1280x800", "1400x900"})
      QTest::newRow(size) << parseSize(size);
  }

  void viewKeepsMostOfTheWindow() {
    QFETCH(QSize, size);
    openWindow(size, Algorithm::AdvancingFront, MeshLayer::Colouring::Quality);
    const VtkView& view = window_->view();
    QVERIFY2(
        view.width() >= 0.4 * window_->width(),
        qPrintable(
            QString("the view is %1 of %2 pixels wide").arg(view.width()).arg(window_->width())));
    // Every dock is still there, on one side or the other.
    for (QDockWidget* dock : window_->findChildren<QDockWidget*>())
      QVERIFY2(!dock->isFloating() && window_->dockWidgetArea(dock) != Qt::NoDockWidgetArea,
               qPrintable(dock->objectName()));
  }

  void colourBarFitsBesideTheMesh_data() {
    QTest::addColumn<QSize>("size");
    for (const char* size : {"800x600", "1024x700", "1400x900"})
      QTest::newRow(size) << parseSize(size);
  }

  void colourBarFitsBesideTheMesh() {
    QFETCH(QSize, size);
    openWindow(size, Algorithm::AdvancingFront, MeshLayer::Colouring::Quality);
    const VtkView& view = window_->view();
    const ColourBar& bar = window_->meshLayer().colourBar();
    QVERIFY(bar.isShown());
    checkBesideTheMesh(bar.box());
    // A share of the view's height, within bounds.
    QCOMPARE(bar.bar().height(), std::clamp(ColourBar::kShareOfHeight * view.height(),
                                            ColourBar::kMinLength, ColourBar::kMaxLength));
    QCOMPARE(bar.labels().front(), QString("0.00"));
    QCOMPARE(bar.labels().back(), QString("1.00"));
    QCOMPARE(bar.labels().size(), size_t(6));
    checkFits(window_->viewImage(), bar.box(), 12);
  }

  void partitionLegendFitsBesideTheMesh_data() {
    QTest::addColumn<QSize>("size");
    for (const char* size : {"800x600", "1400x900"}) QTest::newRow(size) << parseSize(size);
  }

  void partitionLegendFitsBesideTheMesh() {
    QFETCH(QSize, size);
    openWindow(size, Algorithm::DivideAndConquer, MeshLayer::Colouring::Partition);
    const ColourLegend& legend = window_->meshLayer().legend();
    QVERIFY(legend.isVisible());
    QVERIFY(!window_->meshLayer().colourBar().isShown());
    checkBesideTheMesh(legend.box());
    checkFits(window_->viewImage(), legend.box(), 12);
  }

  void resizedFitStaysClearOfTheBar() {
    openWindow({1400, 900}, Algorithm::AdvancingFront, MeshLayer::Colouring::Quality);
    const VtkView& view = window_->view();
    const int before = view.width();
    window_->resize(1024, 700);
    QTRY_VERIFY(view.width() < before);
    QTest::qWait(20);
    QVERIFY(view.isFitted());
    QVERIFY(window_->meshLayer().colourBar().isShown());
    checkBesideTheMesh(window_->meshLayer().colourBar().box());
  }

  void smallViewsShortenOrHideTheBar_data() {
    QTest::addColumn<QSize>("size");
    QTest::addColumn<bool>("shown");
    QTest::addColumn<size_t>("labels");
    QTest::newRow("narrow") << QSize(180, 400) << false << size_t(0);
    QTest::newRow("low") << QSize(600, 160) << true << size_t(3);
    QTest::newRow("lower still") << QSize(600, 100) << false << size_t(0);
  }

  void smallViewsShortenOrHideTheBar() {
    QFETCH(QSize, size);
    QFETCH(bool, shown);
    QFETCH(size_t, labels);
    LoadResult loaded = loadFile(FRONTMESH_SAMPLES "/plate_with_holes.poly");
    QVERIFY(loaded.file);
    MeshResult result = meshDomain(loaded.file->domain, MeshOptions{});
    QVERIFY(result.ok());
    VtkView view;
    MeshLayer layer;
    view.addLayer(&layer);
    layer.setMesh(std::make_shared<const TriMesh>(std::move(result.mesh)));
    view.resize(size);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.fitToData();
    QTest::qWait(20);
    QCOMPARE(view.size(), size);
    const ColourBar& bar = layer.colourBar();
    QCOMPARE(bar.isShown(), shown);
    if (!shown) {
      // Nothing is kept clear for it: the mesh takes the view.
      QCOMPARE(layer.fitMargins(), QMargins());
      return;
    }
    QVERIFY(bar.bar().height() < ColourBar::kMinLength);
    QVERIFY(bar.bar().height() >= ColourBar::kLeastLength);
    QCOMPARE(bar.labels().size(), labels);
    QVERIFY(QRectF(0, 0, view.width(), view.height()).contains(bar.box()));
    QVERIFY(!bar.box().intersects(meshOnScreen(view, layer.bounds())));
  }

  void savedLayoutIsKept() {
    QSettings().clear();
    {
      // The History dock moved under the view: a layout of the user's own.
      MainWindow first(true);
      first.setInteractive(false);
      first.resize(1400, 900);
      first.show();
      QVERIFY(QTest::qWaitForWindowExposed(&first));
      first.addDockWidget(Qt::BottomDockWidgetArea, first.findChild<QDockWidget*>("historyDock"));
      first.close();
    }
    MainWindow second(true);
    second.setInteractive(false);
    second.resize(1400, 900);
    second.show();
    QVERIFY(QTest::qWaitForWindowExposed(&second));
    QCOMPARE(second.dockWidgetArea(second.findChild<QDockWidget*>("historyDock")),
             Qt::BottomDockWidgetArea);
    second.close();
    QSettings().clear();
  }

  // A layout saved in a large window, restored in a small one where it would leave the view a
  // strip, gives way to the small window's default layout; the view is fitted to its new size.
  void restoredLayoutThatCrampsTheViewFallsBack() {
    QSettings().clear();
    {
      MainWindow first(true);
      first.setInteractive(false);
      first.resize(1900, 1050);
      first.show();
      QVERIFY(QTest::qWaitForWindowExposed(&first));
      first.resizeDocks({first.findChild<QDockWidget*>("boundaryDock"),
                         first.findChild<QDockWidget*>("mesherDock")},
                        {560, 560}, Qt::Horizontal);
      first.addDockWidget(Qt::BottomDockWidgetArea, first.findChild<QDockWidget*>("historyDock"));
      first.close();
    }
    MainWindow second(true);
    second.setInteractive(false);
    second.resize(1024, 700);
    second.show();
    QVERIFY(QTest::qWaitForWindowExposed(&second));
    QVERIFY(second.openFile(FRONTMESH_SAMPLES "/plate_with_holes.poly"));
    QVERIFY2(second.view().width() >= 0.4 * second.width(),
             qPrintable(QString("the view is %1 of %2 pixels wide")
                            .arg(second.view().width())
                            .arg(second.width())));
    // The default layout's places, not the saved ones.
    QVERIFY(second.dockWidgetArea(second.findChild<QDockWidget*>("historyDock")) !=
            Qt::BottomDockWidgetArea);
    // Resizing keeps the fitted view fitted: the domain fills the new view.
    second.resize(1000, 680);
    QTest::qWait(50);
    QVERIFY(second.view().isFitted());
    const QRectF domain = meshOnScreen(second.view(), second.document().domain().bounds());
    QVERIFY(QRectF(0, 0, second.view().width(), second.view().height()).contains(domain));
    QVERIFY2(domain.width() > 0.6 * second.view().width(), qPrintable(rectText(domain)));
    second.close();
    QSettings().clear();
  }

  // The docks' tab titles are whole: in the default window (and in a 1600x1000 one) every tab
  // fits its column; in smaller windows the tabs scroll rather than cut their titles short.
  void dockTabsAreNotElided_data() {
    QTest::addColumn<QSize>("size");
    QTest::addColumn<bool>("allFit");
    QTest::newRow("default") << QSize() << true;
    QTest::newRow("1600x1000") << QSize(1600, 1000) << true;
    QTest::newRow("1280x800") << QSize(1280, 800) << false;
    QTest::newRow("1024x700") << QSize(1024, 700) << false;
  }

  void dockTabsAreNotElided() {
    QFETCH(QSize, size);
    QFETCH(bool, allFit);
    MainWindow window(false);
    window.setInteractive(false);
    if (size.isValid()) window.resize(size);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QTest::qWait(20);
    int bars = 0;
    for (QTabBar* bar : window.findChildren<QTabBar*>(Qt::FindDirectChildrenOnly)) {
      if (!bar->isVisible()) continue;
      ++bars;
      QStringList titles;
      for (int i = 0; i < bar->count(); ++i) titles << bar->tabText(i);
      if (allFit)
        QVERIFY2(bar->width() >= bar->sizeHint().width(),
                 qPrintable(QString("%1 px for %2 px of tabs: %3")
                                .arg(bar->width())
                                .arg(bar->sizeHint().width())
                                .arg(titles.join(", "))));
      // Each tab as wide as its whole title.
      for (int i = 0; i < bar->count(); ++i) {
        const int title = bar->fontMetrics().horizontalAdvance(bar->tabText(i));
        QVERIFY2(bar->tabRect(i).width() >= title,
                 qPrintable(QString("\"%1\": %2 px for a %3 px title")
                                .arg(bar->tabText(i))
                                .arg(bar->tabRect(i).width())
                                .arg(title)));
      }
    }
    QVERIFY(bars >= (allFit ? 3 : 2));
    QVERIFY(window.view().width() >= 0.4 * window.width());
  }
};

QTEST_MAIN(TestViewLayout)
#include "test_view_layout.moc"
