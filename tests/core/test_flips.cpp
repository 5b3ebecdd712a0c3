#include <QTest>

#include "core/geometry/predicates.h"
#include "core/improve/edge_flipping.h"
#include "core/improve/improve_report.h"
#include "support/test_meshes.h"

using namespace fm;

#define VERIFY_IMPROVED(mesh, domain)                                    \
  do {                                                                   \
    const std::string problem = test::improvedMeshProblem(mesh, domain); \
    QVERIFY2(problem.empty(), problem.c_str());                          \
  } while (false)

Q_DECLARE_METATYPE(fm::TriMesh)

namespace {

TriMesh jittered(TriMesh mesh, std::uint32_t seed, double amount = 0.45) {
  test::jitterInterior(mesh, amount, seed);
  return mesh;
}

TriMesh constrainedRectangle() {
  TriMesh mesh = test::structuredRectangle(12, 12);
  test::constrainMiddleRow(mesh, 12, 12);
  return mesh;
}

// Counts the interior unconstrained edges whose opposite apex lies strictly inside the
// circumcircle, with the exact incircle test, independently of the code under test.
int nonDelaunayEdges(const TriMesh& mesh) {
  int bad = 0;
  for (int t = 0; t < mesh.numTriangles(); ++t)
    for (int i = 0; i < 3; ++i) {
      const int u = mesh.neighbours[static_cast<size_t>(t)][static_cast<size_t>(i)];
      if (u < 0 || mesh.isConstrained(t, i)) continue;
      const Triangle& tri = mesh.triangle(t);
      const Triangle& other = mesh.triangle(u);
      const int a = tri[(i + 1) % 3], b = tri[(i + 2) % 3];
      int apex = -1;
      for (int w : other)
        if (w != a && w != b) apex = w;
      if (incircle(mesh.point(tri[0]), mesh.point(tri[1]), mesh.point(tri[2]), mesh.point(apex)) >
          0)
        ++bad;
    }
  return bad;
}

std::vector<std::pair<int, int>> sortedSegments(const TriMesh& mesh) {
  std::vector<std::pair<int, int>> out;
  for (const Segment& s : mesh.segments) out.push_back({std::min(s.a, s.b), std::max(s.a, s.b)});
  std::sort(out.begin(), out.end());
  return out;
}

// A kite cut by its long diagonal 0-2, which is not Delaunay: 3 lies in the circumcircle of 0-1-2.
TriMesh skinnyQuad() {
  TriMesh mesh;
  for (Vec2 p : {Vec2(0, 0), Vec2(4, -0.5), Vec2(5, 0), Vec2(4, 0.5)}) mesh.addPoint(p);
  mesh.addTriangle(0, 1, 2);
  mesh.addTriangle(0, 2, 3);
  test::addBoundarySegments(mesh);
  return mesh;
}

}  // namespace

class TestFlips : public QObject {
  Q_OBJECT

 private slots:
  void delaunayFlipsGiveAConstrainedDelaunayMesh_data() {
    QTest::addColumn<TriMesh>("mesh");
    QTest::newRow("structured") << jittered(test::structuredRectangle(20, 20), 1);
    QTest::newRow("thin structured") << jittered(test::structuredRectangle(40, 6, 4.0, 0.3), 2);
    QTest::newRow("square with hole") << jittered(test::squareWithHole(24), 3);
    QTest::newRow("interior constraint") << jittered(constrainedRectangle(), 4);
    QTest::newRow("equilateral") << jittered(test::equilateralStrip(20, 14), 5, 0.3);
  }
  void delaunayFlipsGiveAConstrainedDelaunayMesh() {
    QFETCH(TriMesh, mesh);
    const Domain domain = test::domainOf(mesh);
    const int badBefore = nonDelaunayEdges(mesh);
    QVERIFY(badBefore > 0);
    const auto segmentsBefore = sortedSegments(mesh);
    const double areaBefore = mesh.area();

    EdgeFlipping flipping(mesh);
    std::int64_t flips = 0;
    double progress = flipping.progress();
    while (!flipping.done()) {
      const StepEvent event = flipping.step();
      QVERIFY(flipping.progress() >= progress);
      progress = flipping.progress();
      if (const auto* flip = std::get_if<EdgeFlip>(&event)) {
        ++flips;
        // The record names the new diagonal, now an edge of both triangles.
        const Triangle& t0 = flipping.mesh().triangle(flip->t0);
        QVERIFY(std::count(t0.begin(), t0.end(), flip->c) == 1);
        QVERIFY(std::count(t0.begin(), t0.end(), flip->d) == 1);
      }
    }
    QCOMPARE(flipping.counts().flips, flips);
    QVERIFY(flips >= badBefore / 2);
    QCOMPARE(nonDelaunayEdges(flipping.mesh()), 0);
    VERIFY_IMPROVED(flipping.mesh(), domain);
    QVERIFY(sortedSegments(flipping.mesh()) == segmentsBefore);
    QVERIFY(std::abs(flipping.mesh().area() - areaBefore) < 1e-12 * std::abs(areaBefore));
    for (int t = 0; t < flipping.mesh().numTriangles(); ++t)
      for (int i = 0; i < 3; ++i) QVERIFY(isLocallyDelaunay(flipping.mesh(), t, i));
  }

