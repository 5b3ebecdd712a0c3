#include <QTest>
#include <cmath>

#include "core/domain/domain_topology.h"
#include "core/sizing/background_size_field.h"
#include "core/sizing/domain_size_field.h"
#include "core/sizing/raster_min_size_field.h"
#include "support/random_domains.h"

using namespace fm;

namespace {

// A square [0, 1]^2 whose left side is discretised at hLeft and the rest at hRest.
Domain gradedSquare(double hLeft, double hRest) {
  Domain d;
  std::vector<Vec2> loop;
  auto edge = [&](Vec2 a, Vec2 b, double h) {
    const int n = std::max(1, static_cast<int>(std::lround((b - a).norm() / h)));
    for (int i = 0; i < n; ++i) loop.push_back(a + (b - a) * (double(i) / n));
  };
  edge(Vec2(0, 0), Vec2(1, 0), hRest);
  edge(Vec2(1, 0), Vec2(1, 1), hRest);
  edge(Vec2(1, 1), Vec2(0, 1), hRest);
  edge(Vec2(0, 1), Vec2(0, 0), hLeft);
  d.addLoop(loop, 1);
  return d;
}

}  // namespace

class TestSizing : public QObject {
  Q_OBJECT

 private slots:
  void uniformIsConstant() {
    const UniformSizeField field(0.25);
    QCOMPARE(field.size(Vec2(3, -7)), 0.25);
    QCOMPARE(field.minSize(BBox{Vec2(0, 0), Vec2(1, 1)}), 0.25);
    QCOMPARE(field.maxSize(), 0.25);
  }

  void constantSamplesGiveAConstantField() {
    std::vector<SizeSample> samples;
    for (int i = 0; i < 40; ++i)
      samples.push_back({Vec2(std::cos(i * 0.157), std::sin(i * 0.157)), 0.1});
    const BackgroundSizeField field(BBox{Vec2(-1, -1), Vec2(1, 1)}, samples);
    for (double x = -0.9; x < 0.9; x += 0.1)
      QVERIFY(std::abs(field.size(Vec2(x, 0.3 * x)) - 0.1) < 1e-9);
  }

  void laplaceSpreadsBoundarySizesSmoothly() {
    // Sizes 0.02 on the left side, 0.2 elsewhere: inside, the field stays between the two,
    // grows away from the left side, and changes by much less than the distance.
    const Domain domain = gradedSquare(0.02, 0.2);
    const DomainTopology topology = analyseTopology(domain);
    const auto field = makeSizeField(domain, topology, SizeOptions{});
    QVERIFY(dynamic_cast<const BackgroundSizeField*>(field.get()));
    double previous = field->size(Vec2(0.02, 0.5));
    QVERIFY(previous < 0.06);
    for (double x = 0.05; x < 0.99; x += 0.05) {
      const double s = field->size(Vec2(x, 0.5));
      QVERIFY2(s >= 0.02 - 1e-12 && s <= 0.2 + 1e-12, qPrintable(QString::number(s)));
      QVERIFY2(s >= previous - 1e-3, qPrintable(QString("not growing at x = %1").arg(x)));
      QVERIFY2(std::abs(s - previous) <= 0.5 * 0.05, qPrintable(QString("jump at x = %1").arg(x)));
      previous = s;
    }
    QVERIFY(field->size(Vec2(0.95, 0.5)) > 0.15);
  }

  void samplesOfVeryDifferentSizesInOneLeafDoNotOvershoot() {
    // As a repaired crossing leaves it: a 100 x 100 square whose corner has a notch of segments
    // 1e-4 long beside its sides of 10. Fitting both sizes in one leaf used to push a corner of
    // that leaf far below 1e-4 (negative), and the Laplace equation spread the clamped smallest
    // size over whole regions, far from the notch; the front's index then split without end.
    Domain d;
    const std::vector<Vec2> loop = {
        {0, 0},  {1e-4, 0}, {1e-4, 1e-4}, {2e-4, 1e-4}, {10, 0}, {20, 0},  {30, 0},    {40, 0},
        {50, 0}, {60, 0},   {70, 0},      {80, 0},      {90, 0}, {100, 0}, {100, 100}, {0, 100}};
    d.addLoop(loop, 1);
    const auto field = makeSizeField(d, analyseTopology(d), SizeOptions{});
    testing::SplitMix64 rng(5);
    for (int k = 0; k < 400; ++k) {
      const Vec2 p(rng.uniform(0, 100), rng.uniform(0, 100));
      if (p.norm() < 30) continue;  // the notch's surroundings grade from 1e-4
      QVERIFY2(
          field->size(p) > 1.0,
          qPrintable(QString("size %1 at (%2, %3)").arg(field->size(p)).arg(p.x()).arg(p.y())));
      QVERIFY(field->minSize(BBox{p, p + Vec2(0.01, 0.01)}) > 1.0);
    }
  }

