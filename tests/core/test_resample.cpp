#include <QTest>
#include <cmath>
#include <stdexcept>

#include "core/domain/domain_topology.h"
#include "core/domain/loops.h"
#include "core/domain/resample.h"
#include "core/domain/validate.h"

using namespace fm;

namespace {

std::vector<Vec2> rectangle(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

double longestSegment(const Domain& d) {
  double longest = 0;
  for (const Segment& s : d.segments)
    longest = std::max(longest, (d.point(s.b) - d.point(s.a)).norm());
  return longest;
}

}  // namespace

class TestResample : public QObject {
  Q_OBJECT

 private slots:
  void segmentsSplitEvenlyKeepingVerticesAndMarkers() {
    Domain d;
    d.addLoop(rectangle(0, 0, 3, 1), 7);
    d.segments[1].marker = 9;
    d.vertices[0].targetSize = 0.1;
    d.vertices[1].targetSize = 0.4;
    d.regions.push_back({{1.5, 0.5}, 3.0, 0.01});
    const Domain r = resampleSegments(d, 0.5);
    // 3 / 0.5 = 6 pieces on the long sides, 2 on the short ones: 16 segments, 16 vertices.
    QCOMPARE(r.segments.size(), size_t(16));
    QCOMPARE(r.vertices.size(), size_t(16));
    for (int v = 0; v < 4; ++v) QCOMPARE(r.point(v), d.point(v));
    QCOMPARE(r.vertices[0].targetSize, 0.1);
    QCOMPARE(r.regions.size(), size_t(1));
    QVERIFY(longestSegment(r) <= 0.5 + 1e-12);
    // The first side's pieces: vertex 0, new 4..8, vertex 1, sizes interpolated.
    QCOMPARE(r.segments[0].a, 0);
    QCOMPARE(r.segments[5].b, 1);
    QCOMPARE(r.point(4), Vec2(0.5, 0));
    QVERIFY(std::abs(r.vertices[4].targetSize - 0.15) < 1e-15);
    QCOMPARE(r.vertices[4].marker, 7);
    int nines = 0;
    for (const Segment& s : r.segments) nines += s.marker == 9;
    QCOMPARE(nines, 2);  // side 1 (length 1) in two pieces
    QCOMPARE(analyseTopology(r).meshedArea, 3.0);
    QVERIFY(!hasErrors(validate(r)));
  }

  void exactMultiplesDoNotGainAPiece() {
    Domain d;
    d.addLoop(rectangle(0, 0, 1, 1));
    const Domain r = resampleSegments(d, 0.1);
    QCOMPARE(r.segments.size(), size_t(40));
    const Domain coarse = resampleSegments(d, 5.0);
    QCOMPARE(coarse.segments.size(), size_t(4));
  }

