// The advancing front restricted to a box (the walls divide and conquer builds on): triangles
// stay strictly inside, what cannot advance is exposed, obstacles are never crossed, and a second
// run from the exposed edges completes a conforming mesh.
#include <QTest>
#include <cmath>
#include <map>
#include <numbers>

#include "core/domain/domain_topology.h"
#include "core/front/advancing_front.h"
#include "core/front/bucket_grid.h"
#include "core/geometry/predicates.h"
#include "core/mesh/verify_topology.h"
#include "core/quality/triangle_quality.h"
#include "support/test_domains.h"

using namespace fm;
using fm::test::squareMinusCircle;

namespace {

bool strictlyInside(const BBox& box, const Vec2& p) {
  return p.x() > box.min.x() && p.x() < box.max.x() && p.y() > box.min.y() && p.y() < box.max.y();
}

// Directed edges as a chain: a->b counts +1, b->a counts -1; zero entries dropped.
using Chain = std::map<DirectedEdge, int>;
void add(Chain& chain, int a, int b, int sign) {
  if (a > b) {
    std::swap(a, b);
    sign = -sign;
  }
  if ((chain[{a, b}] += sign) == 0) chain.erase({a, b});
}

// The front after meshing the triangles: the starting front minus their boundaries.
Chain frontAfter(const std::vector<DirectedEdge>& start, const TriMesh& mesh) {
  Chain chain;
  for (const auto& [a, b] : start) add(chain, a, b, 1);
  for (const Triangle& t : mesh.triangles)
    for (int i = 0; i < 3; ++i) add(chain, t[i], t[(i + 1) % 3], -1);
  return chain;
}

Chain asChain(const std::vector<DirectedEdge>& edges) {
  Chain chain;
  for (const auto& [a, b] : edges) add(chain, a, b, 1);
  return chain;
}

struct Start {
  std::vector<Vec2> points;
  std::vector<AdvancingFront::SeedEdge> seeds;
  std::vector<DirectedEdge> edges;
};

Start domainFront(const Domain& domain, int tag = 0) {
  Start s;
  for (const DomainVertex& v : domain.vertices) s.points.push_back(v.position);
  for (const auto& be : analyseTopology(domain).boundaryEdges) {
    s.seeds.push_back({be.edge, tag});
    s.edges.push_back(be.edge);
  }
  return s;
}

// Runs the unwalled mesher from the exposed edges of `first` and returns both meshes as one.
TriMesh complete(const TriMesh& first, const std::vector<DirectedEdge>& exposed, double h,
                 const std::vector<Segment>& segments, bool* ok) {
  std::vector<AdvancingFront::SeedEdge> seeds;
  for (const DirectedEdge& e : exposed) seeds.push_back({e, 2});
  AdvancingFront rest(first.points, seeds, {}, {}, std::make_shared<UniformSizeField>(h));
  *ok = runToEnd(rest).ok();
  TriMesh all = rest.takeMesh();
  all.triangles.insert(all.triangles.begin(), first.triangles.begin(), first.triangles.end());
  all.tags.insert(all.tags.begin(), first.tags.begin(), first.tags.end());
  all.segments = segments;
  all.buildAdjacency();
  return all;
}

}  // namespace

class TestFrontWalls : public QObject {
  Q_OBJECT

 private slots:
  void aWallAroundEverythingChangesNothing() {
    const Domain domain = squareMinusCircle(0.05);
    const double h = 0.05;
    Start s = domainFront(domain);
    AdvancingFront free(s.points, s.seeds, {}, {}, std::make_shared<UniformSizeField>(h));
    QVERIFY(runToEnd(free).ok());
    QCOMPARE(free.fallbackSteps(), 0);  // a walled run has no fallback, so compare without one
    AdvancingFront walled(s.points, s.seeds, {}, {}, std::make_shared<UniformSizeField>(h), {},
                          nullptr, AdvancingFront::Wall{domain.bounds().inflated(0.1), {}, {}});
    QVERIFY(runToEnd(walled).ok());
    QVERIFY(walled.exposedEdges().empty());
    QCOMPARE(walled.mesh().triangles, free.mesh().triangles);
    QCOMPARE(walled.mesh().points, free.mesh().points);
  }