  void minSizeIsALowerBound() {
    const Domain domain = gradedSquare(0.01, 0.25);
    const auto field = makeSizeField(domain, analyseTopology(domain), SizeOptions{});
    testing::SplitMix64 rng(3);
    for (int k = 0; k < 200; ++k) {
      const Vec2 p(rng.uniform(), rng.uniform());
      const BBox box{p, p + Vec2(rng.uniform(0, 0.25), rng.uniform(0, 0.25))};
      const double bound = field->minSize(box);
      for (int i = 0; i < 20; ++i) {
        const Vec2 q =
            box.min + Vec2(rng.uniform() * box.size().x(), rng.uniform() * box.size().y());
        QVERIFY(field->size(q) >= bound - 1e-12);
      }
    }
    QVERIFY(field->maxSize() <= 0.25 + 1e-12);
  }

  void rasterMinSizeIsALowerBoundAndForwardsTheRest() {
    const Domain domain = gradedSquare(0.01, 0.25);
    const auto field = makeSizeField(domain, analyseTopology(domain), SizeOptions{});
    const RasterMinSizeField raster(field, BBox{Vec2(0, 0), Vec2(1, 1)}, 0.05);
    QCOMPARE(raster.maxSize(), field->maxSize());
    testing::SplitMix64 rng(5);
    int fromRaster = 0;
    for (int k = 0; k < 300; ++k) {
      const Vec2 p(rng.uniform(0, 0.9), rng.uniform(0, 0.9));
      const BBox box{p, (p + Vec2(rng.uniform(0, 0.3), rng.uniform(0, 0.3))).cwiseMin(Vec2(1, 1))};
      QCOMPARE(raster.size(p), field->size(p));
      const double bound = raster.minSize(box);
      // Never above the wrapped field's bound (the minimum over the cells the box touches) ...
      QVERIFY(bound <= field->minSize(box) + 1e-15);
      if (box.size().x() < 0.025 || box.size().y() < 0.025) {
        QCOMPARE(bound, field->minSize(box));  // ... and exact below half a cell
      } else {
        ++fromRaster;
        // ... and no lower than the wrapped bound over the box grown by one cell.
        QVERIFY(bound >= field->minSize(box.inflated(0.05)) - 1e-15);
      }
    }
    QVERIFY(fromRaster > 50);
    // Outside the raster the wrapped field answers.
    const BBox outside{Vec2(0.5, 0.5), Vec2(1.5, 1.5)};
    QCOMPARE(raster.minSize(outside), field->minSize(outside));
  }

  void uniformBoundaryGivesAUniformField() {
    const Domain domain = gradedSquare(0.1, 0.1);
    const auto field = makeSizeField(domain, analyseTopology(domain), SizeOptions{});
    QVERIFY(dynamic_cast<const UniformSizeField*>(field.get()));
    QVERIFY(std::abs(field->size(Vec2(0.5, 0.5)) - 0.1) < 1e-12);
    SizeOptions uniform;
    uniform.automatic = false;
    uniform.h = 0.03;
    const auto h = makeSizeField(domain, analyseTopology(domain), uniform);
    QCOMPARE(h->size(Vec2(0.5, 0.5)), 0.03);
  }

  void vertexTargetSizesOverride() {
    Domain domain = gradedSquare(0.1, 0.1);
    domain.vertices[0].targetSize = 0.01;  // the corner (0, 0)
    const auto field = makeSizeField(domain, analyseTopology(domain), SizeOptions{});
    QVERIFY(field->size(Vec2(0.005, 0.005)) < 0.03);
    QVERIFY(std::abs(field->size(Vec2(0.9, 0.9)) - 0.1) < 0.02);
    SizeOptions uniform;
    uniform.automatic = false;
    uniform.h = 0.05;
    const auto h = makeSizeField(domain, analyseTopology(domain), uniform);
    QVERIFY(h->size(Vec2(0.005, 0.005)) < 0.03);
    QVERIFY(std::abs(h->size(Vec2(0.9, 0.9)) - 0.05) < 0.01);
  }

  void pointSourcesLowerTheFieldAroundThem() {
    const Domain domain = gradedSquare(0.1, 0.1);
    SizeOptions options;
    options.sources.push_back({Vec2(0.5, 0.5), 0.005, 0.3});
    const auto field = makeSizeField(domain, analyseTopology(domain), options);
    QVERIFY(field->size(Vec2(0.5, 0.5)) < 0.007);
    QVERIFY(field->size(Vec2(0.65, 0.5)) < 0.08);
    QVERIFY(field->size(Vec2(0.65, 0.5)) > field->size(Vec2(0.55, 0.5)));
    QVERIFY(std::abs(field->size(Vec2(0.05, 0.05)) - 0.1) < 1e-6);
    QVERIFY(field->minSize(BBox{Vec2(0.4, 0.4), Vec2(0.6, 0.6)}) <= 0.0051);
  }
};

QTEST_APPLESS_MAIN(TestSizing)
#include "test_sizing.moc"
