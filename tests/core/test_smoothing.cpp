#include <tbb/task_arena.h>

#include <QTest>
#include <set>

#include "core/geometry/predicates.h"
#include "core/improve/improve_report.h"
#include "core/improve/smoothing.h"
#include "core/quality/triangle_quality.h"
#include "support/test_meshes.h"

using namespace fm;

#define VERIFY_IMPROVED(mesh, domain)                                    \
  do {                                                                   \
    const std::string problem = test::improvedMeshProblem(mesh, domain); \
    QVERIFY2(problem.empty(), problem.c_str());                          \
  } while (false)

Q_DECLARE_METATYPE(fm::TriMesh)
Q_DECLARE_METATYPE(fm::SmoothingMethod)

namespace {

TriMesh jittered(TriMesh mesh, std::uint32_t seed) {
  test::jitterInterior(mesh, 0.45, seed);
  return mesh;
}

TriMesh constrainedRectangle() {
  TriMesh mesh = test::structuredRectangle(12, 12);
  test::constrainMiddleRow(mesh, 12, 12);
  return mesh;
}

// The positions of the vertices that are not interior (they must not move with fixed boundary).
std::vector<Vec2> boundaryPositions(const TriMesh& mesh) {
  const std::vector<bool> interior = test::interiorVertices(mesh);
  std::vector<Vec2> out;
  for (int v = 0; v < mesh.numPoints(); ++v)
    if (!interior[static_cast<size_t>(v)]) out.push_back(mesh.point(v));
  return out;
}

}  // namespace

class TestSmoothing : public QObject {
  Q_OBJECT

 private slots:
  void guardedMethodsNeverLowerTheMinimum_data() {
    QTest::addColumn<TriMesh>("mesh");
    QTest::addColumn<SmoothingMethod>("method");
    for (SmoothingMethod method : {SmoothingMethod::Smart, SmoothingMethod::Optimize}) {
      const std::string name(smoothingMethodName(method));
      auto row = [&](const char* what, TriMesh mesh) {
        QTest::newRow((name + " " + what).c_str()) << std::move(mesh) << method;
      };
      row("structured", jittered(test::structuredRectangle(16, 16), 1));
      row("thin structured", jittered(test::structuredRectangle(30, 7, 3.0, 0.5), 2));
      row("equilateral", jittered(test::equilateralStrip(20, 12, 0.1), 3));
      row("square with hole", jittered(test::squareWithHole(20), 4));
      row("interior constraint", jittered(constrainedRectangle(), 5));
    }
  }
  void guardedMethodsNeverLowerTheMinimum() {
    QFETCH(TriMesh, mesh);
    QFETCH(SmoothingMethod, method);
    const Domain domain = test::domainOf(mesh);
    const QualitySnapshot before = measureQuality(mesh);
    const std::vector<Vec2> fixedBefore = boundaryPositions(mesh);
    QCOMPARE(before.inverted, 0);

    SmoothingOptions options;
    options.method = method;
    options.iterations = 5;
    Smoothing smoothing(mesh, options);
    double worst = before.minRadiusRatio;
    while (!smoothing.done()) {
      smoothing.step();
      // The guard holds after every single move, not only at the end.
      const double now = measureQuality(smoothing.mesh()).minRadiusRatio;
      QVERIFY2(now >= worst, qPrintable(QString("min rho fell from %1 to %2").arg(worst).arg(now)));
      worst = now;
    }
    const QualitySnapshot after = measureQuality(smoothing.mesh());
    QVERIFY(after.minRadiusRatio >= before.minRadiusRatio);
    QVERIFY2(after.meanRadiusRatio > before.meanRadiusRatio + 0.01,
             qPrintable(
                 QString("mean %1 -> %2").arg(before.meanRadiusRatio).arg(after.meanRadiusRatio)));
    QCOMPARE(after.inverted, 0);
    VERIFY_IMPROVED(smoothing.mesh(), domain);
    QVERIFY(boundaryPositions(smoothing.mesh()) == fixedBefore);
    QVERIFY(smoothing.counts().moves > 0);
    QCOMPARE(smoothing.progress(), 1.0);
  }

