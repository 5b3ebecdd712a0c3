#include <tbb/task_arena.h>

#include <QTest>
#include <cmath>
#include <limits>
#include <random>

#include "core/mesh/verify_topology.h"

using namespace fm;
using Kind = TopologyIssue::Kind;

namespace {

std::vector<Vec2> rectangle(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

// A structured mesh of nx x ny cells over [0, nx] x [0, ny], each cell split by its diagonal.
TriMesh gridMesh(int nx, int ny) {
  TriMesh mesh;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) mesh.addPoint({double(i), double(j)});
  auto id = [&](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      mesh.addTriangle(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      mesh.addTriangle(id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
  }
  return mesh;
}

// The grid with the cells in [x0, x1) x [y0, y1) left out.
TriMesh gridMeshWithout(int nx, int ny, int x0, int y0, int x1, int y1) {
  TriMesh full = gridMesh(nx, ny);
  TriMesh mesh;
  mesh.points = full.points;
  for (int t = 0; t < full.numTriangles(); ++t) {
    const int cell = t / 2, i = cell % nx, j = cell / nx;
    if (i >= x0 && i < x1 && j >= y0 && j < y1) continue;
    const Triangle& tri = full.triangle(t);
    mesh.addTriangle(tri[0], tri[1], tri[2]);
  }
  return mesh;
}

Domain rectangleDomain(double w, double h) {
  Domain d;
  d.addLoop(rectangle(0, 0, w, h));
  return d;
}

#define EXPECT_OK(report) QVERIFY2((report).ok(), (report).summary().c_str())
#define EXPECT_KIND(report, kind)                                                        \
  QVERIFY2((report).has(kind), (std::string("expected ") + topologyIssueKindName(kind) + \
                                ", got " + (report).summary())                           \
                                   .c_str())

}  // namespace

class TestVerifyTopology : public QObject {
  Q_OBJECT

 private slots:
  void goodMeshes_data() {
    QTest::addColumn<int>("which");
    QTest::newRow("two triangles") << 0;
    QTest::newRow("grid, domain corners only") << 1;
    QTest::newRow("grid, every boundary vertex in the domain") << 2;
    QTest::newRow("square hole") << 3;
    QTest::newRow("interior constraint loop") << 4;
    QTest::newRow("crack") << 5;
    QTest::newRow("isolated vertex") << 6;
    QTest::newRow("corners touching") << 7;
    QTest::newRow("clockwise domain") << 8;
  }
  void goodMeshes() {
    QFETCH(int, which);
    TriMesh mesh;
    Domain domain;
    switch (which) {
      case 0:
        mesh = gridMesh(1, 1);
        domain = rectangleDomain(1, 1);
        break;
      case 1:
        mesh = gridMesh(5, 3);
        domain = rectangleDomain(5, 3);
        break;
      case 2: {
        mesh = gridMesh(3, 2);
        domain.addLoop(
            {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 1}, {3, 2}, {2, 2}, {1, 2}, {0, 2}, {0, 1}});
        break;
      }
      case 3:
        mesh = gridMeshWithout(3, 3, 1, 1, 2, 2);
        domain = rectangleDomain(3, 3);
        domain.addLoop(rectangle(1, 1, 2, 2));
        domain.holes.push_back({1.5, 1.5});
        break;
      case 4:
        mesh = gridMesh(3, 3);
        domain = rectangleDomain(3, 3);
        domain.addLoop(rectangle(1, 1, 2, 2));
        break;
      case 5: {
        // A crack from the left side to the centre: mesh edges on both of its sides.
        mesh = gridMesh(2, 2);
        domain.addLoop({{0, 0}, {2, 0}, {2, 2}, {0, 2}, {0, 1}});
        domain.addSegment(4, domain.addVertex({1, 1}));
        break;
      }
      case 6:
        mesh = gridMesh(2, 2);
        domain = rectangleDomain(2, 2);
        domain.addVertex({1, 1});
        break;
      case 7: {
        // Two squares meeting at (1, 1): two fans there.
        for (Vec2 p :
             {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1), Vec2(2, 1), Vec2(2, 2), Vec2(1, 2)})
          mesh.addPoint(p);
        mesh.addTriangle(0, 1, 2);
        mesh.addTriangle(0, 2, 3);
        mesh.addTriangle(2, 4, 5);
        mesh.addTriangle(2, 5, 6);
        domain.addLoop(rectangle(0, 0, 1, 1));
        domain.addLoop(rectangle(1, 1, 2, 2));
        break;
      }
      case 8:
        mesh = gridMesh(2, 2);
        domain.addLoop({{0, 0}, {0, 2}, {2, 2}, {2, 0}});
        break;
    }
    const TopologyReport report = verifyTopology(mesh, domain);
    EXPECT_OK(report);
    QCOMPARE(report.summary(), std::string("ok"));
  }

