#include <QTest>
#include <algorithm>

#include "core/domain/domain_topology.h"
#include "core/domain/loops.h"
#include "core/domain/validate.h"

using namespace fm;

namespace {

std::vector<Vec2> rectangle(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

std::vector<Vec2> reversed(std::vector<Vec2> points) {
  std::reverse(points.begin(), points.end());
  return points;
}

}  // namespace

class TestLoops : public QObject {
  Q_OBJECT

 private slots:
  void closedLoopsAndOpenChains() {
    Domain d;
    d.addLoop(rectangle(0, 0, 4, 4));                            // segments 0-3
    const int a = d.addVertex({1, 1}), b = d.addVertex({2, 2});  // 4, 5
    const int c = d.addVertex({3, 1});                           // 6
    d.addSegment(b, c);                                          // 4
    d.addSegment(a, b);                                          // 5: listed after its neighbour
    const std::vector<SegmentChain> chains = extractChains(d);
    QCOMPARE(chains.size(), size_t(2));
    QVERIFY(chains[0].closed);
    QCOMPARE(chains[0].vertices, (std::vector<int>{0, 1, 2, 3}));
    QCOMPARE(chains[0].segments, (std::vector<int>{0, 1, 2, 3}));
    QVERIFY(!chains[1].closed);
    // Found from segment 4, walked from the loose end behind it.
    QCOMPARE(chains[1].vertices, (std::vector<int>{a, b, c}));
    QCOMPARE(chains[1].segments, (std::vector<int>{5, 4}));
    QCOMPARE(signedArea(d, chains[0]), 16.0);
    QCOMPARE(signedArea(d, chains[1]), 0.0);
  }

  void branchVerticesSplitChains() {
    // Two squares sharing the edge 1-4: three chains between the branch vertices 1 and 4.
    Domain d;
    for (Vec2 p : {Vec2(0, 0), Vec2(1, 0), Vec2(2, 0), Vec2(2, 1), Vec2(1, 1), Vec2(0, 1)})
      d.addVertex(p);
    for (int i = 0; i < 6; ++i) d.addSegment(i, (i + 1) % 6);
    d.addSegment(1, 4);
    const std::vector<SegmentChain> chains = extractChains(d);
    QCOMPARE(chains.size(), size_t(3));
    size_t segments = 0;
    for (const SegmentChain& c : chains) {
      QVERIFY(!c.closed);
      QVERIFY(c.vertices.front() == 1 || c.vertices.front() == 4);
      QVERIFY(c.vertices.back() == 1 || c.vertices.back() == 4);
      segments += c.segments.size();
    }
    QCOMPARE(segments, d.segments.size());

    // A loop hanging from a branch vertex is closed and starts there.
    Domain e;
    e.addLoop(rectangle(0, 0, 1, 1));
    const int p = e.addVertex({2, 0}), q = e.addVertex({2, 1});
    e.addSegment(1, p);
    e.addSegment(p, q);
    e.addSegment(q, 2);
    const int tail = e.addVertex({3, 3});
    e.addSegment(2, tail);
    const std::vector<SegmentChain> hanging = extractChains(e);
    int closedCount = 0;
    for (const SegmentChain& c : hanging) closedCount += c.closed;
    QCOMPARE(hanging.size(), size_t(4));  // 1-0-3-2, 1-p-q-2, 1-2, 2-tail
    QCOMPARE(closedCount, 0);
  }

  void figureEightIsTwoClosedLoops() {
    Domain d;
    for (Vec2 p : {Vec2(0, 0), Vec2(1, 1), Vec2(0, 2), Vec2(-1, 1), Vec2(2, 0), Vec2(2, 2)})
      d.addVertex(p);
    d.addSegment(0, 1);
    d.addSegment(1, 2);
    d.addSegment(2, 3);
    d.addSegment(3, 0);
    d.addSegment(1, 4);
    d.addSegment(4, 5);
    d.addSegment(5, 1);
    const std::vector<SegmentChain> chains = extractChains(d);
    QCOMPARE(chains.size(), size_t(2));
    for (const SegmentChain& c : chains) {
      QVERIFY(c.closed);
      QCOMPARE(c.vertices.front(), 1);  // the shared vertex
    }
    QCOMPARE(chains[0].segments.size() + chains[1].segments.size(), size_t(7));
  }

  void orientBoundaryMakesOuterCcwAndHolesCw() {
    Domain d;
    d.addLoop(reversed(rectangle(0, 0, 10, 10)));  // clockwise outer
    d.addLoop(rectangle(1, 1, 3, 3));              // counter-clockwise hole
    d.addLoop(reversed(rectangle(5, 5, 8, 8)));    // clockwise hole: already right
    d.addLoop(reversed(rectangle(6, 6, 7, 7)));    // island in that hole, clockwise
    d.holes.push_back({2, 2});
    d.holes.push_back({5.5, 5.5});
    const int crack = d.addSegment(d.addVertex({4, 1}), d.addVertex({4, 4}));  // interior
    const Segment crackBefore = d.segments[static_cast<size_t>(crack)];
    const int reversedCount = orientBoundary(d);
    QCOMPARE(reversedCount, 4 + 4 + 4);
    const std::vector<SegmentChain> chains = extractChains(d);
    QCOMPARE(signedArea(d, chains[0]) > 0, true);
    QCOMPARE(signedArea(d, chains[1]) < 0, true);
    QCOMPARE(signedArea(d, chains[2]) < 0, true);
    QCOMPARE(signedArea(d, chains[3]) > 0, true);
    // Each chain walks its segments a -> b in order once oriented.
    for (int c = 0; c < 4; ++c)
      for (size_t i = 0; i < 4; ++i)
        QCOMPARE(d.segments[static_cast<size_t>(chains[static_cast<size_t>(c)].segments[i])].a,
                 chains[static_cast<size_t>(c)].vertices[i]);
    QCOMPARE(d.segments[static_cast<size_t>(crack)].a, crackBefore.a);
    // Every boundary edge of the topology now runs along its segment.
    const DomainTopology topo = analyseTopology(d);
    for (const auto& e : topo.boundaryEdges) {
      if (e.segment == crack) continue;
      const Segment& s = d.segments[static_cast<size_t>(e.segment)];
      QCOMPARE(e.edge, DirectedEdge(s.a, s.b));
    }
    QCOMPARE(orientBoundary(d), 0);
    QVERIFY(!hasErrors(validate(d)));
  }
};

QTEST_APPLESS_MAIN(TestLoops)
#include "test_loops.moc"