  void optimizeRaisesTheMinimum() {
    // The ascent works on the worst triangle itself, so it lifts the minimum where Laplace moves
    // would be refused.
    TriMesh mesh = jittered(test::structuredRectangle(16, 16), 7);
    const QualitySnapshot before = measureQuality(mesh);
    SmoothingOptions options;
    options.method = SmoothingMethod::Optimize;
    options.iterations = 5;
    Smoothing smoothing(mesh, options);
    runToEnd(smoothing);
    QVERIFY2(measureQuality(smoothing.mesh()).minRadiusRatio > before.minRadiusRatio + 0.05,
             qPrintable(QString::number(measureQuality(smoothing.mesh()).minRadiusRatio)));
  }

  void plainLaplaceInvertsWhereSmartRefuses() {
    TriMesh laplaceMesh = test::invertingStar();
    QCOMPARE(measureQuality(laplaceMesh).inverted, 0);
    SmoothingOptions options;
    options.method = SmoothingMethod::Laplace;
    options.iterations = 1;
    Smoothing laplace(laplaceMesh, options);
    const StepEvent event = laplace.step();
    QVERIFY(laplace.done());
    const VertexMove& move = std::get<VertexMove>(event);
    QCOMPARE(move.vertex, 0);
    QVERIFY(move.accepted);
    QCOMPARE(move.to, Vec2(0.0, (0 + 1 + 0 - 3 - 0.1 - 3) / 6.0));
    QCOMPARE(measureQuality(laplace.mesh()).inverted, 2);

    TriMesh smartMesh = test::invertingStar();
    options.method = SmoothingMethod::Smart;
    Smoothing smart(smartMesh, options);
    const VertexMove refused = std::get<VertexMove>(smart.step());
    QVERIFY(!refused.accepted);
    QCOMPARE(refused.to, refused.from);
    QCOMPARE(smart.mesh().point(0), Vec2(0, 0));
    QCOMPARE(smart.counts().rejectedMoves, std::int64_t(1));
    QCOMPARE(measureQuality(smart.mesh()).inverted, 0);
  }

  void unguardedAndSpringMethodsKeepValidity_data() {
    QTest::addColumn<TriMesh>("mesh");
    QTest::addColumn<SmoothingMethod>("method");
    for (SmoothingMethod method :
         {SmoothingMethod::Laplace, SmoothingMethod::Weighted, SmoothingMethod::Spring}) {
      const std::string name(smoothingMethodName(method));
      QTest::newRow((name + " structured").c_str())
          << jittered(test::structuredRectangle(16, 16), 11) << method;
      QTest::newRow((name + " hole").c_str()) << jittered(test::squareWithHole(20), 12) << method;
    }
  }
  void unguardedAndSpringMethodsKeepValidity() {
    // On these convex-starred meshes even plain Laplace stays valid; all three must raise the
    // mean quality and keep the boundary where it was.
    QFETCH(TriMesh, mesh);
    QFETCH(SmoothingMethod, method);
    const Domain domain = test::domainOf(mesh);
    const QualitySnapshot before = measureQuality(mesh);
    const std::vector<Vec2> fixedBefore = boundaryPositions(mesh);
    SmoothingOptions options;
    options.method = method;
    options.iterations = 10;
    Smoothing smoothing(mesh, options);
    const RunOutcome outcome = runToEnd(smoothing);
    QVERIFY(outcome.ok());
    const QualitySnapshot after = measureQuality(smoothing.mesh());
    QCOMPARE(after.inverted, 0);
    QVERIFY2(after.meanRadiusRatio > before.meanRadiusRatio,
             qPrintable(
                 QString("mean %1 -> %2").arg(before.meanRadiusRatio).arg(after.meanRadiusRatio)));
    VERIFY_IMPROVED(smoothing.mesh(), domain);
    QVERIFY(boundaryPositions(smoothing.mesh()) == fixedBefore);
  }

  void weightedAndSpringRefuseInversions() {
    for (SmoothingMethod method : {SmoothingMethod::Weighted, SmoothingMethod::Spring}) {
      TriMesh mesh = test::invertingStar();
      SmoothingOptions options;
      options.method = method;
      options.iterations = 20;
      Smoothing smoothing(mesh, options);
      runToEnd(smoothing);
      QCOMPARE(measureQuality(smoothing.mesh()).inverted, 0);
    }
  }