  void invertedTriangle() {
    TriMesh mesh = gridMesh(2, 2);
    std::swap(mesh.triangles[3][1], mesh.triangles[3][2]);
    const TopologyReport report = verifyTopology(mesh, rectangleDomain(2, 2));
    EXPECT_KIND(report, Kind::NotCounterClockwise);
    QCOMPARE(report.issues[0].triangles, std::vector<int>{3});
    QVERIFY(report.issues[0].message.find("triangle 3") == 0);
    QVERIFY(report.issues[0].message.find("clockwise") != std::string::npos);
  }

  void degenerateTriangle() {
    TriMesh mesh;
    for (Vec2 p : {Vec2(0, 0), Vec2(1, 0), Vec2(2, 0), Vec2(1, 1)}) mesh.addPoint(p);
    mesh.addTriangle(0, 1, 3);
    mesh.addTriangle(1, 2, 3);
    mesh.addTriangle(0, 2, 1);  // flat
    const TopologyReport report = verifyTopology(mesh, Domain{});
    EXPECT_KIND(report, Kind::NotCounterClockwise);
    QVERIFY(report.issues[0].message.find("degenerate") != std::string::npos);
  }

  void invalidTrianglesAndPoints() {
    TriMesh mesh = gridMesh(1, 1);
    mesh.addTriangle(0, 1, 99);
    mesh.addTriangle(0, 0, 1);
    const TopologyReport report = verifyTopology(mesh, rectangleDomain(1, 1));
    QCOMPARE(report.issues[0].kind, Kind::InvalidTriangle);
    QCOMPARE(report.issues[1].kind, Kind::InvalidTriangle);
    QVERIFY(!report.has(Kind::AreaMismatch));  // not computed with broken triangles

    TriMesh nan = gridMesh(1, 1);
    nan.points[2].x() = std::numeric_limits<double>::quiet_NaN();
    const TopologyReport r2 = verifyTopology(nan, rectangleDomain(1, 1));
    EXPECT_KIND(r2, Kind::InvalidPoint);
    EXPECT_KIND(r2, Kind::InvalidTriangle);
  }

  void duplicateTriangleIsNonManifold() {
    TriMesh mesh = gridMesh(2, 2);
    mesh.addTriangle(mesh.triangles[0][0], mesh.triangles[0][1], mesh.triangles[0][2]);
    const TopologyReport report = verifyTopology(mesh, rectangleDomain(2, 2));
    EXPECT_KIND(report, Kind::NonManifoldEdge);
    EXPECT_KIND(report, Kind::AreaMismatch);
  }

  void threeTrianglesOnAnEdge() {
    TriMesh mesh;
    for (Vec2 p : {Vec2(0, 0), Vec2(1, 0), Vec2(0.5, 1), Vec2(0.5, -1), Vec2(0.5, 2)})
      mesh.addPoint(p);
    mesh.addTriangle(0, 1, 2);
    mesh.addTriangle(1, 0, 3);
    mesh.addTriangle(0, 1, 4);
    const TopologyReport report = verifyTopology(mesh, Domain{});
    EXPECT_KIND(report, Kind::NonManifoldEdge);
    QVERIFY(report.issues[0].message.find("has 3 triangles") != std::string::npos);
  }

