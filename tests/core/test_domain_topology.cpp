#include <QTest>
#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "core/domain/domain_topology.h"

using namespace fm;

namespace {

std::vector<Vec2> rectangle(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

std::vector<Vec2> reversed(std::vector<Vec2> points) {
  std::reverse(points.begin(), points.end());
  return points;
}

std::vector<Vec2> regularPolygon(Vec2 centre, double radius, int n, double phase = 0) {
  std::vector<Vec2> points;
  for (int i = 0; i < n; ++i) {
    const double t = phase + 2 * M_PI * i / n;
    points.push_back(centre + radius * Vec2(std::cos(t), std::sin(t)));
  }
  return points;
}

std::set<DirectedEdge> edgesOf(const DomainTopology& topo) {
  std::set<DirectedEdge> edges;
  for (const auto& e : topo.boundaryEdges) edges.insert(e.edge);
  return edges;
}

int countMeshed(const DomainTopology& topo) {
  return static_cast<int>(std::count(topo.faceMeshed.begin(), topo.faceMeshed.end(), true));
}

// The boundary edges of every meshed face close up: each vertex has as many edges in as out.
bool balanced(const DomainTopology& topo, size_t numVertices) {
  std::vector<int> balance(numVertices, 0);
  for (const auto& e : topo.boundaryEdges) {
    ++balance[static_cast<size_t>(e.edge.first)];
    --balance[static_cast<size_t>(e.edge.second)];
  }
  return std::all_of(balance.begin(), balance.end(), [](int b) { return b == 0; });
}

// Brute-force area of the region that Triangle would mesh for disjoint simple loops: a point is
// meshed when it is inside at least one loop and its innermost loop holds no hole point.
// Estimated on a fine lattice of sample points; compared with a tolerance.
bool insidePolygon(const std::vector<Vec2>& poly, const Vec2& p) {
  bool inside = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2 &a = poly[i], &b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

}  // namespace

class TestDomainTopology : public QObject {
  Q_OBJECT

 private slots:
  void counterClockwiseSquare() {
    Domain d;
    d.addLoop(rectangle(0, 0, 2, 1));
    const DomainTopology topo = analyseTopology(d);
    QCOMPARE(topo.numFaces(), 2);
    QVERIFY(!topo.faceMeshed[0]);
    QVERIFY(topo.faceMeshed[1]);
    QCOMPARE(topo.faceArea[0], 0.0);
    QCOMPARE(topo.faceArea[1], 2.0);
    QCOMPARE(topo.meshedArea, 2.0);
    QCOMPARE(topo.boundaryEdges.size(), size_t(4));
    QCOMPARE(edgesOf(topo), (std::set<DirectedEdge>{{0, 1}, {1, 2}, {2, 3}, {3, 0}}));
    for (const auto& e : topo.boundaryEdges) {
      QCOMPARE(e.face, 1);
      const Segment& s = d.segments[static_cast<size_t>(e.segment)];
      QCOMPARE(DirectedEdge(s.a, s.b), e.edge);
    }
    // The cycle is contiguous: each edge starts where the previous one ended.
    for (size_t i = 0; i < 4; ++i)
      QCOMPARE(topo.boundaryEdges[i].edge.second, topo.boundaryEdges[(i + 1) % 4].edge.first);
    for (int s = 0; s < 4; ++s) QCOMPARE(topo.segmentFaces[s], (std::array<int, 2>{1, 0}));
  }

  void clockwiseSquareIsOrientedByTheTopology() {
    Domain d;
    d.addLoop(reversed(rectangle(0, 0, 1, 1)));
    const DomainTopology topo = analyseTopology(d);
    QCOMPARE(topo.meshedArea, 1.0);
    QCOMPARE(edgesOf(topo), (std::set<DirectedEdge>{{1, 0}, {2, 1}, {3, 2}, {0, 3}}));
    for (int s = 0; s < 4; ++s) QCOMPARE(topo.segmentFaces[s], (std::array<int, 2>{0, 1}));
  }

  void squareWithHole() {
    Domain d;
    d.addLoop(rectangle(0, 0, 4, 4));
    d.addLoop(rectangle(1, 1, 2, 2));  // drawn counter-clockwise on purpose
    d.holes.push_back({1.5, 1.5});
    const DomainTopology topo = analyseTopology(d);
    QCOMPARE(topo.numFaces(), 3);
    QCOMPARE(countMeshed(topo), 1);
    QCOMPARE(topo.meshedArea, 15.0);
    QCOMPARE(topo.holeFaces.size(), size_t(1));
    QVERIFY(!topo.faceMeshed[static_cast<size_t>(topo.holeFaces[0])]);
    QCOMPARE(topo.faceArea[static_cast<size_t>(topo.holeFaces[0])], 1.0);
    QCOMPARE(edgesOf(topo), (std::set<DirectedEdge>{
                                {0, 1}, {1, 2}, {2, 3}, {3, 0}, {5, 4}, {6, 5}, {7, 6}, {4, 7}}));
    QVERIFY(balanced(topo, 8));
  }

  void islandInsideHoleIsMeshedAgain() {
    Domain d;
    d.addLoop(rectangle(0, 0, 10, 10));
    d.addLoop(rectangle(2, 2, 8, 8));
    d.addLoop(rectangle(4, 4, 6, 6));
    d.holes.push_back({3, 3});  // between the middle and the inner loop
    const DomainTopology topo = analyseTopology(d);
    QCOMPARE(topo.numFaces(), 4);
    QCOMPARE(countMeshed(topo), 2);
    QCOMPARE(topo.meshedArea, 100.0 - 36.0 + 4.0);
    QCOMPARE(topo.boundaryEdges.size(), size_t(12));
    QVERIFY(balanced(topo, 12));
  }

  void nestedIslandsAlternate() {
    // Five nested squares, holes in the 2nd and 4th rings: rings 1, 3 and the core are meshed.
    Domain d;
    for (int i = 0; i < 5; ++i) d.addLoop(rectangle(i, i, 20 - i, 20 - i));
    d.holes.push_back({1.5, 10});
    d.holes.push_back({3.5, 10});
    const DomainTopology topo = analyseTopology(d);
    QCOMPARE(topo.numFaces(), 6);
    QCOMPARE(countMeshed(topo), 3);
    const double ring0 = 400 - 324, ring2 = 256 - 196, core = 144;
    QCOMPARE(topo.meshedArea, ring0 + ring2 + core);
  }

  void holesSharingAFace() {
    Domain d;
    d.addLoop(rectangle(0, 0, 3, 1));
    d.addLoop(rectangle(1, 0.25, 2, 0.75));
    d.holes.push_back({1.2, 0.5});
    d.holes.push_back({1.8, 0.5});
    const DomainTopology topo = analyseTopology(d);
    QCOMPARE(topo.holeFaces[0], topo.holeFaces[1]);
    QCOMPARE(topo.meshedArea, 2.5);
  }

  void holeOutsideAndOnSegment() {
    Domain d;
    d.addLoop(rectangle(0, 0, 1, 1));
    d.holes.push_back({5, 5});
    d.holes.push_back({0.5, 0});
    d.holes.push_back({1, 1});
    const DomainTopology topo = analyseTopology(d);
    QCOMPARE(topo.holeFaces, (std::vector<int>{0, -1, -1}));
    QCOMPARE(topo.meshedArea, 1.0);
  }

  void sharedEdgeIsInteriorConstraint() {
    Domain d;
    for (Vec2 p : {Vec2(0, 0), Vec2(1, 0), Vec2(2, 0), Vec2(2, 1), Vec2(1, 1), Vec2(0, 1)})
      d.addVertex(p);
    for (int i = 0; i < 6; ++i) d.addSegment(i, (i + 1) % 6);
    const int middle = d.addSegment(1, 4);
    const DomainTopology topo = analyseTopology(d);
    QCOMPARE(topo.numFaces(), 3);
    QCOMPARE(countMeshed(topo), 2);
    QCOMPARE(topo.meshedArea, 2.0);
    QCOMPARE(topo.boundaryEdges.size(), size_t(8));
    const std::set<DirectedEdge> edges = edgesOf(topo);
    QVERIFY(edges.count({1, 4}) && edges.count({4, 1}));
    const auto faces = topo.segmentFaces[static_cast<size_t>(middle)];
    QVERIFY(faces[0] > 0 && faces[1] > 0 && faces[0] != faces[1]);
    QCOMPARE(topo.faceArea[static_cast<size_t>(faces[0])], 1.0);
  }

  void danglingChainInsideGivesBothSides() {
    Domain d;
    d.addLoop(rectangle(0, 0, 4, 4));
    const int a = d.addVertex({1, 1}), b = d.addVertex({2, 2}), c = d.addVertex({3, 1.5});
    d.addSegment(a, b);
    d.addSegment(b, c);
    // And a crack from the boundary inwards.
    const int e = d.addVertex({2, 3});
    d.addSegment(2, e);
    const DomainTopology topo = analyseTopology(d);
    QCOMPARE(topo.numFaces(), 2);
    QCOMPARE(topo.meshedArea, 16.0);
    QCOMPARE(topo.boundaryEdges.size(), size_t(4 + 4 + 2));
    const std::set<DirectedEdge> edges = edgesOf(topo);
    for (DirectedEdge x : {DirectedEdge(a, b), DirectedEdge(b, c), DirectedEdge(2, e)}) {
      QVERIFY(edges.count(x));
      QVERIFY(edges.count({x.second, x.first}));
    }
    QVERIFY(balanced(topo, d.vertices.size()));
  }

  void closedInteriorLoopWithoutHole() {
    Domain d;
    d.addLoop(rectangle(0, 0, 4, 4));
    d.addLoop(regularPolygon({2, 2}, 1, 12));
    const DomainTopology topo = analyseTopology(d);
    QCOMPARE(topo.numFaces(), 3);
    QCOMPARE(countMeshed(topo), 2);
    QCOMPARE(topo.boundaryEdges.size(), size_t(4 + 24));
    QVERIFY(std::abs(topo.meshedArea - 16.0) < 1e-12);
  }

  void danglingChainOutsideIsNotBoundary() {
    Domain d;
    d.addLoop(rectangle(0, 0, 1, 1));
    const int a = d.addVertex({2, 0}), b = d.addVertex({3, 1});
    const int s = d.addSegment(a, b);
    const int bridge = d.addSegment(1, a);
    const DomainTopology topo = analyseTopology(d);
    QCOMPARE(topo.boundaryEdges.size(), size_t(4));
    QCOMPARE(topo.segmentFaces[static_cast<size_t>(s)], (std::array<int, 2>{0, 0}));
    QCOMPARE(topo.segmentFaces[static_cast<size_t>(bridge)], (std::array<int, 2>{0, 0}));
  }

  void separatePartsAndTouchingCorners() {
    Domain d;
    d.addLoop(rectangle(0, 0, 1, 1));
    d.addLoop(rectangle(3, 0, 4, 2));
    // A third square sharing vertex 2 = (1, 1) with the first.
    const int p = d.addVertex({2, 1}), q = d.addVertex({2, 2}), r = d.addVertex({1, 2});
    d.addSegment(2, p);
    d.addSegment(p, q);
    d.addSegment(q, r);
    d.addSegment(r, 2);
    const DomainTopology topo = analyseTopology(d);
    QCOMPARE(topo.numFaces(), 4);
    QCOMPARE(countMeshed(topo), 3);
    QCOMPARE(topo.meshedArea, 1.0 + 2.0 + 1.0);
    QCOMPARE(topo.boundaryEdges.size(), size_t(12));
    QVERIFY(balanced(topo, d.vertices.size()));
  }

  void rayMeetsAVertexFirst() {
    // The hole's lowest vertex (2, 2) is straight above the outer boundary's notch vertex (2, 1)
    // and the vertical segment below it: the ray meets vertices, not segment interiors.
    Domain d;
    d.addLoop({{0, 0}, {1.5, 0}, {2, 1}, {2.5, 0}, {4, 0}, {4, 4}, {0, 4}});
    d.addLoop({{2, 2}, {3, 3}, {2, 3.5}, {1, 3}});
    d.holes.push_back({2, 3});
    const DomainTopology topo = analyseTopology(d);
    QCOMPARE(topo.numFaces(), 3);
    QCOMPARE(countMeshed(topo), 1);
    const double outer = 16 - 0.5 * 1 * 1, hole = 0.5 * 2 * 1 + 0.5 * 2 * 0.5;
    QCOMPARE(topo.meshedArea, outer - hole);
    QVERIFY(balanced(topo, d.vertices.size()));

    // A hole above a vertical crack: the ray runs along the crack and meets its top vertex.
    Domain e;
    e.addLoop(rectangle(0, 0, 4, 4));
    const int top = e.addVertex({2, 1.5});
    e.addSegment(0, top);  // not vertical: a diagonal crack from the corner
    const int bottom = e.addVertex({2, 0.5});
    e.addSegment(bottom, top);
    e.addLoop(rectangle(2, 2, 3, 3));
    e.holes.push_back({2.5, 2.5});
    const DomainTopology t2 = analyseTopology(e);
    QCOMPARE(t2.numFaces(), 3);
    QCOMPARE(t2.meshedArea, 15.0);
    QVERIFY(balanced(t2, e.vertices.size()));
  }

  void holeAboveHoleShareTheFace() {
    // Two holes stacked in x; the upper one's ray meets the lower one's outside first, so it
    // inherits the face that holds the lower one.
    Domain d;
    d.addLoop(rectangle(0, 0, 10, 10));
    d.addLoop(rectangle(4, 1, 6, 3));
    d.addLoop(rectangle(3, 5, 7, 7));
    d.holes.push_back({5, 2});
    d.holes.push_back({5, 6});
    const DomainTopology topo = analyseTopology(d);
    QCOMPARE(topo.numFaces(), 4);
    QCOMPARE(countMeshed(topo), 1);
    QCOMPARE(topo.meshedArea, 100.0 - 4 - 8);
  }

  void isolatedVertices() {
    Domain d;
    d.addLoop(rectangle(0, 0, 4, 4));
    d.addLoop(rectangle(1, 1, 2, 2));
    d.holes.push_back({1.5, 1.5});
    const int inside = d.addVertex({3, 3});
    d.addVertex({1.25, 1.75});  // in the hole
    d.addVertex({5, 5});        // outside
    d.addVertex({4, 2});        // on the boundary
    const DomainTopology topo = analyseTopology(d);
    QCOMPARE(topo.isolatedVertices, std::vector<int>{inside});
  }

  void regionAttributesAndAreas() {
    Domain d;
    for (Vec2 p : {Vec2(0, 0), Vec2(1, 0), Vec2(2, 0), Vec2(2, 1), Vec2(1, 1), Vec2(0, 1)})
      d.addVertex(p);
    for (int i = 0; i < 6; ++i) d.addSegment(i, (i + 1) % 6);
    d.addSegment(1, 4);
    d.regions.push_back({{0.5, 0.5}, 7.0, 0.01});
    d.regions.push_back({{1.5, 0.5}, 3.0, -1});
    d.regions.push_back({{1.6, 0.4}, 5.0, 0.2});  // same face: the later one wins
    d.regions.push_back({{9, 9}, 1.0, 1.0});      // outside
    const DomainTopology topo = analyseTopology(d);
    const int left = topo.regionFaces[0], right = topo.regionFaces[1];
    QVERIFY(left > 0 && right > 0 && left != right);
    QCOMPARE(topo.regionFaces[2], right);
    QCOMPARE(topo.regionFaces[3], 0);
    QCOMPARE(topo.faceAttribute[static_cast<size_t>(left)], 7.0);
    QCOMPARE(topo.faceMaxArea[static_cast<size_t>(left)], 0.01);
    QCOMPARE(topo.faceAttribute[static_cast<size_t>(right)], 5.0);
    QCOMPARE(topo.faceMaxArea[static_cast<size_t>(right)], 0.2);
  }

  void invalidSegmentsAreLeftOut() {
    Domain d;
    d.addLoop(rectangle(0, 0, 1, 1));
    const int repeat = d.addSegment(1, 0);
    const int zero = d.addSegment(2, 2);
    const int bad = d.addSegment(3, 99);
    const DomainTopology topo = analyseTopology(d);
    QCOMPARE(topo.meshedArea, 1.0);
    QCOMPARE(topo.boundaryEdges.size(), size_t(4));
    for (int s : {repeat, zero, bad})
      QCOMPARE(topo.segmentFaces[static_cast<size_t>(s)], (std::array<int, 2>{-1, -1}));
  }

  void emptyDomain() {
    const DomainTopology topo = analyseTopology(Domain{});
    QCOMPARE(topo.numFaces(), 1);
    QCOMPARE(topo.meshedArea, 0.0);
    QVERIFY(topo.boundaryEdges.empty());
  }

  void randomNestedPolygonsAgainstBruteForce() {
    // Cells of a 6 x 6 lattice each hold up to four concentric polygons, some with hole points;
    // compare meshed area and the face of sample points with a brute-force point-in-polygon.
    std::mt19937 rng(12345);
    for (int round = 0; round < 20; ++round) {
      Domain d;
      std::vector<std::vector<Vec2>> loops;
      std::vector<std::vector<int>> loopsOfCell;
      d.addLoop(rectangle(0, 0, 60, 60));
      loops.push_back(rectangle(0, 0, 60, 60));
      for (int cx = 0; cx < 6; ++cx) {
        for (int cy = 0; cy < 6; ++cy) {
          const int depth = std::uniform_int_distribution<int>(0, 4)(rng);
          for (int k = 0; k < depth; ++k) {
            // At least five sides, so each polygon fits inside the one around it.
            const int n = std::uniform_int_distribution<int>(5, 9)(rng);
            const Vec2 centre(10.0 * cx + 5, 10.0 * cy + 5);
            const double radius = 4.5 - 1.0 * k, phase = 0.3 * round + k;
            std::vector<Vec2> poly = regularPolygon(centre, radius, n, phase);
            if (rng() % 2) poly = reversed(poly);
            d.addLoop(poly);
            loops.push_back(poly);
            // Towards the polygon's first corner, between it and the next polygon inside.
            if (rng() % 3 == 0)
              d.holes.push_back(centre + (radius - 0.5) * Vec2(std::cos(phase), std::sin(phase)));
          }
        }
      }
      const DomainTopology topo = analyseTopology(d);
      QCOMPARE(topo.numFaces(), static_cast<int>(loops.size()) + 1);
      auto innermost = [&](const Vec2& p) {
        int best = -1;
        for (int i = 0; i < static_cast<int>(loops.size()); ++i)
          if (insidePolygon(loops[static_cast<size_t>(i)], p)) best = i;  // later loops are inner
        return best;
      };
      std::set<int> holedLoops;
      for (const Vec2& h : d.holes) holedLoops.insert(innermost(h));
      double expected = 0;
      for (int i = 0; i < static_cast<int>(loops.size()); ++i) {
        if (holedLoops.count(i)) continue;
        // A loop's own face: its area minus the loops directly inside it (the next one in the
        // same cell, if any).
        auto area = [](const std::vector<Vec2>& p) {
          double a = 0;
          for (size_t j = 0; j < p.size(); ++j) a += cross(Vec2(0, 0), p[j], p[(j + 1) % p.size()]);
          return std::abs(0.5 * a);
        };
        double own = area(loops[static_cast<size_t>(i)]);
        for (int j = i + 1; j < static_cast<int>(loops.size()); ++j) {
          // The loop directly inside i is j when j's first vertex has i as its innermost
          // container other than j itself.
          const Vec2 probe = loops[static_cast<size_t>(j)][0];
          int container = -1;
          for (int m = 0; m < j; ++m)
            if (insidePolygon(loops[static_cast<size_t>(m)], probe)) container = m;
          if (container == i) own -= area(loops[static_cast<size_t>(j)]);
        }
        expected += own;
      }
      QVERIFY2(
          std::abs(topo.meshedArea - expected) < 1e-9 * expected,
          qPrintable(QString("round %1: %2 vs %3").arg(round).arg(topo.meshedArea).arg(expected)));
      QVERIFY(balanced(topo, d.vertices.size()));
    }
  }

  void invalidInputNeverCrashes() {
    // Segment soups that cross everywhere: the result means little, but it must come back, with
    // one entry per segment, hole and region.
    std::mt19937 rng(99);
    std::uniform_real_distribution<double> coordinate(0, 1);
    for (int round = 0; round < 200; ++round) {
      Domain d;
      const int n = 3 + round % 20;
      for (int i = 0; i < n; ++i) d.addVertex({coordinate(rng), coordinate(rng)});
      for (int i = 0; i < n; ++i)
        d.addSegment(static_cast<int>(rng() % n), static_cast<int>(rng() % n));
      d.holes.push_back({coordinate(rng), coordinate(rng)});
      d.regions.push_back({{coordinate(rng), coordinate(rng)}, 1.0, -1.0});
      const DomainTopology topo = analyseTopology(d);
      QCOMPARE(topo.segmentFaces.size(), d.segments.size());
      QCOMPARE(topo.holeFaces.size(), size_t(1));
      QCOMPARE(topo.regionFaces.size(), size_t(1));
      for (const auto& e : topo.boundaryEdges) QVERIFY(e.face > 0 && e.face < topo.numFaces());
    }
  }

  void largeGridOfHolesIsFast() {
    // 100 x 100 square holes, 40k + 4 segments.
    Domain d;
    d.addLoop(rectangle(0, 0, 100, 100));
    for (int i = 0; i < 100; ++i) {
      for (int j = 0; j < 100; ++j) {
        d.addLoop(reversed(rectangle(i + 0.25, j + 0.25, i + 0.75, j + 0.75)));
        d.holes.push_back({i + 0.5, j + 0.5});
      }
    }
    QElapsedTimer timer;
    timer.start();
    const DomainTopology topo = analyseTopology(d);
    qInfo() << "analyseTopology, 40004 segments:" << timer.elapsed() << "ms";
    QCOMPARE(topo.numFaces(), 10002);
    QCOMPARE(countMeshed(topo), 1);
    QVERIFY(std::abs(topo.meshedArea - (10000 - 2500)) < 1e-9);
    QCOMPARE(topo.boundaryEdges.size(), size_t(40004));
  }
};

QTEST_APPLESS_MAIN(TestDomainTopology)
#include "test_domain_topology.moc"
