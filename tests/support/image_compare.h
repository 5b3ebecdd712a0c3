#pragma once

// Tolerant image comparison for rendering tests: Xvfb with llvmpipe renders deterministically
// enough for a mean-difference threshold. A missing baseline is written for a human to look at
// and commit; a mismatch leaves the image and a difference image next to the test binary.
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QString>
#include <algorithm>
#include <cstdlib>

namespace fm::test {

struct ImageDifference {
  double mean = 0.0;               // mean absolute difference per channel, 0..255
  double differingFraction = 0.0;  // pixels with a channel more than 16 apart
};

inline ImageDifference compareImages(const QImage& a, const QImage& b, QImage* diff = nullptr) {
  const QImage x = a.convertToFormat(QImage::Format_RGB32);
  const QImage y = b.convertToFormat(QImage::Format_RGB32);
  if (diff) *diff = QImage(x.size(), QImage::Format_RGB32);
  double sum = 0.0;
  qint64 differing = 0;
  for (int row = 0; row < x.height(); ++row) {
    const QRgb* p = reinterpret_cast<const QRgb*>(x.constScanLine(row));
    const QRgb* q = reinterpret_cast<const QRgb*>(y.constScanLine(row));
    QRgb* d = diff ? reinterpret_cast<QRgb*>(diff->scanLine(row)) : nullptr;
    for (int col = 0; col < x.width(); ++col) {
      const int dr = std::abs(qRed(p[col]) - qRed(q[col]));
      const int dg = std::abs(qGreen(p[col]) - qGreen(q[col]));
      const int db = std::abs(qBlue(p[col]) - qBlue(q[col]));
      sum += dr + dg + db;
      if (std::max({dr, dg, db}) > 16) ++differing;
      if (d) d[col] = qRgb(std::min(255, 4 * dr), std::min(255, 4 * dg), std::min(255, 4 * db));
    }
  }
  const double pixels = std::max(1.0, static_cast<double>(x.width()) * x.height());
  return {sum / (3.0 * pixels), static_cast<double>(differing) / pixels};
}

// The golden images of the UI tests (tests/ui/baselines), as an absolute path: the test may run
// from anywhere.
inline QString baselineDir() {
  return QDir(QStringLiteral(FRONTMESH_TEST_DATA "/../ui/baselines")).absolutePath();
}

// Empty when `image` matches baselines/NAME.png (beside the test source); otherwise what is
// wrong. *missing is set when there was no baseline (it has been written).
inline QString checkAgainstBaseline(const QString& baselineDir, const QString& name,
                                    const QImage& image, bool* missing, double maxMean = 1.5,
                                    double maxDiffering = 0.01) {
  *missing = false;
  const QString path = QDir(baselineDir).filePath(name + ".png");
  const QImage baseline(path);
  if (baseline.isNull()) {
    QDir().mkpath(baselineDir);
    image.save(path);
    *missing = true;
    return "no baseline: wrote " + path + "; look at it, then commit it";
  }
  const QString actual = QCoreApplication::applicationDirPath() + "/" + name + ".actual.png";
  if (baseline.size() != image.size()) {
    image.save(actual);
    return QString("%1: size %2x%3, baseline %4x%5 (wrote %6)")
        .arg(name)
        .arg(image.width())
        .arg(image.height())
        .arg(baseline.width())
        .arg(baseline.height())
        .arg(actual);
  }
  QImage diff;
  const ImageDifference d = compareImages(image, baseline, &diff);
  if (d.mean > maxMean || d.differingFraction > maxDiffering) {
    image.save(actual);
    diff.save(QCoreApplication::applicationDirPath() + "/" + name + ".diff.png");
    return QString("%1 differs from its baseline: mean %2, %3% of pixels (wrote %4)")
        .arg(name)
        .arg(d.mean)
        .arg(100.0 * d.differingFraction)
        .arg(actual);
  }
  return {};
}

// True under continuous integration (CI=true, as CI services and .ci/run set it): a missing
// baseline is then a failure, not a skip.
inline bool underCi() {
  const QByteArray ci = qgetenv("CI").toLower();
  return !ci.isEmpty() && ci != "0" && ci != "false";
}

}  // namespace fm::test

// In a test function: compares `image` with the baseline NAME.png in baselineDir(); the test is
// skipped when there was no baseline (it has just been written, to look at and commit), except
// under CI, where a missing baseline fails; and it fails when the two differ.
#define FM_VERIFY_GOLDEN(name, image)                                                    \
  do {                                                                                   \
    bool missing_ = false;                                                               \
    const QString problem_ =                                                             \
        fm::test::checkAgainstBaseline(fm::test::baselineDir(), name, image, &missing_); \
    if (missing_ && !fm::test::underCi()) QSKIP(qPrintable(problem_));                   \
    QVERIFY2(problem_.isEmpty(), qPrintable(problem_));                                  \
  } while (false)