  void delaunayRaisesTheMinimumAngle() {
    TriMesh mesh = jittered(test::structuredRectangle(20, 20), 9);
    const QualitySnapshot before = measureQuality(mesh);
    EdgeFlipping flipping(mesh);
    runToEnd(flipping);
    QVERIFY(measureQuality(flipping.mesh()).minAngle >= before.minAngle);
  }

  void aDelaunayMeshNeedsNoFlip() {
    TriMesh mesh = test::equilateralStrip(12, 8);
    const auto triangles = mesh.triangles;
    EdgeFlipping flipping(mesh);
    runToEnd(flipping);
    QCOMPARE(flipping.counts().flips, std::int64_t(0));
    QVERIFY(flipping.mesh().triangles == triangles);
  }

  void flipsTheWrongDiagonalOnce() {
    TriMesh mesh = skinnyQuad();
    const Domain domain = test::domainOf(mesh);
    EdgeFlipping flipping(mesh);
    const EdgeFlip flip = std::get<EdgeFlip>(flipping.step());
    QCOMPARE(std::minmax(flip.a, flip.b), std::minmax(0, 2));
    QCOMPARE(std::minmax(flip.c, flip.d), std::minmax(1, 3));
    runToEnd(flipping);
    QCOMPARE(flipping.counts().flips, std::int64_t(1));
    QCOMPARE(flipping.mesh().triangle(0), (Triangle{1, 2, 3}));
    QCOMPARE(flipping.mesh().triangle(1), (Triangle{3, 0, 1}));
    VERIFY_IMPROVED(flipping.mesh(), domain);
  }

  void constrainedEdgesNeverFlip_data() {
    QTest::addColumn<int>("criterion");
    for (FlipCriterion c : {FlipCriterion::Delaunay, FlipCriterion::MaxMinAngle,
                            FlipCriterion::MinMaxAngle, FlipCriterion::Valence})
      QTest::newRow(std::string(flipCriterionName(c)).c_str()) << static_cast<int>(c);
  }
  void constrainedEdgesNeverFlip() {
    QFETCH(int, criterion);
    TriMesh mesh = skinnyQuad();
    mesh.segments.push_back({0, 2, 5});  // the bad diagonal is now an interior constraint
    mesh.buildAdjacency();
    const auto triangles = mesh.triangles;
    FlipOptions options;
    options.criterion = static_cast<FlipCriterion>(criterion);
    EdgeFlipping flipping(mesh, options);
    QVERIFY(flipping.done());
    QVERIFY(flipping.mesh().triangles == triangles);

    // On a bigger mesh: every segment survives every criterion.
    TriMesh big = jittered(constrainedRectangle(), 8);
    const Domain bigDomain = test::domainOf(big);
    const auto segmentsBefore = sortedSegments(big);
    EdgeFlipping bigFlipping(big, options);
    runToEnd(bigFlipping);
    QVERIFY(sortedSegments(bigFlipping.mesh()) == segmentsBefore);
    VERIFY_IMPROVED(bigFlipping.mesh(), bigDomain);
  }