  void tJunction() {
    // The left half has edge B-E; the right half has a vertex M in the middle of it.
    TriMesh mesh;
    for (Vec2 p :
         {Vec2(0, 0), Vec2(1, 0), Vec2(2, 0), Vec2(2, 2), Vec2(1, 2), Vec2(0, 2), Vec2(1, 1)})
      mesh.addPoint(p);
    const int A = 0, B = 1, C = 2, D = 3, E = 4, F = 5, M = 6;
    mesh.addTriangle(A, B, E);
    mesh.addTriangle(A, E, F);
    mesh.addTriangle(B, C, M);
    mesh.addTriangle(C, D, M);
    mesh.addTriangle(D, E, M);
    const TopologyReport report = verifyTopology(mesh, rectangleDomain(2, 2));
    QVERIFY(!report.ok());
    EXPECT_KIND(report, Kind::BoundaryEdgeOffSegment);
    EXPECT_KIND(report, Kind::OverlappingFan);
    // B-E, B-M and M-E are boundary edges; at B and at E, edges B-E and B-M (E-M) run along
    // each other, so the fans there overlap.
    QCOMPARE(report.totalIssues, std::int64_t(5));
    QCOMPARE(report.issues[0].vertices, std::vector<int>{B});
    QCOMPARE(report.issues[1].vertices, std::vector<int>{E});
    QVERIFY(!report.has(Kind::AreaMismatch));  // the area alone would not tell
  }

  void overlappingFans() {
    // Two triangles sharing only vertex 0, one inside the other's angle.
    TriMesh mesh;
    for (Vec2 p : {Vec2(0, 0), Vec2(2, 0), Vec2(0, 2), Vec2(2, 1), Vec2(1, 2)}) mesh.addPoint(p);
    mesh.addTriangle(0, 1, 2);
    mesh.addTriangle(0, 3, 4);
    const TopologyReport report = verifyTopology(mesh, Domain{});
    EXPECT_KIND(report, Kind::OverlappingFan);

    // A closed fan that winds twice around its centre.
    TriMesh twice;
    twice.addPoint({0, 0});
    for (int i = 0; i < 6; ++i) {
      const double angle = 2 * M_PI * (i % 3) / 3, radius = i < 3 ? 1.0 : 2.0;
      twice.addPoint({radius * std::cos(angle), radius * std::sin(angle)});
    }
    for (int i = 0; i < 6; ++i) twice.addTriangle(0, 1 + i, 1 + (i + 1) % 6);
    const TopologyReport r2 = verifyTopology(twice, Domain{});
    EXPECT_KIND(r2, Kind::OverlappingFan);
    bool windsTwice = false;
    for (const TopologyIssue& i : r2.issues)
      windsTwice |= i.kind == Kind::OverlappingFan && i.vertices == std::vector<int>{0} &&
                    i.message.find("wind 2 times") != std::string::npos;
    QVERIFY2(windsTwice, r2.summary().c_str());

    // An open fan that turns more than a full circle: a spiral of three triangles.
    TriMesh spiral;
    spiral.addPoint({0, 0});
    for (int i = 0; i < 5; ++i) {
      const double angle = 2 * M_PI * i / 3.5;
      spiral.addPoint({(1 + 0.2 * i) * std::cos(angle), (1 + 0.2 * i) * std::sin(angle)});
    }
    for (int i = 0; i < 4; ++i) spiral.addTriangle(0, 1 + i, 2 + i);
    const TopologyReport r3 = verifyTopology(spiral, Domain{});
    EXPECT_KIND(r3, Kind::OverlappingFan);
  }