  void trianglesStayInsideAndTheRestIsExposed() {
    const Domain domain = squareMinusCircle(0.04);
    const double h = 0.04;
    const Start s = domainFront(domain, 7);
    const BBox wall{Vec2(-1, -1), Vec2(0.43, 2)};
    // Only the edges inside the wall, so the front is open: a walled run accepts that.
    std::vector<AdvancingFront::SeedEdge> inside;
    std::vector<DirectedEdge> insideEdges;
    for (const auto& seed : s.seeds)
      if (strictlyInside(wall, s.points[static_cast<size_t>(seed.edge.first)]) &&
          strictlyInside(wall, s.points[static_cast<size_t>(seed.edge.second)])) {
        inside.push_back(seed);
        insideEdges.push_back(seed.edge);
      }
    // The square's bottom and top sides and two edges of the circle cross the wall: obstacles.
    std::vector<DirectedEdge> obstacles;
    for (const auto& seed : s.seeds) {
      const bool a = strictlyInside(wall, s.points[static_cast<size_t>(seed.edge.first)]);
      const bool b = strictlyInside(wall, s.points[static_cast<size_t>(seed.edge.second)]);
      if (a != b) obstacles.push_back(seed.edge);
    }
    QCOMPARE(obstacles.size(), size_t(4));
    AdvancingFront af(s.points, inside, {}, {}, std::make_shared<UniformSizeField>(h), {}, nullptr,
                      AdvancingFront::Wall{wall, {}, obstacles});
    QVERIFY(runToEnd(af).ok());
    const TriMesh& mesh = af.mesh();
    QVERIFY(mesh.numTriangles() > 50);
    for (int i = 0; i < mesh.numTriangles(); ++i) {
      const Triangle& t = mesh.triangle(i);
      for (int v : t) QVERIFY(strictlyInside(wall, mesh.point(v)));
      QVERIFY(orient2d(mesh.point(t[0]), mesh.point(t[1]), mesh.point(t[2])) > 0);
      QCOMPARE(mesh.tags[static_cast<size_t>(i)], 7);
    }
    // The exposed edges are exactly what is left of the starting front.
    const std::vector<DirectedEdge> exposed = af.exposedEdges();
    QVERIFY(!exposed.empty());
    QCOMPARE(asChain(exposed), frontAfter(insideEdges, mesh));
    // The neighbour table is kept step by step, as in an unwalled run.
    TriMesh rebuilt = mesh;
    rebuilt.buildAdjacency();
    QCOMPARE(mesh.neighbours, rebuilt.neighbours);

    // Exposed edges plus the edges never given to it: an unwalled run closes the mesh.
    std::vector<DirectedEdge> rest = exposed;
    for (const auto& seed : s.seeds)
      if (std::find(insideEdges.begin(), insideEdges.end(), seed.edge) == insideEdges.end())
        rest.push_back(seed.edge);
    bool ok = false;
    const TriMesh all = complete(mesh, rest, h, domain.segments, &ok);
    QVERIFY(ok);
    const TopologyReport report = verifyTopology(all, domain);
    QVERIFY2(report.ok(), report.summary().c_str());
  }

