#include <QTest>

#include "core/improve/improve_report.h"
#include "core/quality/triangle_quality.h"
#include "support/test_meshes.h"

using namespace fm;

class TestImproveReport : public QObject {
  Q_OBJECT

 private slots:
  void agreesWithThePerTriangleMeasures_data() {
    QTest::addColumn<int>("seed");
    for (int seed = 1; seed <= 5; ++seed) QTest::newRow(std::to_string(seed).c_str()) << seed;
  }
  void agreesWithThePerTriangleMeasures() {
    QFETCH(int, seed);
    TriMesh mesh = test::structuredRectangle(15, 9, 2.0, 1.0);
    test::jitterInterior(mesh, 0.49, static_cast<std::uint32_t>(seed));
    double minRho = 1, sumRho = 0, minAngle = 180, maxAngle = 0;
    int below = 0;
    for (const Triangle& t : mesh.triangles) {
      const Vec2 &a = mesh.point(t[0]), &b = mesh.point(t[1]), &c = mesh.point(t[2]);
      const double rho = radiusRatio(a, b, c);
      minRho = std::min(minRho, rho);
      sumRho += rho;
      below += rho < 0.7;
      minAngle = std::min(minAngle, minAngleDegrees(a, b, c));
      maxAngle = std::max(maxAngle, maxAngleDegrees(a, b, c));
    }
    const QualitySnapshot q = measureQuality(mesh, 0.7);
    QCOMPARE(q.triangles, mesh.numTriangles());
    QCOMPARE(q.minRadiusRatio, minRho);
    QVERIFY(std::abs(q.meanRadiusRatio - sumRho / mesh.numTriangles()) < 1e-15);
    QCOMPARE(q.belowThreshold, below);
    QCOMPARE(q.threshold, 0.7);
    QVERIFY(std::abs(q.minAngle - minAngle) < 1e-12);
    QVERIFY(std::abs(q.maxAngle - maxAngle) < 1e-12);
    QCOMPARE(q.inverted, 0);
  }

  void countsDegenerateAndInvertedTriangles() {
    TriMesh mesh;
    for (Vec2 p : {Vec2(0, 0), Vec2(1, 0), Vec2(0.5, 1), Vec2(2, 0), Vec2(0.5, -1)})
      mesh.addPoint(p);
    mesh.addTriangle(0, 1, 2);  // fine
    mesh.addTriangle(0, 1, 3);  // collinear: 0 and 180 degrees
    mesh.addTriangle(0, 1, 4);  // clockwise
    const QualitySnapshot q = measureQuality(mesh);
    QCOMPARE(q.inverted, 2);
    QCOMPARE(q.minAngle, 0.0);
    QCOMPARE(q.maxAngle, 180.0);
    QVERIFY(q.minRadiusRatio < 0);
    QCOMPARE(q.belowThreshold, 2);
  }

  void emptyMeshHasNoTriangles() {
    const QualitySnapshot q = measureQuality(TriMesh{});
    QCOMPARE(q.triangles, 0);
    QCOMPARE(q.belowThreshold, 0);
  }

  void countsAdd() {
    ImproveCounts a, b;
    a.moves = 3;
    a.flips = 1;
    b.moves = 2;
    b.collapses = 4;
    b.sweeps = 1;
    a += b;
    QCOMPARE(a.moves, std::int64_t(5));
    QCOMPARE(a.flips, std::int64_t(1));
    QCOMPARE(a.collapses, std::int64_t(4));
    QCOMPARE(a.sweeps, std::int64_t(1));
  }
};

QTEST_APPLESS_MAIN(TestImproveReport)
#include "test_improve_report.moc"