  // Started from the edges of the poor triangles only, the max-min loop makes the same flips as
  // from every edge on a mesh whose poor triangles are the ones to mend, and tests fewer edges.
  void focusedFlipsStartFromThePoorTriangles() {
    TriMesh mesh = test::structuredRectangle(30, 30);
    test::jitterInterior(mesh, 0.15, 3);
    FlipOptions all;
    all.criterion = FlipCriterion::MaxMinAngle;
    FlipOptions focused = all;
    focused.focusBelow = 0.7;  // the grid's right triangles have 0.83
    EdgeFlipping everywhere(mesh, all), poorOnly(mesh, focused);
    const double startAll = everywhere.progress(), startFocused = poorOnly.progress();
    QCOMPARE(startAll, 0.0);
    QCOMPARE(startFocused, 0.0);
    std::int64_t stepsAll = runToEnd(everywhere).steps, stepsFocused = runToEnd(poorOnly).steps;
    QVERIFY(stepsFocused < stepsAll);
    QVERIFY(poorOnly.counts().flips > 0);
    const QualitySnapshot a = measureQuality(everywhere.mesh()),
                          b = measureQuality(poorOnly.mesh());
    QVERIFY(b.minAngle >= measureQuality(mesh).minAngle);
    QCOMPARE(b.minRadiusRatio, a.minRadiusRatio);
    VERIFY_IMPROVED(poorOnly.mesh(), test::domainOf(mesh));
  }

  void qualityFlipsImproveTheirAngle() {
    TriMesh maxmin = jittered(test::structuredRectangle(20, 20), 13);
    TriMesh minmax = maxmin;
    const Domain domain = test::domainOf(maxmin);
    const QualitySnapshot before = measureQuality(maxmin);

    FlipOptions options;
    options.criterion = FlipCriterion::MaxMinAngle;
    EdgeFlipping raise(maxmin, options);
    runToEnd(raise);
    QVERIFY(raise.counts().flips > 0);
    QVERIFY(measureQuality(raise.mesh()).minAngle >= before.minAngle);
    VERIFY_IMPROVED(raise.mesh(), domain);

    options.criterion = FlipCriterion::MinMaxAngle;
    EdgeFlipping lower(minmax, options);
    runToEnd(lower);
    QVERIFY(lower.counts().flips > 0);
    QVERIFY(measureQuality(lower.mesh()).maxAngle <= before.maxAngle);
    VERIFY_IMPROVED(lower.mesh(), domain);
  }

  void valenceFlipsBalanceTheGrid() {
    // Alternating diagonals give interior valences 4 and 8; balancing brings them to 6.
    TriMesh mesh = test::structuredRectangle(12, 12);
    const Domain domain = test::domainOf(mesh);
    auto interiorDeviation = [](const TriMesh& m) {
      std::vector<int> valence(static_cast<size_t>(m.numPoints()), 0);
      for (const Triangle& t : m.triangles)
        for (int v : t) ++valence[static_cast<size_t>(v)];
      const std::vector<bool> interior = test::interiorVertices(m);
      int deviation = 0;
      for (int v = 0; v < m.numPoints(); ++v)
        if (interior[static_cast<size_t>(v)])
          deviation +=
              (valence[static_cast<size_t>(v)] - 6) * (valence[static_cast<size_t>(v)] - 6);
      return deviation;
    };
    const int before = interiorDeviation(mesh);
    FlipOptions options;
    options.criterion = FlipCriterion::Valence;
    EdgeFlipping flipping(mesh, options);
    runToEnd(flipping);
    QVERIFY(flipping.counts().flips > 0);
    QVERIFY2(interiorDeviation(flipping.mesh()) < before / 2,
             qPrintable(QString("%1 -> %2").arg(before).arg(interiorDeviation(flipping.mesh()))));
    VERIFY_IMPROVED(flipping.mesh(), domain);
  }

  void criterionNamesRoundTrip() {
    for (FlipCriterion c : {FlipCriterion::Delaunay, FlipCriterion::MaxMinAngle,
                            FlipCriterion::MinMaxAngle, FlipCriterion::Valence})
      QCOMPARE(parseFlipCriterion(flipCriterionName(c)), std::optional(c));
    QCOMPARE(parseFlipCriterion("quality"), std::optional<FlipCriterion>());
  }
};

QTEST_APPLESS_MAIN(TestFlips)
#include "test_flips.moc"
