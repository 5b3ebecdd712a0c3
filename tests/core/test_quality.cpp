#include <QTest>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <random>

#include "core/quality/quality_stats.h"
#include "core/quality/triangle_quality.h"

using namespace fm;

Q_DECLARE_METATYPE(fm::Vec2)

namespace {

const double kSqrt3 = std::sqrt(3.0);
const double kInf = std::numeric_limits<double>::infinity();

bool near(double a, double b, double tolerance = 1e-12) {
  return std::abs(a - b) <= tolerance * std::max(1.0, std::abs(b));
}

// One triangle per row of a strip: equilateral, right isoceles, 30-60-90, and a sliver.
TriMesh fourKnownTriangles() {
  TriMesh mesh;
  mesh.addPoint(Vec2(0, 0));
  mesh.addPoint(Vec2(1, 0));
  mesh.addPoint(Vec2(0.5, kSqrt3 / 2));
  mesh.addTriangle(0, 1, 2);
  mesh.addPoint(Vec2(10, 0));
  mesh.addPoint(Vec2(11, 0));
  mesh.addPoint(Vec2(10, 1));
  mesh.addTriangle(3, 4, 5);
  mesh.addPoint(Vec2(20, 0));
  mesh.addPoint(Vec2(20 + kSqrt3, 0));
  mesh.addPoint(Vec2(20, 1));
  mesh.addTriangle(6, 7, 8);
  mesh.addPoint(Vec2(30, 0));
  mesh.addPoint(Vec2(31, 0));
  mesh.addPoint(Vec2(30.5, 1e-3));
  mesh.addTriangle(9, 10, 11);
  return mesh;
}

}  // namespace

class TestQuality : public QObject {
  Q_OBJECT

 private slots:
  void knownTriangles_data() {
    QTest::addColumn<Vec2>("a");
    QTest::addColumn<Vec2>("b");
    QTest::addColumn<Vec2>("c");
    QTest::addColumn<double>("rho");
    QTest::addColumn<double>("minAngle");
    QTest::addColumn<double>("maxAngle");
    QTest::addColumn<double>("aspect");
    QTest::addColumn<double>("area");
    QTest::newRow("equilateral") << Vec2(0, 0) << Vec2(1, 0) << Vec2(0.5, kSqrt3 / 2) << 1.0 << 60.0
                                 << 60.0 << 2 / kSqrt3 << kSqrt3 / 4;
    QTest::newRow("equilateral, scaled and moved")
        << Vec2(1e3, -3e3) << Vec2(1e3 + 1e-3, -3e3) << Vec2(1e3 + 0.5e-3, -3e3 + kSqrt3 / 2 * 1e-3)
        << 1.0 << 60.0 << 60.0 << 2 / kSqrt3 << kSqrt3 / 4 * 1e-6;
    // r = (2 - sqrt2) / 2, R = sqrt2 / 2; longest sqrt2 over altitude 1/sqrt2.
    QTest::newRow("right isoceles") << Vec2(0, 0) << Vec2(1, 0) << Vec2(0, 1)
                                    << 2 * (std::sqrt(2.0) - 1) << 45.0 << 90.0 << 2.0 << 0.5;
    // r = (sqrt3 - 1) / 2, R = 1; longest 2 over altitude sqrt3 / 2.
    QTest::newRow("30-60-90") << Vec2(0, 0) << Vec2(kSqrt3, 0) << Vec2(0, 1) << kSqrt3 - 1 << 30.0
                              << 90.0 << 4 / kSqrt3 << kSqrt3 / 2;
    QTest::newRow("degenerate") << Vec2(0, 0) << Vec2(1, 0) << Vec2(2, 0) << 0.0 << 0.0 << 180.0
                                << kInf << 0.0;
    QTest::newRow("repeated corner")
        << Vec2(0, 0) << Vec2(1, 0) << Vec2(1, 0) << 0.0 << 0.0 << 180.0 << kInf << 0.0;
    QTest::newRow("clockwise equilateral") << Vec2(0, 0) << Vec2(0.5, kSqrt3 / 2) << Vec2(1, 0)
                                           << -1.0 << 60.0 << 60.0 << 2 / kSqrt3 << -kSqrt3 / 4;
    QTest::newRow("clockwise right isoceles")
        << Vec2(0, 0) << Vec2(0, 1) << Vec2(1, 0) << -2 * (std::sqrt(2.0) - 1) << 45.0 << 90.0
        << 2.0 << -0.5;
  }