  void aQualityFloorExposesInsteadOfPoorTriangles() {
    // The left part of the square minus a circle, with an empty zone beside the wall: the apexes
    // left near it are often poor. With a floor they are exposed, and an unwalled run closes.
    const Domain domain = squareMinusCircle(0.04);
    const double h = 0.04;
    const Start s = domainFront(domain);
    const BBox wall{Vec2(-1, -1), Vec2(0.43, 2)};
    std::vector<AdvancingFront::SeedEdge> inside;
    std::vector<DirectedEdge> insideEdges, obstacles;
    for (const auto& seed : s.seeds) {
      const bool a = strictlyInside(wall, s.points[static_cast<size_t>(seed.edge.first)]);
      const bool b = strictlyInside(wall, s.points[static_cast<size_t>(seed.edge.second)]);
      if (a && b) {
        inside.push_back(seed);
        insideEdges.push_back(seed.edge);
      } else if (a != b) {
        obstacles.push_back(seed.edge);
      }
    }
    auto run = [&](double floor, std::vector<DirectedEdge>* exposed, TriMesh* mesh) {
      AdvancingFront af(s.points, inside, {}, {}, std::make_shared<UniformSizeField>(h), {},
                        nullptr, AdvancingFront::Wall{wall, {0, 1.5, 0, 0}, obstacles, floor});
      QVERIFY(runToEnd(af).ok());
      *exposed = af.exposedEdges();
      *mesh = af.takeMesh();
    };
    std::vector<DirectedEdge> exposedWithout, exposedWith;
    TriMesh without, with;
    run(0.0, &exposedWithout, &without);
    run(0.9, &exposedWith, &with);
    double worstWithout = 1, worstWith = 1;
    for (const Triangle& t : without.triangles)
      worstWithout = std::min(
          worstWithout, radiusRatio(without.point(t[0]), without.point(t[1]), without.point(t[2])));
    for (const Triangle& t : with.triangles)
      worstWith =
          std::min(worstWith, radiusRatio(with.point(t[0]), with.point(t[1]), with.point(t[2])));
    QVERIFY2(worstWithout < 0.9, qPrintable(QString::number(worstWithout)));
    QVERIFY2(worstWith >= 0.9, qPrintable(QString::number(worstWith)));
    QVERIFY(exposedWith.size() > exposedWithout.size());
    QCOMPARE(asChain(exposedWith), frontAfter(insideEdges, with));

    std::vector<DirectedEdge> rest = exposedWith;
    for (const auto& seed : s.seeds)
      if (std::find(insideEdges.begin(), insideEdges.end(), seed.edge) == insideEdges.end())
        rest.push_back(seed.edge);
    bool ok = false;
    const TriMesh all = complete(with, rest, h, domain.segments, &ok);
    QVERIFY(ok);
    const TopologyReport report = verifyTopology(all, domain);
    QVERIFY2(report.ok(), report.summary().c_str());
  }

  void obstaclesAreNeverCrossed() {
    // A square with an interior constraint running through the wall's box and out of it: the
    // walled run knows only the constraint, as an obstacle pair, and the left part of the square.
    Domain domain;
    const double h = 0.05;
    std::vector<Vec2> outer;
    for (int i = 0; i < 20; ++i) outer.push_back(Vec2(i * h, 0));
    for (int i = 0; i < 20; ++i) outer.push_back(Vec2(1, i * h));
    for (int i = 0; i < 20; ++i) outer.push_back(Vec2(1 - i * h, 1));
    for (int i = 0; i < 20; ++i) outer.push_back(Vec2(0, 1 - i * h));
    domain.addLoop(outer, 1);
    const int p = domain.addVertex(Vec2(0.2, 0.15));
    const int q = domain.addVertex(Vec2(0.8, 0.85));  // one long segment, through the box
    domain.addSegment(p, q, 3);
    const Start s = domainFront(domain);
    const BBox wall{Vec2(-1, -1), Vec2(0.53, 2)};
    std::vector<AdvancingFront::SeedEdge> inside;
    std::vector<DirectedEdge> insideEdges, obstacles, others;
    for (const auto& seed : s.seeds) {
      const bool a = strictlyInside(wall, s.points[static_cast<size_t>(seed.edge.first)]);
      const bool b = strictlyInside(wall, s.points[static_cast<size_t>(seed.edge.second)]);
      if (a && b) {
        inside.push_back(seed);
        insideEdges.push_back(seed.edge);
      } else {
        others.push_back(seed.edge);
        if (a || b) obstacles.push_back(seed.edge);
      }
    }
    QCOMPARE(obstacles.size(), size_t(4));  // bottom, top, and both sides of the constraint
    AdvancingFront af(s.points, inside, {}, {}, std::make_shared<UniformSizeField>(h), {}, nullptr,
                      AdvancingFront::Wall{wall, {}, obstacles});
    QVERIFY(runToEnd(af).ok());
    const TriMesh& mesh = af.mesh();
    QVERIFY(mesh.numTriangles() > 50);
    for (const Triangle& t : mesh.triangles)
      for (int i = 0; i < 3; ++i)
        QVERIFY(!segmentsCrossProperly(mesh.point(t[i]), mesh.point(t[(i + 1) % 3]),
                                       domain.point(p), domain.point(q)));
    std::vector<DirectedEdge> rest = af.exposedEdges();
    for (const DirectedEdge& e : obstacles)  // obstacles are not exposed: they are not its own
      QVERIFY(std::find(rest.begin(), rest.end(), e) == rest.end());
    rest.insert(rest.end(), others.begin(), others.end());
    bool ok = false;
    const TriMesh all = complete(mesh, rest, h, domain.segments, &ok);
    QVERIFY(ok);
    const TopologyReport report = verifyTopology(all, domain);
    QVERIFY2(report.ok(), report.summary().c_str());
  }