  void badSpacingIsRefused() {
    Domain d;
    d.addLoop(rectangle(0, 0, 1, 1));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, resampleSegments(d, 0));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, resampleSegments(d, -1));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, resampleSegments(d, std::nan("")));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, resampleSegments(d, 1e-12));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             resamplePolyline(rectangle(0, 0, 1, 1), true, 0, 30));
  }

  void closedPolylineKeepsCorners() {
    // A square with extra points along its sides: only the four corners turn by more than 30.
    const std::vector<Vec2> square = {{0, 0}, {0.3, 0}, {1, 0}, {1, 0.9},
                                      {1, 1}, {0.5, 1}, {0, 1}, {0, 0.2}};
    const ResampledPolyline r = resamplePolyline(square, true, 0.25, 30);
    QCOMPARE(r.points.size(), size_t(16));
    QCOMPARE(r.edgeOf.size(), size_t(16));
    int corners = 0;
    for (size_t i = 0; i < r.points.size(); ++i) {
      if (r.source[i] >= 0) {
        ++corners;
        QCOMPARE(r.points[i], square[static_cast<size_t>(r.source[i])]);
      }
    }
    QCOMPARE(corners, 4);
    for (size_t i = 0; i < r.points.size(); ++i) {
      const double length = (r.points[(i + 1) % r.points.size()] - r.points[i]).norm();
      QVERIFY(std::abs(length - 0.25) < 1e-12);
    }
    // Piece 1 runs from (0.25, 0) to (0.5, 0): its midpoint is on input edge 1 (0.3 -> 1).
    QCOMPARE(r.edgeOf[0], 0);
    QCOMPARE(r.edgeOf[1], 1);
    QCOMPARE(r.edgeOf.back(), 7);
  }

  void smoothLoopAndOpenPolyline() {
    std::vector<Vec2> circle;
    for (int i = 0; i < 100; ++i)
      circle.push_back({std::cos(2 * M_PI * i / 100), std::sin(2 * M_PI * i / 100)});
    const ResampledPolyline r = resamplePolyline(circle, true, 0.3, 30);
    // No corners: the first point stays, the rest spread evenly over the 6.28 perimeter.
    QCOMPARE(r.points.size(), size_t(21));
    QCOMPARE(r.source[0], 0);
    for (size_t i = 1; i < r.source.size(); ++i) QCOMPARE(r.source[i], -1);

    const std::vector<Vec2> open = {{0, 0}, {1, 0}, {1, 0}, {2, 0}};
    const ResampledPolyline o = resamplePolyline(open, false, 0.5, 30);
    QCOMPARE(o.points.size(), size_t(5));
    QCOMPARE(o.points.front(), open.front());
    QCOMPARE(o.points.back(), open.back());
    QCOMPARE(o.source.back(), 3);
    QCOMPARE(o.edgeOf, (std::vector<int>{0, 0, 2, 2}));  // edge 1 has zero length
  }

  void resampleChainReplacesOneLoop() {
    Domain d;
    d.addLoop({{0, 0}, {2, 0}, {4, 0}, {4, 4}, {0, 4}}, 1);  // vertex 1 is no corner
    d.addLoop(rectangle(1, 1, 2, 2), 2);
    d.holes.push_back({1.5, 1.5});
    const Domain r = resampleChain(d, 0, 1.0, 30);
    // Outer loop: 16 pieces of length 1, vertex 1 dropped (ids after it shift by one).
    QCOMPARE(r.vertices.size(), size_t(5 - 1 + 4 + 12));
    QCOMPARE(r.segments.size(), size_t(4 + 16));
    QCOMPARE(r.point(0), Vec2(0, 0));
    QCOMPARE(r.point(1), Vec2(4, 0));
    QCOMPARE(r.segments[0].a, 4);  // the hole's segments come first, renumbered
    QVERIFY(longestSegment(r) <= 1.0 + 1e-12);
    for (size_t s = 4; s < r.segments.size(); ++s) QCOMPARE(r.segments[s].marker, 1);
    QCOMPARE(analyseTopology(r).meshedArea, 15.0);
    QVERIFY(!hasErrors(validate(r)));

    // An open chain between branch vertices keeps its ends.
    Domain shared;
    for (Vec2 p : {Vec2(0, 0), Vec2(1, 0), Vec2(2, 0), Vec2(2, 1), Vec2(1, 1), Vec2(0, 1)})
      shared.addVertex(p);
    for (int i = 0; i < 6; ++i) shared.addSegment(i, (i + 1) % 6);
    const int middle = shared.addSegment(1, 4);
    const Domain m = resampleChain(shared, middle, 0.25, 30);
    QCOMPARE(m.segments.size(), size_t(6 + 4));
    QCOMPARE(m.vertices.size(), size_t(6 + 3));
    QVERIFY(!hasErrors(validate(m)));
    QCOMPARE(analyseTopology(m).meshedArea, 2.0);

    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, resampleChain(d, 99, 1.0, 30));
  }
};

QTEST_APPLESS_MAIN(TestResample)
#include "test_resample.moc"