  void gapInTheMesh() {
    const TriMesh mesh = gridMeshWithout(3, 3, 1, 1, 2, 2);
    const TopologyReport report = verifyTopology(mesh, rectangleDomain(3, 3));
    EXPECT_KIND(report, Kind::BoundaryEdgeOffSegment);
    EXPECT_KIND(report, Kind::AreaMismatch);
  }

  void missingBoundaryTriangle() {
    TriMesh mesh = gridMesh(3, 1);
    mesh.triangles.erase(mesh.triangles.begin());
    mesh.tags.pop_back();
    const TopologyReport report = verifyTopology(mesh, rectangleDomain(3, 1));
    EXPECT_KIND(report, Kind::SegmentNotRecovered);
    EXPECT_KIND(report, Kind::AreaMismatch);
  }

  void meshSpillsAcrossTheBoundary() {
    TriMesh mesh = gridMesh(2, 2);
    const int outside = mesh.addPoint({1, -1});
    mesh.addTriangle(0, outside, 1);
    const TopologyReport report = verifyTopology(mesh, rectangleDomain(2, 2));
    EXPECT_KIND(report, Kind::MeshAcrossBoundary);
    EXPECT_KIND(report, Kind::BoundaryEdgeOffSegment);
    EXPECT_KIND(report, Kind::AreaMismatch);
  }

  void meshFillsTheHole() {
    const TriMesh mesh = gridMesh(3, 3);
    Domain domain = rectangleDomain(3, 3);
    domain.addLoop(rectangle(1, 1, 2, 2));
    domain.holes.push_back({1.5, 1.5});
    const TopologyReport report = verifyTopology(mesh, domain);
    EXPECT_KIND(report, Kind::MeshAcrossBoundary);
    EXPECT_KIND(report, Kind::AreaMismatch);
  }

  void meshOfTheWrongSide() {
    // Only the hole is meshed.
    TriMesh mesh;
    for (Vec2 p : rectangle(1, 1, 2, 2)) mesh.addPoint(p);
    mesh.addTriangle(0, 1, 2);
    mesh.addTriangle(0, 2, 3);
    Domain domain = rectangleDomain(3, 3);
    domain.addLoop(rectangle(1, 1, 2, 2));
    domain.holes.push_back({1.5, 1.5});
    const TopologyReport report = verifyTopology(mesh, domain);
    EXPECT_KIND(report, Kind::BoundaryEdgeOffSegment);
    EXPECT_KIND(report, Kind::MissingDomainVertex);
    bool wrongSide = false;
    for (const TopologyIssue& i : report.issues)
      wrongSide |= i.message.find("outside the meshed region") != std::string::npos;
    QVERIFY(wrongSide);
  }

  void interiorConstraintNeedsTrianglesOnBothSides() {
    // The constraint loop's inside is left empty: its edges have one triangle each.
    const TriMesh mesh = gridMeshWithout(3, 3, 1, 1, 2, 2);
    Domain domain = rectangleDomain(3, 3);
    domain.addLoop(rectangle(1, 1, 2, 2));
    const TopologyReport report = verifyTopology(mesh, domain);
    EXPECT_KIND(report, Kind::BoundaryEdgeOffSegment);
    QVERIFY(report.issues[0].message.find("interior segment") != std::string::npos);
  }

  void segmentNotRecovered() {
    // The constraint runs along one diagonal; the mesh uses the other.
    TriMesh mesh;
    for (Vec2 p : rectangle(0, 0, 1, 1)) mesh.addPoint(p);
    mesh.addTriangle(0, 1, 3);
    mesh.addTriangle(1, 2, 3);
    Domain domain = rectangleDomain(1, 1);
    domain.addSegment(0, 2);
    const TopologyReport report = verifyTopology(mesh, domain);
    EXPECT_KIND(report, Kind::SegmentNotRecovered);
    QCOMPARE(report.issues[0].segment, 4);
    QCOMPARE(report.issues[0].message,
             std::string("domain segment 4 from (0, 0) to (1, 1) is not a union of mesh edges: "
                         "none continues it from mesh vertex 0 at (0, 0)"));
  }