  void candidatesOutsideTheWallAreRejected() {
    // The unit square with a wall at x = 0.9: only its left side 3->0 is inside; the bottom and
    // top pass through the box. Opt of 3->0 is inside, the nodes 1 and 2 in its ball are not.
    const std::vector<Vec2> points = {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)};
    AdvancingFront af(points, {{{3, 0}, 0}}, {}, {}, std::make_shared<UniformSizeField>(1.0), {},
                      nullptr,
                      AdvancingFront::Wall{BBox{Vec2(-1, -1), Vec2(0.9, 2)}, {}, {{0, 1}, {2, 3}}});
    af.setRecording(true);
    const StepEvent event = af.step();
    const FrontStep* step = std::get_if<FrontStep>(&event);
    QVERIFY(step);
    QVERIFY(step->newVertex);
    int outside = 0;
    for (const Candidate& c : step->candidates)
      if (c.verdict == Verdict::OutsideWall) {
        QVERIFY(c.vertex == 1 || c.vertex == 2);
        ++outside;
      }
    QCOMPARE(outside, 2);
    QCOMPARE(std::string(verdictName(Verdict::OutsideWall)), std::string("outside_wall"));
    QVERIFY(runToEnd(af).ok());
    for (const Triangle& t : af.mesh().triangles)
      for (int v : t) QVERIFY(af.mesh().point(v).x() < 0.9);
  }

  void emptyZonesKeepTrianglesOffTheWall() {
    // The unit square's left part, with an empty zone of two local sizes beside its wall x = 0.5.
    Domain domain;
    const double h = 0.05;
    std::vector<Vec2> outer;
    for (int i = 0; i < 20; ++i) outer.push_back(Vec2(i * h, 0));
    for (int i = 0; i < 20; ++i) outer.push_back(Vec2(1, i * h));
    for (int i = 0; i < 20; ++i) outer.push_back(Vec2(1 - i * h, 1));
    for (int i = 0; i < 20; ++i) outer.push_back(Vec2(0, 1 - i * h));
    domain.addLoop(outer, 1);
    const Start s = domainFront(domain);
    const BBox box{Vec2(-1, -1), Vec2(0.5, 2)};
    std::vector<AdvancingFront::SeedEdge> inside;
    std::vector<DirectedEdge> obstacles;
    for (const auto& seed : s.seeds) {
      const bool a = strictlyInside(box, s.points[static_cast<size_t>(seed.edge.first)]);
      const bool b = strictlyInside(box, s.points[static_cast<size_t>(seed.edge.second)]);
      if (a && b) inside.push_back(seed);
      if (a != b) obstacles.push_back(seed.edge);
    }
    double closest[2] = {0, 0};  // the largest x reached without and with the zone
    for (int zoned = 0; zoned < 2; ++zoned) {
      AdvancingFront af(s.points, inside, {}, {}, std::make_shared<UniformSizeField>(h), {},
                        nullptr,
                        AdvancingFront::Wall{box, {0, zoned ? 2.0 : 0.0, 0, 0}, obstacles});
      QVERIFY(runToEnd(af).ok());
      for (const Triangle& t : af.mesh().triangles)
        for (int v : t) closest[zoned] = std::max(closest[zoned], af.mesh().point(v).x());
    }
    // The local size is at least minApexRatio times the shortest edge (h here).
    QVERIFY(closest[1] < 0.5 - 2 * FrontOptions{}.minApexRatio * h);
    QVERIFY(closest[1] > 0.5 - 4 * h);  // but the front comes up to the zone
    QVERIFY(closest[0] > closest[1]);
  }

  void freeVerticesOutsideTheWallStayFree() {
    const std::vector<Vec2> points = {Vec2(0, 0), Vec2(1, 0),      Vec2(1, 1),
                                      Vec2(0, 1), Vec2(0.25, 0.5), Vec2(0.8, 0.5)};
    std::vector<AdvancingFront::SeedEdge> seeds;
    for (int i = 0; i < 4; ++i) seeds.push_back({{i, (i + 1) % 4}, 0});
    // Only the left half: vertex 4 is inside and gets embedded, vertex 5 is left free.
    AdvancingFront af(points, seeds, {4, 5}, {}, std::make_shared<UniformSizeField>(0.1), {},
                      nullptr, AdvancingFront::Wall{BBox{Vec2(-1, -1), Vec2(0.5, 2)}, {}, {}});
    QVERIFY(runToEnd(af).ok());
    QCOMPARE(af.freeVertices(), std::vector<int>{5});
    bool used = false;
    for (const Triangle& t : af.mesh().triangles) used = used || std::count(t.begin(), t.end(), 4);
    QVERIFY(used);
  }

  void badObstaclesAreErrorEvents() {
    const std::vector<Vec2> points = {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)};
    std::vector<AdvancingFront::SeedEdge> seeds;
    for (int i = 0; i < 4; ++i) seeds.push_back({{i, (i + 1) % 4}, 0});
    const BBox wall{Vec2(-1, -1), Vec2(2, 2)};
    AdvancingFront inside(points, seeds, {}, {}, std::make_shared<UniformSizeField>(0.1), {},
                          nullptr, AdvancingFront::Wall{wall, {}, {{0, 2}}});
    StepEvent event = inside.step();
    QVERIFY(std::holds_alternative<OperationError>(event));
    QCOMPARE(std::get<OperationError>(event).kind, OperationError::Kind::InvalidFront);
    QCOMPARE(std::get<OperationError>(event).vertices, (std::vector<int>{0, 2}));
    QVERIFY(inside.done());
    AdvancingFront invalid(points, seeds, {}, {}, std::make_shared<UniformSizeField>(0.1), {},
                           nullptr, AdvancingFront::Wall{wall, {}, {{0, 9}}});
    event = invalid.step();
    QVERIFY(std::holds_alternative<OperationError>(event));
    QCOMPARE(std::get<OperationError>(event).kind, OperationError::Kind::InvalidFront);
    QCOMPARE(std::get<OperationError>(event).vertices, (std::vector<int>{0, 9}));
  }

  void anEmptyWallExposesEverything() {
    const Domain domain = squareMinusCircle(0.1);
    const Start s = domainFront(domain);
    AdvancingFront af(s.points, s.seeds, {}, {}, std::make_shared<UniformSizeField>(0.1), {},
                      nullptr, AdvancingFront::Wall{BBox{Vec2(0.5, 0.5), Vec2(0.5, 0.5)}, {}, {}});
    QVERIFY(runToEnd(af).ok());
    QCOMPARE(af.mesh().numTriangles(), 0);
    QCOMPARE(asChain(af.exposedEdges()), asChain(s.edges));
    QCOMPARE(af.progress(), 1.0);
  }

  void aSeedTriangleFillsItsBox() {
    // One small triangle's outward front in a box that holds about 4600 triangles: the run's
    // step bound must count the whole box, not the few points it starts from.
    const double h = 0.02;
    const double r = h / std::sqrt(3.0);
    std::vector<Vec2> points;
    for (int i = 0; i < 3; ++i) {
      const double angle = std::numbers::pi / 2 + 2 * std::numbers::pi * i / 3;
      points.push_back(Vec2(0.5, 0.5) + r * Vec2(std::cos(angle), std::sin(angle)));
    }
    const std::vector<AdvancingFront::SeedEdge> seeds{{{0, 2}, 1}, {{2, 1}, 1}, {{1, 0}, 1}};
    const BBox box{Vec2(0, 0), Vec2(1, 1)};
    AdvancingFront af(points, seeds, {}, {}, std::make_shared<UniformSizeField>(h), {},
                      std::make_unique<BucketGrid>(box, UniformSizeField(h)),
                      AdvancingFront::Wall{box, {}, {}});
    const RunOutcome outcome = runToEnd(af);
    QVERIFY2(outcome.ok(), outcome.error ? outcome.error->message.c_str() : "cancelled");
    QVERIFY2(af.mesh().numTriangles() > 4000,
             qPrintable(QString::number(af.mesh().numTriangles())));
    for (const Triangle& t : af.mesh().triangles)
      for (int v : t) QVERIFY(strictlyInside(box, af.mesh().point(v)));
  }
};

QTEST_APPLESS_MAIN(TestFrontWalls)
#include "test_front_walls.moc"