  void knownTriangles() {
    QFETCH(Vec2, a);
    QFETCH(Vec2, b);
    QFETCH(Vec2, c);
    QFETCH(double, rho);
    QFETCH(double, minAngle);
    QFETCH(double, maxAngle);
    QFETCH(double, aspect);
    QFETCH(double, area);
    const double tolerance = 1e-9;  // the scaled case loses digits to cancellation
    QVERIFY2(near(radiusRatio(a, b, c), rho, tolerance),
             QByteArray::number(radiusRatio(a, b, c), 'g', 17));
    QVERIFY2(near(minAngleDegrees(a, b, c), minAngle, tolerance),
             QByteArray::number(minAngleDegrees(a, b, c), 'g', 17));
    QVERIFY2(near(maxAngleDegrees(a, b, c), maxAngle, tolerance),
             QByteArray::number(maxAngleDegrees(a, b, c), 'g', 17));
    if (std::isinf(aspect))
      QCOMPARE(aspectRatio(a, b, c), kInf);
    else
      QVERIFY2(near(aspectRatio(a, b, c), aspect, tolerance),
               QByteArray::number(aspectRatio(a, b, c), 'g', 17));
    QVERIFY(near(signedArea(a, b, c), area, tolerance));
    // Rotating the corners changes nothing.
    QVERIFY(near(radiusRatio(b, c, a), radiusRatio(a, b, c), 1e-12));
    QVERIFY(near(minAngleDegrees(c, a, b), minAngleDegrees(a, b, c), 1e-12));
  }

  void boundsHoldUnderRounding() {
    // Rounded equilateral triangles land on the bounds, not a few ulps past them.
    for (int i = 1; i <= 1000; ++i) {
      const double s = i * 0.001 + 1e-7 * i;
      const Vec2 a(s, 2 * s), b(a + Vec2(s, 0)), c(a + Vec2(s / 2, s * kSqrt3 / 2));
      QVERIFY(radiusRatio(a, b, c) <= 1.0);
      QVERIFY(minAngleDegrees(a, b, c) <= 60.0);
      QVERIFY(maxAngleDegrees(a, b, c) >= 60.0);
    }
    QCOMPARE(radiusRatio(Vec2(0, 0), Vec2(1, 0), Vec2(0.5, 0.86602540378443865)), 1.0);
  }

  void tinyAngleIsAccurate() {
    // Apex 1e-9 above the middle of a unit base: base angles atan(2e-9).
    const double expected = std::atan(2e-9) * 180 / std::numbers::pi;
    QVERIFY(near(minAngleDegrees(Vec2(0, 0), Vec2(1, 0), Vec2(0.5, 1e-9)), expected, 1e-9));
    QVERIFY(
        near(maxAngleDegrees(Vec2(0, 0), Vec2(1, 0), Vec2(0.5, 1e-9)), 180 - 2 * expected, 1e-12));
  }

  void sizeRatio() {
    // Equilateral with unit edges: mean edge 1.
    QVERIFY(near(fm::sizeRatio(Vec2(0, 0), Vec2(1, 0), Vec2(0.5, kSqrt3 / 2), 0.5), 2.0));
    QVERIFY(std::isnan(fm::sizeRatio(Vec2(0, 0), Vec2(1, 0), Vec2(0, 1), 0.0)));
    // Right isoceles: (1 + 1 + sqrt2) / 3.
    QVERIFY(near(evaluate(Metric::SizeRatio, Vec2(0, 0), Vec2(1, 0), Vec2(0, 1), 1.0),
                 (2 + std::sqrt(2.0)) / 3));
  }

