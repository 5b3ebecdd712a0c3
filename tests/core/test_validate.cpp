#include <QTest>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>

#include "core/domain/validate.h"
#include "core/geometry/predicates.h"

using namespace fm;
using Kind = DomainIssue::Kind;

namespace {

std::vector<Vec2> rectangle(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

std::vector<Vec2> circle(Vec2 centre, double radius, int n) {
  std::vector<Vec2> points;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    points.push_back(centre + radius * Vec2(std::cos(t), std::sin(t)));
  }
  return points;
}

std::vector<const DomainIssue*> ofKind(const std::vector<DomainIssue>& issues, Kind kind) {
  std::vector<const DomainIssue*> found;
  for (const DomainIssue& i : issues)
    if (i.kind == kind) found.push_back(&i);
  return found;
}

QString describe(const std::vector<DomainIssue>& issues) {
  QStringList lines;
  for (const DomainIssue& i : issues)
    lines << QString("%1: %2").arg(issueKindName(i.kind), QString::fromStdString(i.message()));
  return lines.join("\n");
}

#define EXPECT_ISSUES(issues, n) \
  QVERIFY2((issues).size() == size_t(n), qPrintable(describe(issues)))

Domain bowTie() {
  Domain d;
  for (Vec2 p : {Vec2(0, 0), Vec2(1, 1), Vec2(1, 0), Vec2(0, 1)}) d.addVertex(p);
  for (int i = 0; i < 4; ++i) d.addSegment(i, (i + 1) % 4);
  return d;
}

}  // namespace

class TestValidate : public QObject {
  Q_OBJECT

 private slots:
  void validDomainsHaveNoIssues_data() {
    QTest::addColumn<int>("which");
    QTest::newRow("square") << 0;
    QTest::newRow("square with hole") << 1;
    QTest::newRow("island in hole") << 2;
    QTest::newRow("interior constraint chain") << 3;
    QTest::newRow("collinear touching segments") << 4;
    QTest::newRow("corners touching") << 5;
    QTest::newRow("shared edge") << 6;
  }
  void validDomainsHaveNoIssues() {
    QFETCH(int, which);
    Domain d;
    switch (which) {
      case 0:
        d.addLoop(rectangle(0, 0, 1, 1));
        break;
      case 1:
        d.addLoop(rectangle(0, 0, 4, 4));
        d.addLoop(circle({2, 2}, 1, 32));
        d.holes.push_back({2, 2});
        break;
      case 2:
        d.addLoop(rectangle(0, 0, 10, 10));
        d.addLoop(rectangle(2, 2, 8, 8));
        d.addLoop(rectangle(4, 4, 6, 6));
        d.holes.push_back({3, 3});
        d.regions.push_back({{5, 5}, 2.0, 0.1});
        break;
      case 3: {
        d.addLoop(rectangle(0, 0, 4, 4));
        const int a = d.addVertex({1, 1}), b = d.addVertex({2, 2}), c = d.addVertex({3, 1});
        d.addSegment(a, b);
        d.addSegment(b, c);
        break;
      }
      case 4:
        // Every side split in two collinear pieces that only touch at their shared vertex.
        d.addLoop({{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}});
        break;
      case 5: {
        d.addLoop(rectangle(0, 0, 1, 1));
        const int p = d.addVertex({2, 1}), q = d.addVertex({2, 2}), r = d.addVertex({1, 2});
        d.addSegment(2, p);
        d.addSegment(p, q);
        d.addSegment(q, r);
        d.addSegment(r, 2);
        break;
      }
      case 6:
        for (Vec2 p : {Vec2(0, 0), Vec2(1, 0), Vec2(2, 0), Vec2(2, 1), Vec2(1, 1), Vec2(0, 1)})
          d.addVertex(p);
        for (int i = 0; i < 6; ++i) d.addSegment(i, (i + 1) % 6);
        d.addSegment(1, 4);
        break;
    }
    const std::vector<DomainIssue> issues = validate(d);
    EXPECT_ISSUES(issues, 0);
    QVERIFY(!hasErrors(issues));
  }