  void splitPointsSlightlyOffTheSegment() {
    // A segment split at a rounded point is still recovered; a point visibly off it is not.
    Domain domain;
    domain.addLoop({{0, 0}, {1, 1.0 / 3.0}, {0, 1}});
    const Vec2 a = domain.point(0), b = domain.point(1);
    for (const double offset : {0.0, 1e-3}) {
      TriMesh mesh;
      for (int v = 0; v < 3; ++v) mesh.addPoint(domain.point(v));
      const int m = mesh.addPoint(0.7 * a + 0.3 * b + Vec2(0, -offset));
      mesh.addTriangle(0, m, 2);
      mesh.addTriangle(m, 1, 2);
      const TopologyReport report = verifyTopology(mesh, domain);
      if (offset == 0)
        EXPECT_OK(report);
      else
        EXPECT_KIND(report, Kind::SegmentNotRecovered);
    }
  }

  void splitPointOfASegmentOneUlpOffVertical() {
    // The right side runs from (1, 0) to (1 + 1 ulp, 1); its rounded midpoint has x = 1, left of
    // the exact line by half an ulp. The side is walked by y, its major axis.
    const double right = std::nextafter(1.0, 2.0);
    Domain domain;
    domain.addLoop({{0, 0}, {1, 0}, {right, 1}, {0, 1}});
    TriMesh mesh;
    for (int v = 0; v < 4; ++v) mesh.addPoint(domain.point(v));
    const int m = mesh.addPoint({1, 0.5});
    mesh.addTriangle(0, 1, m);
    mesh.addTriangle(0, m, 3);
    mesh.addTriangle(m, 2, 3);
    EXPECT_OK(verifyTopology(mesh, domain));
  }

  void interiorPointWithinRoundingOfASegment() {
    // A refinement's point 1e-17 above the bottom side, beside the side's own edge: the walk
    // takes the edge exactly on the side, not the detour through the point.
    Domain domain = rectangleDomain(1, 1);
    TriMesh mesh;
    for (Vec2 p : rectangle(0, 0, 1, 1)) mesh.addPoint(p);
    const int p = mesh.addPoint({0.5, 1e-17});
    mesh.addTriangle(0, 1, p);
    mesh.addTriangle(1, 2, p);
    mesh.addTriangle(2, 3, p);
    mesh.addTriangle(3, 0, p);
    EXPECT_OK(verifyTopology(mesh, domain));
  }

  void duplicateAndMissingVertices() {
    // The right column of the grid uses copies of the middle column's vertices.
    TriMesh mesh = gridMesh(2, 1);
    const int copy = mesh.addPoint(mesh.point(1));
    mesh.triangles[2][0] = copy;
    mesh.triangles[2][1] = 2;
    mesh.triangles[2][2] = 5;
    const TopologyReport report = verifyTopology(mesh, rectangleDomain(2, 1));
    EXPECT_KIND(report, Kind::DuplicatePoint);

    TriMesh moved = gridMesh(2, 2);
    moved.points[0] = {1e-9, 0};
    const TopologyReport r2 = verifyTopology(moved, rectangleDomain(2, 2));
    EXPECT_KIND(r2, Kind::MissingDomainVertex);
    QCOMPARE(r2.issues[0].message,
             std::string("domain vertex 0 at (0, 0) is no vertex of the mesh"));

    TriMesh noCentre = gridMesh(1, 1);
    Domain withVertex = rectangleDomain(1, 1);
    withVertex.addVertex({0.5, 0.25});
    EXPECT_KIND(verifyTopology(noCentre, withVertex), Kind::MissingDomainVertex);
  }