  void metricNamesRoundTrip() {
    for (Metric m : {Metric::RadiusRatio, Metric::MinAngle, Metric::MaxAngle, Metric::AspectRatio,
                     Metric::SizeRatio})
      QCOMPARE(parseMetric(metricName(m)), std::optional<Metric>(m));
    QVERIFY(!parseMetric("gamma"));
    QVERIFY(higherIsBetter(Metric::RadiusRatio) && higherIsBetter(Metric::MinAngle));
    QVERIFY(!higherIsBetter(Metric::MaxAngle) && !higherIsBetter(Metric::AspectRatio));
  }

  void qualityValuesPerTriangle() {
    const TriMesh mesh = fourKnownTriangles();
    const auto rho = qualityValues(mesh, Metric::RadiusRatio);
    QCOMPARE(rho.size(), size_t(4));
    QVERIFY(near(rho[0], 1.0));
    QVERIFY(near(rho[1], 2 * (std::sqrt(2.0) - 1)));
    QVERIFY(near(rho[2], kSqrt3 - 1));
    QVERIFY(rho[3] > 0 && rho[3] < 0.01);
    const auto minAngle = qualityValues(mesh, Metric::MinAngle);
    QVERIFY(near(minAngle[2], 30.0));
    // Without a target the size ratio is undefined; with one, it uses the centroid's target.
    for (double v : qualityValues(mesh, Metric::SizeRatio)) QVERIFY(std::isnan(v));
    const auto size =
        qualityValues(mesh, Metric::SizeRatio, [](const Vec2& p) { return p.x() < 5 ? 0.5 : 1.0; });
    QVERIFY(near(size[0], 2.0));
    QVERIFY(near(size[1], (2 + std::sqrt(2.0)) / 3));
  }

  void histogramBinsAndMembers() {
    const std::vector<double> values = {0.05, 0.15, 0.15, 0.55, 1.0, 0.0, -0.3, std::nan("")};
    const QualityHistogram h = qualityHistogram(values, Metric::RadiusRatio, 10);
    QCOMPARE(h.lo, 0.0);
    QCOMPARE(h.hi, 1.0);
    QCOMPARE(h.bins(), 10);
    QCOMPARE(h.counts, (std::vector<int>{2, 2, 0, 0, 0, 1, 0, 0, 0, 1}));
    QCOMPARE(h.triangles[0], (std::vector<int>{0, 5}));
    QCOMPARE(h.triangles[1], (std::vector<int>{1, 2}));
    QCOMPARE(h.triangles[5], (std::vector<int>{3}));
    QCOMPARE(h.triangles[9], (std::vector<int>{4}));  // the top value is in the last bin
    QCOMPARE(h.below, 1);
    QCOMPARE(h.above, 0);
    QCOMPARE(h.undefined, 1);
    QCOMPARE(h.binOf(0.1), 1);
    QCOMPARE(h.binOf(1.5), -1);
    QVERIFY(near(h.binStart(3), 0.3));
  }

  void histogramOfUnboundedMetricUsesTheData() {
    const std::vector<double> values = {1.5, 2.0, 3.5, kInf};
    const QualityHistogram h = qualityHistogram(values, Metric::AspectRatio, 4);
    QCOMPARE(h.lo, 1.5);
    QCOMPARE(h.hi, 3.5);
    QCOMPARE(h.counts, (std::vector<int>{1, 1, 0, 1}));
    QCOMPARE(h.above, 1);  // the degenerate triangle
    const QualityHistogram fixed = qualityHistogram(values, Metric::AspectRatio, 2, {{0, 10}});
    QCOMPARE(fixed.counts, (std::vector<int>{3, 0}));
    const QualityHistogram single = qualityHistogram({2.0, 2.0}, Metric::SizeRatio, 3);
    QCOMPARE(single.lo, 2.0);
    QCOMPARE(single.hi, 3.0);
    QCOMPARE(single.counts[0], 2);
  }

  void percentiles() {
    std::vector<double> sorted(101);
    std::iota(sorted.begin(), sorted.end(), 0.0);  // 0..100: percentile p is p
    QCOMPARE(percentile(sorted, 1), 1.0);
    QCOMPARE(percentile(sorted, 50), 50.0);
    QCOMPARE(percentile(sorted, 95), 95.0);
    QCOMPARE(percentile({1, 2, 3, 4}, 50), 2.5);
    QCOMPARE(percentile({1, 2, 3, 4}, 5), 1.15);
    QCOMPARE(percentile({7}, 95), 7.0);
  }

