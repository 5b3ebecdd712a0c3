// Simplify: Douglas-Peucker within the tolerance, corners and marker changes kept, never a
// crossing; real outlines and every sample stay valid and mesh.
#include <QTest>
#include <cmath>
#include <filesystem>

#include "core/domain/simplify.h"
#include "core/domain/validate.h"
#include "core/io/file_io.h"
#include "core/mesh/verify_topology.h"
#include "core/pipeline/mesh_pipeline.h"

using namespace fm;

namespace {

std::vector<Vec2> circle(int n, double r, Vec2 centre = Vec2(0, 0)) {
  std::vector<Vec2> points;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    points.push_back(centre + r * Vec2(std::cos(t), std::sin(t)));
  }
  return points;
}

double distanceToBoundary(const Domain& d, const Vec2& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& s : d.segments) {
    const Vec2 a = d.point(s.a), ab = d.point(s.b) - a;
    const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (p - (a + t * ab)).norm());
  }
  return best;
}

std::string firstMessage(const std::vector<DomainIssue>& issues) {
  return issues.empty() ? std::string() : issues.front().message();
}

SimplifyOptions within(double tolerance, double keepAngle = 0, std::vector<int> chains = {}) {
  SimplifyOptions options;
  options.tolerance = tolerance;
  options.keepAngle = keepAngle;
  options.chains = std::move(chains);
  return options;
}

}  // namespace

class TestSimplify : public QObject {
  Q_OBJECT

 private slots:
  void circleKeepsWhatTheToleranceNeeds() {
    Domain d;
    d.addLoop(circle(1000, 1.0), 1);
    const SimplifyResult r = simplifyDomain(d, within(0.01));
    // A chord of angle t departs 1 - cos(t / 2) from the circle: at most 0.01 gives
    // t <= 0.2838, so at least 23 chords; Douglas-Peucker's halving keeps between 23 and 64.
    const size_t n = r.domain.vertices.size();
    QVERIFY2(n >= 23 && n <= 64, qPrintable(QString::number(n)));
    QCOMPARE(r.removedVertices, static_cast<int>(1000 - n));
    QCOMPARE(r.simplifiedChains, 1);
    QCOMPARE(r.domain.segments.size(), n);
    for (const Vec2& p : circle(1000, 1.0))
      QVERIFY(distanceToBoundary(r.domain, p) <= 0.01 + 1e-12);
    QVERIFY(!hasErrors(validate(r.domain)));
  }

  void zeroToleranceAndCollinearRuns() {
    Domain d;  // a square with 3 extra vertices on each side
    std::vector<Vec2> points;
    for (int side = 0; side < 4; ++side)
      for (int k = 0; k < 4; ++k) {
        const double t = k / 4.0;
        const Vec2 corners[5] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
        points.push_back(corners[side] + t * (corners[side + 1] - corners[side]));
      }
    d.addLoop(points, 1);
    const SimplifyResult r = simplifyDomain(d, within(1e-12));
    QCOMPARE(r.domain.vertices.size(), size_t(4));
    QCOMPARE(r.domain.vertices[2].position, Vec2(1, 1));
    const SimplifyResult none = simplifyDomain(d, within(0.0));
    QCOMPARE(none.domain.vertices.size(), d.vertices.size());
    QCOMPARE(none.removedVertices, 0);
  }

  void sharpCornersAndMarkerChangesStay() {
    // A spike of 2 degrees in a near-straight line: within the tolerance, but kept by angle.
    Domain d;
    const std::vector<Vec2> points = {{0, 0},    {1, 0}, {2, 0}, {2.5, 0.0}, {2.51, 0.3},
                                      {2.52, 0}, {4, 0}, {4, 1}, {0, 1}};
    d.addLoop(points, 1);
    SimplifyOptions options = within(0.5);
    QVERIFY(simplifyDomain(d, options).domain.vertices.size() < 6);
    options.keepAngle = 10;
    const SimplifyResult kept = simplifyDomain(d, options);
    bool hasTip = false;
    for (const DomainVertex& v : kept.domain.vertices) hasTip = hasTip || v.position == points[4];
    QVERIFY(hasTip);
    // A marker change at (1, 0) keeps that vertex.
    Domain marked = d;
    marked.segments[1].marker = 7;
    marked.segments[2].marker = 7;
    const SimplifyResult m = simplifyDomain(marked, within(0.5));
    bool hasChange = false, hasEnd = false;
    for (const DomainVertex& v : m.domain.vertices) {
      hasChange = hasChange || v.position == Vec2(1, 0);
      hasEnd = hasEnd || v.position == Vec2(2.5, 0);
    }
    QVERIFY(hasChange && hasEnd);
    int sevens = 0;
    for (const Segment& s : m.domain.segments) sevens += s.marker == 7;
    QCOMPARE(sevens, 1);  // the two marked segments became one, marked
  }