  void corruptedMeshesAreAlwaysCaught() {
    // Random corner changes and point moves on a small grid (a move of (0.7, -0.4) leaves every
    // vertex's star): each damaged mesh must be reported, and nothing may crash.
    std::mt19937 rng(5);
    for (int round = 0; round < 300; ++round) {
      TriMesh mesh = gridMesh(4, 3);
      const TriMesh original = mesh;
      const int changes = 1 + round % 4;
      for (int c = 0; c < changes; ++c) {
        if (rng() % 2) {
          mesh.triangles[rng() % mesh.triangles.size()][rng() % 3] =
              static_cast<int>(rng() % (mesh.points.size() + 2)) - 1;
        } else {
          mesh.points[rng() % mesh.points.size()] += Vec2(0.7, -0.4);
        }
      }
      const bool damaged = mesh.triangles != original.triangles || mesh.points != original.points;
      const TopologyReport report = verifyTopology(mesh, rectangleDomain(4, 3));
      QVERIFY2(report.ok() != damaged, report.summary().c_str());
      QVERIFY(report.issues.size() <= TopologyReport::kMaxKept);
    }
  }

  void issueListIsCapped() {
    TriMesh mesh = gridMesh(40, 40);
    for (Triangle& t : mesh.triangles) std::swap(t[1], t[2]);
    const TopologyReport report = verifyTopology(mesh, rectangleDomain(40, 40));
    QVERIFY(report.totalIssues >= 3200);
    QCOMPARE(report.issues.size(), TopologyReport::kMaxKept);
  }

  void sameReportOnAnyThreadCount() {
    // A grid of several chunks with damage all over it: clockwise triangles, copies of points
    // (in an order that is not their positions'), a folded vertex, an edge of three triangles.
    TriMesh mesh = gridMesh(150, 120);
    for (int t : {40000, 17, 9001, 30000}) std::swap(mesh.triangles[t][1], mesh.triangles[t][2]);
    for (int t : {35001, 5003, 20005}) {
      const int copy = mesh.addPoint(mesh.point(mesh.triangles[t][0]));
      mesh.triangles[t][0] = copy;
    }
    mesh.points[12345] += Vec2(1.6, 0.3);
    mesh.addTriangle(mesh.triangles[22222][0], mesh.triangles[22222][1], 7000);
    const Domain domain = rectangleDomain(150, 120);
    auto reportOn = [&](int threads) {
      TopologyReport report;
      tbb::task_arena(threads).execute([&] { report = verifyTopology(mesh, domain); });
      return report;
    };
    const TopologyReport one = reportOn(1), two = reportOn(2);
    QVERIFY(one.has(Kind::NotCounterClockwise) && one.has(Kind::DuplicatePoint) &&
            one.has(Kind::OverlappingFan) && one.has(Kind::NonManifoldEdge));
    QCOMPARE(two.totalIssues, one.totalIssues);
    QCOMPARE(two.issues.size(), one.issues.size());
    for (size_t i = 0; i < one.issues.size(); ++i) {
      QCOMPARE(two.issues[i].kind, one.issues[i].kind);
      QCOMPARE(two.issues[i].message, one.issues[i].message);
      QCOMPARE(two.issues[i].triangles, one.issues[i].triangles);
    }
    // The copies are reported by position, lexicographically.
    std::vector<Vec2> duplicates;
    for (const TopologyIssue& issue : one.issues)
      if (issue.kind == Kind::DuplicatePoint) duplicates.push_back(issue.point);
    QCOMPARE(duplicates.size(), size_t{3});
    QVERIFY(std::is_sorted(duplicates.begin(), duplicates.end(), lexLess));
  }

  void largeGrid() {
    const TriMesh mesh = gridMesh(300, 300);
    QElapsedTimer timer;
    timer.start();
    const TopologyReport report = verifyTopology(mesh, rectangleDomain(300, 300));
    qInfo() << "verifyTopology," << mesh.numTriangles() << "triangles:" << timer.elapsed() << "ms";
    EXPECT_OK(report);
  }
};

QTEST_APPLESS_MAIN(TestVerifyTopology)
#include "test_verify_topology.moc"