  void weightedMovesToTheCentroidOfTheIncidencePolygon() {
    // An irregular pentagon around one free vertex; its centroid by the shoelace formula.
    TriMesh mesh;
    mesh.addPoint(Vec2(0.3, 0.1));
    const std::vector<Vec2> ring = {Vec2(-1, -1), Vec2(1.5, -1), Vec2(2, 0.5), Vec2(0, 1.2),
                                    Vec2(-1.2, 0.4)};
    for (const Vec2& p : ring) mesh.addPoint(p);
    for (int i = 1; i <= 5; ++i) mesh.addTriangle(0, i, i % 5 + 1);
    test::addBoundarySegments(mesh);
    double area = 0;
    Vec2 moment = Vec2::Zero();
    for (size_t i = 0; i < ring.size(); ++i) {
      const Vec2& p = ring[i];
      const Vec2& q = ring[(i + 1) % ring.size()];
      const double c = p.x() * q.y() - q.x() * p.y();
      area += c / 2;
      moment += c * (p + q) / 6;
    }
    SmoothingOptions options;
    options.method = SmoothingMethod::Weighted;
    options.iterations = 1;
    Smoothing smoothing(mesh, options);
    const VertexMove move = std::get<VertexMove>(smoothing.step());
    QVERIFY(move.accepted);
    QVERIFY((move.to - moment / area).norm() < 1e-14);
  }

  void springNeverMakesSlivers() {
    // Each accepted move keeps the worst radius ratio around its vertex above the floor (or
    // above its old value), so the mesh's minimum never falls below min(old minimum, floor).
    TriMesh mesh = jittered(test::equilateralStrip(16, 12), 23);
    SmoothingOptions options;
    options.method = SmoothingMethod::Spring;
    options.iterations = 15;
    options.spring.restLength = 1.3;  // everything wants to grow: a hard test for the floor
    Smoothing smoothing(mesh, options);
    double worst = measureQuality(smoothing.mesh()).minRadiusRatio;
    while (!smoothing.done()) {
      smoothing.step();
      const double now = measureQuality(smoothing.mesh()).minRadiusRatio;
      QVERIFY(now >= std::min(worst, options.spring.qualityFloor));
      worst = now;
    }
    QVERIFY(smoothing.counts().moves > 0);
  }

  void springEvensOutEdgeLengths() {
    // A uniform rest length pulls the jittered grid's edge lengths together.
    TriMesh mesh = jittered(test::structuredRectangle(16, 16), 21);
    const Domain domain = test::domainOf(mesh);
    auto lengthSpread = [](const TriMesh& m) {
      double sum = 0, sumSquares = 0;
      int count = 0;
      for (const Triangle& t : m.triangles)
        for (int i = 0; i < 3; ++i) {
          const double l = (m.point(t[i]) - m.point(t[(i + 1) % 3])).norm();
          sum += l;
          sumSquares += l * l;
          ++count;
        }
      const double mean = sum / count;
      return std::sqrt(sumSquares / count - mean * mean) / mean;
    };
    const double before = lengthSpread(mesh);
    SmoothingOptions options;
    options.method = SmoothingMethod::Spring;
    options.iterations = 30;
    options.spring.restLength = 1.0 / 16;
    Smoothing smoothing(mesh, options);
    runToEnd(smoothing);
    QVERIFY2(lengthSpread(smoothing.mesh()) < 0.9 * before,
             qPrintable(QString("%1 -> %2").arg(before).arg(lengthSpread(smoothing.mesh()))));
    VERIFY_IMPROVED(smoothing.mesh(), domain);
  }

  void slidingVerticesStayOnTheirSegments() {
    // Bunch the bottom and middle-row vertices to the left; sliding spreads them along their
    // lines, which are axis-parallel, so the coordinates across them stay exactly the same.
    const int n = 12;
    TriMesh mesh = test::structuredRectangle(n, n);
    test::constrainMiddleRow(mesh, n, n);
    for (int row : {0, n / 2})
      for (int i = 1; i < n; ++i)
        mesh.points[static_cast<size_t>(row * (n + 1) + i)].x() =
            std::pow(static_cast<double>(i) / n, 2.0);
    Domain domain;
    for (Vec2 p : {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1), Vec2(0, 0.5), Vec2(1, 0.5)})
      domain.addVertex(p);
    for (auto [a, b] : {std::pair{0, 1}, {1, 5}, {5, 2}, {2, 3}, {3, 4}, {4, 0}})
      domain.addSegment(a, b, 1);
    domain.addSegment(4, 5, 2);
    QCOMPARE(measureQuality(mesh).inverted, 0);
    const Vec2 corner = mesh.point(n);  // (1, 0), where two markers... two directions meet

