// Rendering against baseline images: a meshed sample in the mesh view, and the whole window.
// Xvfb with llvmpipe renders deterministically enough for a mean-difference threshold. A
// missing baseline is written into tests/ui/baselines/ for a human to look at and commit; a
// mismatch leaves the rendered image and a difference image next to the test binary.
#include <QApplication>
#include <QDir>
#include <QImage>
#include <QStandardPaths>
#include <QtTest>
#include <cmath>

#include "ui/main_window.h"
#include "ui/theme.h"
#include "ui/vtk_view.h"

namespace {

// Mean absolute difference per channel (0..255) and the share of pixels that differ by more
// than a small amount in any channel.
struct Difference {
  double mean = 0.0;
  double differingFraction = 0.0;
};

Difference compare(const QImage& a, const QImage& b, QImage* diff) {
  const QImage x = a.convertToFormat(QImage::Format_RGB32);
  const QImage y = b.convertToFormat(QImage::Format_RGB32);
  *diff = QImage(x.size(), QImage::Format_RGB32);
  double sum = 0.0;
  qint64 differing = 0;
  for (int row = 0; row < x.height(); ++row) {
    const QRgb* p = reinterpret_cast<const QRgb*>(x.constScanLine(row));
    const QRgb* q = reinterpret_cast<const QRgb*>(y.constScanLine(row));
    QRgb* d = reinterpret_cast<QRgb*>(diff->scanLine(row));
    for (int col = 0; col < x.width(); ++col) {
      const int dr = std::abs(qRed(p[col]) - qRed(q[col]));
      const int dg = std::abs(qGreen(p[col]) - qGreen(q[col]));
      const int db = std::abs(qBlue(p[col]) - qBlue(q[col]));
      sum += dr + dg + db;
      if (std::max({dr, dg, db}) > 16) ++differing;
      d[col] = qRgb(std::min(255, 4 * dr), std::min(255, 4 * dg), std::min(255, 4 * db));
    }
  }
  const double pixels = static_cast<double>(x.width()) * x.height();
  return {sum / (3.0 * pixels), static_cast<double>(differing) / pixels};
}

// An absolute path: __FILE__ may be relative to the build directory (ccache's base_dir), and
// the test may run from anywhere.
QString baselineDir() {
  return QDir::cleanPath(QStringLiteral(FRONTMESH_TEST_DATA "/../ui/baselines"));
}

}  // namespace

class TestScreenshot : public QObject {
  Q_OBJECT

  fm::ui::MainWindow* window_ = nullptr;

  void check(const QString& name, const QImage& image) {
    QVERIFY(!image.isNull());
    const QString path = QDir(baselineDir()).filePath(name + ".png");
    const QImage baseline(path);
    if (baseline.isNull()) {
      QDir().mkpath(baselineDir());
      QVERIFY(image.save(path));
      QSKIP(qPrintable("no baseline: wrote " + path + "; look at it, then commit it"));
    }
    const QString actualPath = QCoreApplication::applicationDirPath() + "/" + name + ".actual.png";
    if (baseline.size() != image.size()) {
      image.save(actualPath);
      QFAIL(qPrintable(QString("%1: size %2x%3, baseline %4x%5 (wrote %6)")
                           .arg(name)
                           .arg(image.width())
                           .arg(image.height())
                           .arg(baseline.width())
                           .arg(baseline.height())
                           .arg(actualPath)));
    }
    QImage diff;
    const Difference d = compare(image, baseline, &diff);
    qInfo("%s: mean difference %.3f, %.3f%% of pixels differ", qPrintable(name), d.mean,
          100.0 * d.differingFraction);
    if (d.mean > 1.5 || d.differingFraction > 0.01) {
      image.save(actualPath);
      diff.save(QCoreApplication::applicationDirPath() + "/" + name + ".diff.png");
      QFAIL(qPrintable(QString("%1 differs from its baseline: mean %2, %3% of pixels (wrote %4)")
                           .arg(name)
                           .arg(d.mean)
                           .arg(100.0 * d.differingFraction)
                           .arg(actualPath)));
    }
  }

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    fm::ui::applyLightTheme(*qobject_cast<QApplication*>(QCoreApplication::instance()));
    window_ = new fm::ui::MainWindow(false);
    window_->setInteractive(false);
    window_->resize(1280, 800);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_));
    QVERIFY(window_->openFile(FRONTMESH_SAMPLES "/square_circle_hole.poly"));
    QVERIFY(window_->meshNow());
    QTest::qWait(50);
  }

  void cleanupTestCase() { delete window_; }

  void meshView() { check("mesh_view", window_->viewImage()); }

  void wholeWindow() { check("editor_window", window_->windowImage()); }
};

QTEST_MAIN(TestScreenshot)
#include "test_screenshot.moc"