  void extremeAnglesAreTheLeastAndGreatestOfTheThree() {
    // Most triangles measure one corner: the result must be the three atan2 angles' own extreme,
    // to the last bit, for near-isosceles and flat triangles too.
    auto angles = [](const Vec2& a, const Vec2& b, const Vec2& c) {
      return std::array<double, 3>{cornerAngle(a, b, c), cornerAngle(b, c, a),
                                   cornerAngle(c, a, b)};
    };
    std::mt19937_64 rng(8);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int i = 0; i < 30000; ++i) {
      const Vec2 a(u(rng), u(rng));
      const double s = 1 + u(rng), e = std::pow(10.0, -16 * std::abs(u(rng))) * u(rng);
      const Vec2 b = i % 3 == 0 ? Vec2(u(rng), u(rng)) : a + Vec2(s, 0);
      const Vec2 c = i % 3 == 0   ? Vec2(u(rng), u(rng))
                     : i % 3 == 1 ? a + Vec2(0.5 * s + e, s * std::sqrt(3.0) / 2)
                                  : a + Vec2(0.5 * s + e, s * std::abs(e));
      const auto t = angles(a, b, c);
      // Exactly (QCOMPARE of doubles is fuzzy).
      const double least = *std::min_element(t.begin(), t.end());
      const double greatest = *std::max_element(t.begin(), t.end());
      QVERIFY(minAngleDegrees(a, b, c) == std::min(least * 180.0 / std::numbers::pi, 60.0));
      QVERIFY(maxAngleDegrees(a, b, c) ==
              std::clamp(greatest * 180.0 / std::numbers::pi, 60.0, 180.0));
    }
  }

  void summaryOfManyValuesMatchesASort() {
    // Past a few thousand values the summary sorts by radix: the same order as std::sort.
    std::mt19937_64 rng(2);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<double> values(50000);
    for (size_t i = 0; i < values.size(); ++i)
      values[i] = i % 7 == 0 ? 0.0 : i % 11 == 0 ? 1e300 * u(rng) : u(rng) * std::abs(u(rng));
    std::vector<double> sorted = values;
    std::sort(sorted.begin(), sorted.end());
    double sum = 0;
    for (double v : sorted) sum += v;
    const QualitySummary q = summarizeQuality(values, 0.25);
    QVERIFY(q.min == sorted.front() && q.max == sorted.back());  // exactly
    QVERIFY(q.mean == sum / static_cast<double>(sorted.size()));
    QVERIFY(q.p1 == percentile(sorted, 1) && q.p5 == percentile(sorted, 5));
    QVERIFY(q.p50 == percentile(sorted, 50) && q.p95 == percentile(sorted, 95));
  }

  void summary() {
    std::vector<double> values;
    for (int i = 1; i <= 200; ++i) values.push_back(i / 200.0);
    values.push_back(std::nan(""));
    const QualitySummary s = summarizeQuality(values, 0.5);
    QCOMPARE(s.count, 200);
    QCOMPARE(s.undefined, 1);
    QCOMPARE(s.min, 0.005);
    QCOMPARE(s.max, 1.0);
    QVERIFY(near(s.mean, 201.0 / 400));
    QVERIFY(near(s.p50, 0.5025));              // between the 100th and 101st values
    QVERIFY(near(s.p1, 0.01 + 0.99 * 0.005));  // rank 1.99
    QCOMPARE(s.belowThreshold, 99);            // 0.005 .. 0.495
    QCOMPARE(s.aboveThreshold, 100);
    QCOMPARE(s.worse(Metric::RadiusRatio), 99);
    QCOMPARE(s.worse(Metric::AspectRatio), 100);
    const QualitySummary none = summarizeQuality({}, 0.5);
    QCOMPARE(none.count, 0);
  }
};

QTEST_APPLESS_MAIN(TestQuality)
#include "test_quality.moc"