  void bowTieNamesTheCrossingSegmentsAndThePoint() {
    Domain d = bowTie();
    const std::vector<DomainIssue> issues = validate(d);
    EXPECT_ISSUES(issues, 1);
    const DomainIssue& issue = issues[0];
    QCOMPARE(issue.kind, Kind::CrossingSegments);
    QCOMPARE(issue.severity, DomainIssue::Severity::Error);
    QCOMPARE(issue.segments, (std::vector<int>{0, 2}));
    QCOMPARE(issue.point, Vec2(0.5, 0.5));
    QCOMPARE(issue.message(), std::string("segments 0 and 2 cross at (0.5, 0.5)"));
    QCOMPARE(issue.message(1), std::string("segments 1 and 3 cross at (0.5, 0.5)"));
    QVERIFY(hasErrors(issues));
    QCOMPARE(std::string(issueKindName(issue.kind)), std::string("crossing_segments"));
  }

  void tJunction() {
    Domain d;
    d.addLoop(rectangle(0, 0, 2, 2));
    const int inside = d.addVertex({1, 1});
    const int onEdge = d.addVertex({1, 0});  // on segment 0, not one of its ends
    d.addSegment(inside, onEdge);
    const std::vector<DomainIssue> issues = validate(d);
    EXPECT_ISSUES(issues, 1);
    QCOMPARE(issues[0].kind, Kind::VertexOnSegment);
    QCOMPARE(issues[0].vertices, std::vector<int>{onEdge});
    QCOMPARE(issues[0].segments, std::vector<int>{0});
    QCOMPARE(issues[0].message(), std::string("vertex 5 lies on segment 0 at (1, 0)"));
  }

  void duplicateSegment() {
    Domain d;
    d.addLoop(rectangle(0, 0, 1, 1));
    const int repeat = d.addSegment(1, 0);  // segment 0 reversed
    const std::vector<DomainIssue> issues = validate(d);
    EXPECT_ISSUES(issues, 1);
    QCOMPARE(issues[0].kind, Kind::OverlappingSegments);
    QCOMPARE(issues[0].segments, (std::vector<int>{0, repeat}));
    QCOMPARE(issues[0].message(),
             std::string("segments 0 and 4 overlap at (0, 0); both join vertices 0 and 1"));
  }

  void partialAndContainedOverlaps() {
    // Two collinear segments sharing a stretch: one overlap, no vertex-on-segment repeats.
    Domain d;
    d.addLoop(rectangle(0, 0, 4, 4));
    const int a = d.addVertex({1, 0}), b = d.addVertex({3, -1});
    d.addSegment(a, 1);  // (1,0)-(4,0) lies along segment 0 = (0,0)-(4,0)
    d.addSegment(1, b);
    d.addSegment(b, a);
    std::vector<DomainIssue> issues = validate(d);
    EXPECT_ISSUES(issues, 1);
    QCOMPARE(issues[0].kind, Kind::OverlappingSegments);
    QCOMPARE(issues[0].segments, (std::vector<int>{0, 4}));
    QCOMPARE(issues[0].message(), std::string("segments 0 and 4 overlap at (1, 0); up to (4, 0)"));

    Domain e;
    e.addLoop(rectangle(0, 0, 4, 4));
    const int p = e.addVertex({1, 4}), q = e.addVertex({2, 4});
    e.addSegment(p, q);  // inside segment 2 = (4,4)-(0,4)
    issues = validate(e);
    EXPECT_ISSUES(issues, 1);
    QCOMPARE(issues[0].kind, Kind::OverlappingSegments);
    QCOMPARE(issues[0].point, Vec2(1, 4));
  }

  void duplicateVertices() {
    Domain d;
    d.addLoop(rectangle(0, 0, 1, 1));
    const int twin = d.addVertex({1, 1});
    const int third = d.addVertex({1, 1});
    const std::vector<DomainIssue> issues = validate(d);
    const auto dups = ofKind(issues, Kind::DuplicateVertex);
    QCOMPARE(dups.size(), size_t(1));
    QCOMPARE(dups[0]->vertices, (std::vector<int>{2, twin, third}));
    QCOMPARE(dups[0]->message(), std::string("vertices 2, 4 and 5 coincide at (1, 1)"));
    // A duplicate makes the graph unreliable: no topology issues (isolated vertices) follow.
    EXPECT_ISSUES(issues, 1);
  }