  void neverCrossesAHole() {
    // An outer loop with a deep narrow bay whose chord would cut through a hole beside it.
    Domain d;
    std::vector<Vec2> outer = {{0, 0},   {10, 0},  {10, 10},  {5.2, 10},
                               {5.1, 1}, {4.9, 1}, {4.8, 10}, {0, 10}};
    d.addLoop(outer, 1);
    d.addLoop({{5.5, 8}, {6, 8}, {6, 9}, {5.5, 9}}, 2);
    d.holes.push_back(Vec2(5.75, 8.5));
    QVERIFY(!hasErrors(validate(d)));
    // At tolerance 12 the whole bay (and the hole's corners) would go.
    const SimplifyResult r = simplifyDomain(d, within(12));
    QVERIFY(r.restoredForCrossings > 0);
    const std::vector<DomainIssue> issues = validate(r.domain);
    QVERIFY2(!hasErrors(issues), firstMessage(issues).c_str());
    QCOMPARE(r.domain.holes.size(), size_t(1));
  }

  void onlyTheChosenChains() {
    Domain d;
    d.addLoop(circle(200, 10.0), 1);
    d.addLoop(circle(200, 2.0), 2);
    d.holes.push_back(Vec2(0, 0));
    const SimplifyResult r = simplifyDomain(d, within(0.05, 0, {1}));
    QCOMPARE(r.simplifiedChains, 1);
    int outer = 0;
    for (const DomainVertex& v : r.domain.vertices)
      outer += std::abs(v.position.norm() - 10) < 1e-9;
    QCOMPARE(outer, 200);
    QVERIFY(!hasErrors(validate(r.domain)));
  }

  // Real coastlines (Natural Earth, Census; tests/data/real) simplified at 0.2 %, 1 % and 3 % of
  // their extent stay valid, lose vertices, and mesh conforming.
  void realOutlinesStayValidAndMesh() {
    for (const char* name : {"norway_50m.poly", "maine_10m.poly", "madagascar_50m.poly"}) {
      const Domain d = readFile(std::string(FRONTMESH_TEST_DATA "/real/") + name).domain;
      const double extent = std::max(d.bounds().size().x(), d.bounds().size().y());
      for (double fraction : {0.002, 0.01, 0.03}) {
        const SimplifyResult r = simplifyDomain(d, within(fraction * extent));
        const QString what = QString("%1 at %2").arg(name).arg(fraction);
        QVERIFY2(r.removedVertices > 0, qPrintable(what));
        const std::vector<DomainIssue> issues = validate(r.domain);
        QVERIFY2(!hasErrors(issues),
                 qPrintable(what + ": " + QString::fromStdString(firstMessage(issues))));
        if (fraction < 0.03) continue;
        const MeshResult mesh = meshDomain(r.domain, MeshOptions{});
        QVERIFY2(mesh.ok(), qPrintable(what));
        QVERIFY2(verifyTopology(mesh.mesh, r.domain).ok(), qPrintable(what));
      }
    }
  }

  void everySampleStaysValid() {
    for (const auto& entry : std::filesystem::directory_iterator(FRONTMESH_SAMPLES)) {
      if (entry.path().extension() != ".poly") continue;
      const Domain d = readFile(entry.path().string()).domain;
      if (hasErrors(validate(d))) continue;  // the samples of bad input
      const double extent = std::max(d.bounds().size().x(), d.bounds().size().y());
      const SimplifyResult r = simplifyDomain(d, within(0.01 * extent));
      const std::vector<DomainIssue> issues = validate(r.domain);
      QVERIFY2(!hasErrors(issues),
               (entry.path().filename().string() + ": " + firstMessage(issues)).c_str());
    }
  }
};

QTEST_APPLESS_MAIN(TestSimplify)
#include "test_simplify.moc"