    SmoothingOptions options;
    options.method = SmoothingMethod::Smart;
    options.boundary = BoundaryMode::Slide;
    options.iterations = 30;
    Smoothing smoothing(mesh, options);
    const QualitySnapshot before = measureQuality(smoothing.mesh());
    runToEnd(smoothing);
    QCOMPARE(smoothing.mesh().point(n), corner);
    QCOMPARE(smoothing.mesh().point(0), Vec2(0, 0));
    for (int row : {0, n / 2}) {
      double previous = -1;
      for (int i = 0; i <= n; ++i) {
        const Vec2& p = smoothing.mesh().point(row * (n + 1) + i);
        QCOMPARE(p.y(), static_cast<double>(row) / n);
        QVERIFY(p.x() > previous);
        previous = p.x();
      }
    }
    // The first bottom edge was 1/144 long; sliding must have lengthened it a lot.
    QVERIFY(smoothing.mesh().point(1).x() > 3.0 / 144);
    QVERIFY(measureQuality(smoothing.mesh()).minRadiusRatio > before.minRadiusRatio);
    VERIFY_IMPROVED(smoothing.mesh(), domain);
  }

  void slidingKeepsCornersAndMarkerChangesFixed() {
    // Two markers along the bottom: the vertex where they meet stays, though it is straight.
    const int n = 8;
    TriMesh mesh = test::structuredRectangle(n, n);
    for (Segment& s : mesh.segments)
      if (mesh.point(s.a).y() == 0 && mesh.point(s.b).y() == 0 &&
          std::max(mesh.point(s.a).x(), mesh.point(s.b).x()) <= 0.5)
        s.marker = 7;
    mesh.buildAdjacency();
    VertexMobility mobility(mesh, BoundaryMode::Slide);
    QCOMPARE(mobility.kind(n / 2), VertexMobility::Kind::Fixed);  // (0.5, 0): markers 7 and 1
    QCOMPARE(mobility.kind(1), VertexMobility::Kind::Sliding);
    QCOMPARE(mobility.kind(0), VertexMobility::Kind::Fixed);  // a corner
    QCOMPARE(mobility.kind(n + 2), VertexMobility::Kind::Free);
    VertexMobility fixedMobility(mesh, BoundaryMode::Fixed);
    QCOMPARE(fixedMobility.kind(1), VertexMobility::Kind::Fixed);
  }

  void stepsReportTheirMoves() {
    TriMesh mesh = jittered(test::structuredRectangle(8, 8), 31);
    SmoothingOptions options;
    options.iterations = 2;
    options.tolerance = 0;
    Smoothing smoothing(mesh, options);
    const int interior = 7 * 7;
    int steps = 0;
    double lastProgress = 0;
    while (!smoothing.done()) {
      const VertexMove move = std::get<VertexMove>(smoothing.step());
      QCOMPARE(smoothing.mesh().point(move.vertex), move.accepted ? move.to : move.from);
      QVERIFY(smoothing.progress() >= lastProgress);
      lastProgress = smoothing.progress();
      ++steps;
    }
    QCOMPARE(steps, 2 * interior);
    QCOMPARE(smoothing.counts().sweeps, std::int64_t(2));
    QCOMPARE(smoothing.counts().moves + smoothing.counts().rejectedMoves, std::int64_t(steps));
  }

  // Focused on the triangles below 0.5, the first sweep visits exactly their movable corners,
  // and each later one only corners of poor triangles around what the sweep before moved.
  void focusedSweepsVisitOnlyThePoorNeighbourhoods() {
    TriMesh mesh = test::structuredRectangle(16, 16);
    test::jitterInterior(mesh, 0.3, 5);
    SmoothingOptions options;
    options.iterations = 4;
    options.tolerance = 0;
    options.focusBelow = 0.5;
    const std::vector<bool> interior = test::interiorVertices(mesh);
    std::set<int> firstSweep;
    for (const Triangle& t : mesh.triangles)
      if (radiusRatio(mesh.point(t[0]), mesh.point(t[1]), mesh.point(t[2])) < 0.5)
        for (int v : t)
          if (interior[static_cast<size_t>(v)]) firstSweep.insert(v);
    QVERIFY2(!firstSweep.empty() && firstSweep.size() < size_t(15 * 15) / 2,
             qPrintable(QString::number(firstSweep.size())));
    Smoothing smoothing(mesh, options);
    std::vector<int> visited;
    while (!smoothing.done() && smoothing.counts().sweeps == 0)
      visited.push_back(std::get<VertexMove>(smoothing.step()).vertex);
    QCOMPARE(std::set<int>(visited.begin(), visited.end()), firstSweep);
    QCOMPARE(visited.size(), firstSweep.size());
    runToEnd(smoothing);
    const QualitySnapshot before = measureQuality(mesh), after = measureQuality(smoothing.mesh());
    QVERIFY(after.minRadiusRatio >= before.minRadiusRatio);
    QVERIFY(after.belowThreshold < before.belowThreshold);
    QVERIFY(smoothing.counts().moves + smoothing.counts().rejectedMoves <
            std::int64_t(4 * 15 * 15));
    VERIFY_IMPROVED(smoothing.mesh(), test::domainOf(mesh));
  }

  void stopsWhenConverged() {
    // An exactly regular grid interior is already at its neighbours' centroids.
    TriMesh mesh = test::equilateralStrip(10, 10);
    SmoothingOptions options;
    options.iterations = 50;
    Smoothing smoothing(mesh, options);
    runToEnd(smoothing);
    QVERIFY(smoothing.counts().sweeps < 50);
  }

  void stepManyMatchesSteppingOneByOne() {
    // Levels of more than a hundred vertices (a grid's levels are its anti-diagonals), so the
    // batch runs them on both threads; sliding boundary vertices and a focused run included.
    const TriMesh start = jittered(test::structuredRectangle(150, 150), 9);
    for (SmoothingMethod method :
         {SmoothingMethod::Smart, SmoothingMethod::Laplace, SmoothingMethod::Weighted}) {
      for (double focus : {0.0, 0.95}) {
        SmoothingOptions options;
        options.method = method;
        options.boundary = BoundaryMode::Slide;
        options.focusBelow = focus;
        Smoothing stepped(start, options), batched(start, options);
        std::int64_t steps = 0, batchSteps = 0;
        while (!stepped.done()) stepped.step(), ++steps;
        tbb::task_arena(2).execute([&] {
          while (!batched.done()) batchSteps += batched.stepMany(1 << 20);
        });
        const std::string name(smoothingMethodName(method));
        QVERIFY2(stepped.mesh().points == batched.mesh().points, name.c_str());
        QCOMPARE(batchSteps, steps);
        QCOMPARE(batched.counts().moves, stepped.counts().moves);
        QCOMPARE(batched.counts().rejectedMoves, stepped.counts().rejectedMoves);
        QVERIFY(stepped.counts().moves > 0);
      }
    }
  }

  void sweepsMoveAsInIndexOrder() {
    // Laplace by hand, Gauss-Seidel in vertex order, neighbours summed in the order of their
    // triangles: the level order must give the same positions, bit for bit.
    TriMesh mesh = jittered(test::structuredRectangle(40, 30), 4);
    const std::vector<bool> interior = test::interiorVertices(mesh);
    std::vector<Vec2> expected = mesh.points;
    for (int sweep = 0; sweep < 3; ++sweep)
      for (int v = 0; v < mesh.numPoints(); ++v) {
        if (!interior[static_cast<size_t>(v)]) continue;
        Vec2 sum = Vec2::Zero();
        int count = 0;
        for (const Triangle& t : mesh.triangles)
          for (int k = 0; k < 3; ++k)
            if (t[k] == v) sum += expected[static_cast<size_t>(t[(k + 1) % 3])], ++count;
        expected[static_cast<size_t>(v)] = sum / count;
      }
    SmoothingOptions options;
    options.method = SmoothingMethod::Laplace;
    options.tolerance = 0;
    Smoothing smoothing(mesh, options);
    runToEnd(smoothing);
    QVERIFY(smoothing.mesh().points == expected);
  }

  void methodNamesRoundTrip() {
    for (SmoothingMethod m :
         {SmoothingMethod::Laplace, SmoothingMethod::Smart, SmoothingMethod::Weighted,
          SmoothingMethod::Optimize, SmoothingMethod::Spring})
      QCOMPARE(parseSmoothingMethod(smoothingMethodName(m)), std::optional(m));
    QCOMPARE(parseSmoothingMethod("jacobi"), std::optional<SmoothingMethod>());
    QCOMPARE(parseBoundaryMode("slide"), std::optional(BoundaryMode::Slide));
  }
};

QTEST_APPLESS_MAIN(TestSmoothing)
#include "test_smoothing.moc"