  void zeroLengthSegments() {
    Domain d;
    d.addLoop(rectangle(0, 0, 1, 1));
    const int self = d.addSegment(1, 1);
    const std::vector<DomainIssue> issues = validate(d);
    EXPECT_ISSUES(issues, 1);
    QCOMPARE(issues[0].kind, Kind::ZeroLengthSegment);
    QCOMPARE(issues[0].segments, std::vector<int>{self});
    QCOMPARE(issues[0].message(),
             std::string("segment 4 has zero length at (1, 0); both ends are vertex 1"));

    Domain e;
    e.addLoop(rectangle(0, 0, 1, 1));
    const int copy = e.addVertex({0, 1});
    e.addSegment(3, copy);
    const std::vector<DomainIssue> more = validate(e);
    QCOMPARE(ofKind(more, Kind::ZeroLengthSegment).size(), size_t(1));
    QCOMPARE(ofKind(more, Kind::DuplicateVertex).size(), size_t(1));
  }

  void invalidIndex() {
    Domain d;
    d.addLoop(rectangle(0, 0, 1, 1));
    d.addSegment(2, 7);
    d.addSegment(-1, 0);
    const std::vector<DomainIssue> issues = validate(d);
    const auto bad = ofKind(issues, Kind::InvalidIndex);
    QCOMPARE(bad.size(), size_t(2));
    QCOMPARE(bad[0]->segments, std::vector<int>{4});
    QCOMPARE(bad[0]->vertices, std::vector<int>{7});
    QCOMPARE(bad[0]->message(),
             std::string("segment 4 refers to vertex 7, which does not exist; the domain has 4 "
                         "vertices"));
    QCOMPARE(bad[1]->vertices, std::vector<int>{-1});
    EXPECT_ISSUES(issues, 2);
  }

  void invalidCoordinatesAndSizes() {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    Domain d;
    d.addLoop(rectangle(0, 0, 1, 1));
    d.vertices[1].targetSize = -0.5;
    d.vertices[2].targetSize = nan;
    const int stray = d.addVertex({nan, 1});
    d.holes.push_back({inf, 0});
    d.regions.push_back({{0.5, nan}, 1, -1});
    const std::vector<DomainIssue> issues = validate(d);
    const auto coords = ofKind(issues, Kind::InvalidCoordinate);
    QCOMPARE(coords.size(), size_t(3));
    QCOMPARE(coords[0]->vertices, std::vector<int>{stray});
    QCOMPARE(coords[0]->message(),
             std::string("vertex 4 has a coordinate that is not a finite number (nan, 1)"));
    QCOMPARE(coords[1]->holes, std::vector<int>{0});
    QCOMPARE(coords[1]->message(),
             std::string("hole 0 has a coordinate that is not a finite number (inf, 0)"));
    QCOMPARE(coords[2]->regions, std::vector<int>{0});
    const auto sizes = ofKind(issues, Kind::InvalidTargetSize);
    QCOMPARE(sizes.size(), size_t(2));
    QCOMPARE(sizes[0]->vertices, std::vector<int>{1});
    QCOMPARE(sizes[0]->message(),
             std::string("vertex 1 at (1, 0) has an invalid target size; it is -0.5; a size "
                         "must be a finite number, 0 for none"));
    EXPECT_ISSUES(issues, 5);
  }

  void openChains() {
    Domain d;
    for (Vec2 p : {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)}) d.addVertex(p);
    d.addSegment(0, 1);
    d.addSegment(1, 2);
    d.addSegment(2, 3);  // the last side is missing
    const std::vector<DomainIssue> issues = validate(d);
    const auto open = ofKind(issues, Kind::OpenLoop);
    QCOMPARE(open.size(), size_t(1));
    QCOMPARE(open[0]->segments, (std::vector<int>{0, 1, 2}));
    QCOMPARE(open[0]->vertices, (std::vector<int>{0, 3}));
    QCOMPARE(open[0]->message(),
             std::string("segments 0, 1 and 2 form an open chain outside the meshed region, with "
                         "an end at vertex 0 (0, 0); a boundary must close"));
    QCOMPARE(ofKind(issues, Kind::EmptyDomain).size(), size_t(1));
    EXPECT_ISSUES(issues, 2);

    // A tail hanging off a closed loop into the outside, and a bridge between two loops.
    Domain e;
    e.addLoop(rectangle(0, 0, 1, 1));
    e.addLoop(rectangle(3, 0, 4, 1));
    const int tip = e.addVertex({1.5, 2});
    const int tail = e.addSegment(2, tip);
    const int bridge = e.addSegment(1, 4);
    const std::vector<DomainIssue> more = validate(e);
    const auto chains = ofKind(more, Kind::OpenLoop);
    QCOMPARE(chains.size(), size_t(2));
    QCOMPARE(chains[0]->segments, std::vector<int>{bridge});
    QVERIFY(chains[0]->vertices.empty());
    QCOMPARE(chains[1]->segments, std::vector<int>{tail});
    QCOMPARE(chains[1]->vertices, std::vector<int>{tip});
    EXPECT_ISSUES(more, 2);

    // The same tail inside the domain is an interior constraint: fine.
    Domain inside;
    inside.addLoop(rectangle(0, 0, 3, 3));
    const int v = inside.addVertex({1.5, 1.5});
    inside.addSegment(0, v);
    EXPECT_ISSUES(validate(inside), 0);
  }

  void holesAndRegions() {
    Domain d;
    d.addLoop(rectangle(0, 0, 4, 4));
    d.addLoop(rectangle(1, 1, 2, 2));
    d.holes.push_back({1.5, 1.5});             // fine
    d.holes.push_back({9, 9});                 // outside
    d.holes.push_back({4, 2});                 // on segment 1
    d.regions.push_back({{3, 3}, 1, -1});      // fine
    d.regions.push_back({{1.2, 1.2}, 2, -1});  // in the hole: unused
    d.regions.push_back({{-1, 0}, 3, -1});     // outside: unused
    d.regions.push_back({{0, 0}, 4, -1});      // on a vertex
    const std::vector<DomainIssue> issues = validate(d);
    const auto outside = ofKind(issues, Kind::HoleOutsideDomain);
    QCOMPARE(outside.size(), size_t(1));
    QCOMPARE(outside[0]->holes, std::vector<int>{1});
    QCOMPARE(outside[0]->message(),
             std::string("hole 1 at (9, 9) lies outside the domain; it is enclosed by no loop, so "
                         "it removes nothing"));
    const auto on = ofKind(issues, Kind::HoleOnSegment);
    QCOMPARE(on.size(), size_t(2));
    QCOMPARE(on[0]->holes, std::vector<int>{2});
    QCOMPARE(on[0]->segments, std::vector<int>{1});
    QCOMPARE(on[0]->message(1), std::string("hole 3 at (4, 2) lies on segment 2; a point on a "
                                            "segment belongs to no face"));
    QCOMPARE(on[1]->regions, std::vector<int>{3});
    const auto unused = ofKind(issues, Kind::RegionOutsideDomain);
    QCOMPARE(unused.size(), size_t(2));
    QCOMPARE(unused[0]->regions, std::vector<int>{1});
    QCOMPARE(unused[0]->severity, DomainIssue::Severity::Warning);
    QCOMPARE(unused[1]->regions, std::vector<int>{2});
    EXPECT_ISSUES(issues, 5);
  }

  void emptyDomains() {
    std::vector<DomainIssue> issues = validate(Domain{});
    EXPECT_ISSUES(issues, 1);
    QCOMPARE(issues[0].kind, Kind::EmptyDomain);
    QCOMPARE(issues[0].message(), std::string("nothing to mesh; the domain has no vertices"));

    Domain points;
    points.addVertex({0, 0});
    issues = validate(points);
    EXPECT_ISSUES(issues, 1);
    QCOMPARE(issues[0].message(), std::string("nothing to mesh; the domain has no segments"));

    Domain allHole;
    allHole.addLoop(rectangle(0, 0, 1, 1));
    allHole.holes.push_back({0.5, 0.5});
    issues = validate(allHole);
    EXPECT_ISSUES(issues, 1);
    QCOMPARE(issues[0].kind, Kind::EmptyDomain);
    QCOMPARE(issues[0].detail, std::string("every enclosed face holds a hole point"));
  }

  void isolatedVerticesAreWarnings() {
    Domain d;
    d.addLoop(rectangle(0, 0, 2, 2));
    const int inside = d.addVertex({1, 1});
    const int outside = d.addVertex({5, 1});
    const std::vector<DomainIssue> issues = validate(d);
    EXPECT_ISSUES(issues, 2);
    QVERIFY(!hasErrors(issues));
    QCOMPARE(issues[0].vertices, std::vector<int>{inside});
    QCOMPARE(issues[0].message(),
             std::string("vertex 4 at (1, 1) is on no segment; it is inside the meshed region "
                         "and becomes a mesh vertex"));
    QCOMPARE(issues[1].vertices, std::vector<int>{outside});
    QCOMPARE(issues[1].detail, std::string("it is outside the meshed region and is ignored"));
  }

  void longIdListsAreShortened() {
    DomainIssue issue;
    issue.kind = Kind::OpenLoop;
    for (int i = 0; i < 12; ++i) issue.segments.push_back(i);
    issue.point = {0.1, -2e-300};
    QCOMPARE(issue.message(), std::string("segments 0, 1, 2, 3, 4, 5, 6 and 5 more form an open "
                                          "chain outside the meshed region at (0.1, -2e-300)"));
  }

  void randomSegmentsAgainstBruteForce() {
    // Segments between points of a small lattice: many collinear overlaps, shared ends, vertices
    // inside segments and proper crossings. Compare with an all-pairs check.
    std::mt19937 rng(7);
    for (int round = 0; round < 30; ++round) {
      Domain d;
      const int grid = 6;
      for (int x = 0; x < grid; ++x)
        for (int y = 0; y < grid; ++y) d.addVertex({x * 0.5, y * 0.25});
      std::uniform_int_distribution<int> pick(0, grid * grid - 1);
      for (int s = 0; s < 25; ++s) {
        int a = pick(rng), b = pick(rng);
        while (b == a) b = pick(rng);
        d.addSegment(a, b);
      }
      std::set<std::pair<int, int>> crossing, overlap;
      std::set<std::pair<int, int>> onSegment;  // (vertex, segment)
      const int m = static_cast<int>(d.segments.size());
      for (int s = 0; s < m; ++s) {
        for (int t = s + 1; t < m; ++t) {
          const Segment &p = d.segments[static_cast<size_t>(s)],
                        &q = d.segments[static_cast<size_t>(t)];
          const SegmentRelation r =
              classifySegments(d.point(p.a), d.point(p.b), d.point(q.a), d.point(q.b));
          if (r == SegmentRelation::ProperCross) crossing.insert({s, t});
          if (r == SegmentRelation::CollinearOverlap) overlap.insert({s, t});
        }
      }
      std::set<std::pair<int, int>> overlapOnSegment;
      for (int v = 0; v < static_cast<int>(d.vertices.size()); ++v) {
        for (int s = 0; s < m; ++s) {
          const Segment& seg = d.segments[static_cast<size_t>(s)];
          if (seg.a == v || seg.b == v) continue;
          if (!pointOnSegment(d.point(seg.a), d.point(seg.b), d.point(v))) continue;
          bool explained = false;
          for (int t = 0; t < m; ++t) {
            const Segment& other = d.segments[static_cast<size_t>(t)];
            if ((other.a == v || other.b == v) && overlap.count({std::min(s, t), std::max(s, t)}))
              explained = true;
          }
          if (!explained) onSegment.insert({v, s});
        }
      }
      std::set<std::pair<int, int>> gotCrossing, gotOverlap, gotOnSegment;
      for (const DomainIssue& issue : validate(d)) {
        if (issue.kind == Kind::CrossingSegments)
          gotCrossing.insert({issue.segments[0], issue.segments[1]});
        if (issue.kind == Kind::OverlappingSegments)
          gotOverlap.insert({issue.segments[0], issue.segments[1]});
        if (issue.kind == Kind::VertexOnSegment)
          gotOnSegment.insert({issue.vertices[0], issue.segments[0]});
      }
      QCOMPARE(gotCrossing, crossing);
      QCOMPARE(gotOverlap, overlap);
      QCOMPARE(gotOnSegment, onSegment);
    }
  }

  void largeValidDomain() {
    // 2500 circular holes of 40 segments each: 100k segments, valid.
    Domain d;
    d.addLoop(rectangle(0, 0, 50, 50));
    for (int i = 0; i < 50; ++i) {
      for (int j = 0; j < 50; ++j) {
        d.addLoop(circle({i + 0.5, j + 0.5}, 0.3, 40));
        d.holes.push_back({i + 0.5, j + 0.5});
      }
    }
    QElapsedTimer timer;
    timer.start();
    const std::vector<DomainIssue> issues = validate(d);
    qInfo() << "validate," << d.segments.size() << "segments:" << timer.elapsed() << "ms";
    // Valid, with one warning per corner: a corner, whose sides are 50 long, is 0.41 from the
    // nearest hole, under a tenth of its spacing.
    EXPECT_ISSUES(issues, 4);
    QVERIFY(!hasErrors(issues));
    QCOMPARE(ofKind(issues, Kind::VertexNearSegment).size(), size_t(4));
  }
};

QTEST_APPLESS_MAIN(TestValidate)
#include "test_validate.moc"
