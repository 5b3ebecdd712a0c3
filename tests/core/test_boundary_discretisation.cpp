// The boundary's discretisation before meshing: long segments split to the local size, the
// domain's vertices first, the markers passed to the pieces, and the slivers of a coarse polygon
// gone.
#include <QTest>
#include <algorithm>
#include <cmath>

#include "core/domain/resample.h"
#include "core/mesh/verify_topology.h"
#include "core/pipeline/make_mesher.h"
#include "core/pipeline/mesh_pipeline.h"
#include "core/quality/quality_stats.h"
#include "core/sizing/boundary_discretisation.h"
#include "support/test_domains.h"

using namespace fm;

namespace {

MeshOptions uniform(double h, bool keepBoundary = false) {
  MeshOptions options;
  options.size.automatic = false;
  options.size.h = h;
  options.keepBoundary = keepBoundary;
  return options;
}

// The polygon a user draws with eight clicks: a regular octagon of radius 1, marker 1 + side.
Domain octagon() {
  Domain d;
  for (int i = 0; i < 8; ++i) {
    const double a = 2 * M_PI * i / 8.0;
    d.addVertex({std::cos(a), std::sin(a)});
  }
  for (int i = 0; i < 8; ++i) d.addSegment(i, (i + 1) % 8, 1 + i);
  return d;
}

double minOf(const std::vector<double>& values) {
  return *std::min_element(values.begin(), values.end());
}

}  // namespace

class TestBoundaryDiscretisation : public QObject {
  Q_OBJECT

 private slots:
  void splitsToTheNearestPieceCount() {
    Domain d;
    d.addLoop({{0, 0}, {1, 0}, {1, 0.14}, {0, 0.14}}, 7);
    const BoundaryDiscretisation split = discretiseBoundary(d, UniformSizeField(0.1));
    // 1 / 0.1 = 10 pieces for the long sides; 0.14 / 0.1 rounds to 1, so those stay whole.
    QCOMPARE(split.splitSegments, 2);
    QCOMPARE(split.addedVertices, 18);
    QCOMPARE(split.domain.vertices.size(), size_t(4 + 18));
    QCOMPARE(split.domain.segments.size(), size_t(22));
    for (int v = 0; v < 4; ++v) QCOMPARE(split.domain.point(v), d.point(v));
    for (const Segment& s : split.domain.segments) {
      QCOMPARE(s.marker, 7);
      const double length = (split.domain.point(s.b) - split.domain.point(s.a)).norm();
      QVERIFY(length <= 0.14 + 1e-12);
    }
    for (size_t v = 4; v < split.domain.vertices.size(); ++v)
      QCOMPARE(split.domain.vertices[v].marker, 7);
    // 1.5 sizes is where a segment starts to split, into two.
    QCOMPARE(discretiseBoundary(d, UniformSizeField(1 / 1.5)).splitSegments, 2);
    QCOMPARE(discretiseBoundary(d, UniformSizeField(1 / 1.49)).splitSegments, 0);
  }

  void splitSegmentsChecksItsCounts() {
    const Domain d = octagon();
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, splitSegments(d, {1, 2}));
    std::vector<long long> pieces(8, 1);
    pieces[3] = 0;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, splitSegments(d, pieces));
    pieces[3] = kMaxResampledVertices;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, splitSegments(d, pieces));
    pieces[3] = 3;
    const Domain out = splitSegments(d, pieces);
    QCOMPARE(out.vertices.size(), size_t(10));
    QCOMPARE(out.segments.size(), size_t(10));
  }

  // The plan meshes the split domain; the mesh conforms to the input, its first vertices are the
  // input's and its boundary edges carry the markers of the segments they lie on.
  void meshConformsAndKeepsMarkers() {
    const Domain d = octagon();
    const double side = (d.point(1) - d.point(0)).norm();
    const double h = 0.1;
    const long long pieces = std::llround(side / h);
    const MeshPlan plan = planMesh(d, uniform(h));
    QVERIFY(plan.ok());
    QCOMPARE(plan.splitSegments, 8);
    QCOMPARE(plan.addedBoundaryVertices, int(8 * (pieces - 1)));
    const MeshResult result = meshDomain(d, uniform(h));
    QVERIFY(result.ok());
    QCOMPARE(result.splitSegments, 8);
    const TopologyReport report = verifyTopology(result.mesh, d);
    QVERIFY2(report.ok(), report.summary().c_str());
    for (int v = 0; v < 8; ++v) QCOMPARE(result.mesh.point(v), d.point(v));
    // Each input side is covered by its pieces, all with its marker.
    std::vector<int> piecesPerMarker(9, 0);
    for (const Segment& s : result.mesh.segments) {
      QVERIFY(s.marker >= 1 && s.marker <= 8);
      ++piecesPerMarker[static_cast<size_t>(s.marker)];
      const Segment& input = d.segments[static_cast<size_t>(s.marker - 1)];
      const Vec2 &a = d.point(input.a), &b = d.point(input.b);
      for (int v : {s.a, s.b}) QVERIFY(std::abs(cross(a, b, result.mesh.point(v))) <= 1e-12 * side);
    }
    for (int m = 1; m <= 8; ++m) QCOMPARE(piecesPerMarker[static_cast<size_t>(m)], int(pieces));
  }

  // Kept whole, the octagon's sides are each the base of a sliver fan; split, the mesh along
  // them is as good as inside.
  void octagonHasNoSliversAlongItsEdges() {
    const Domain d = octagon();
    const MeshResult split = meshDomain(d, uniform(0.1));
    const MeshResult kept = meshDomain(d, uniform(0.1, true));
    QVERIFY(split.ok());
    QVERIFY(kept.ok());
    QCOMPARE(kept.splitSegments, 0);
    QVERIFY(verifyTopology(kept.mesh, d).ok());
    const double splitWorst = minOf(qualityValues(split.mesh, Metric::RadiusRatio));
    const double keptWorst = minOf(qualityValues(kept.mesh, Metric::RadiusRatio));
    QVERIFY2(splitWorst >= 0.6, std::to_string(splitWorst).c_str());
    QVERIFY2(keptWorst < 0.3, std::to_string(keptWorst).c_str());
    QVERIFY(minOf(qualityValues(split.mesh, Metric::MinAngle)) >= 25.0);
  }

  // The automatic size follows the boundary's spacing: an evenly spaced boundary keeps every
  // segment, and one long segment among short ones is split.
  void automaticSizeSplitsOnlyTheOddOne() {
    const Domain even = test::squareMinusCircle(0.05);
    QCOMPARE(planMesh(even, MeshOptions{}).splitSegments, 0);
    Domain d;
    std::vector<Vec2> loop;
    for (int i = 0; i < 10; ++i) loop.push_back({0.1 * i, 0});
    loop.push_back({1, 0});
    loop.push_back({1, 1});  // the only long segment: 1 against 0.1 elsewhere
    for (int i = 9; i >= 0; --i) loop.push_back({0.1 * i, 1});
    for (int i = 9; i > 0; --i) loop.push_back({0, 0.1 * i});
    d.addLoop(loop);
    const MeshPlan plan = planMesh(d, MeshOptions{});
    QVERIFY(plan.ok());
    QCOMPARE(plan.splitSegments, 1);
    const MeshResult result = meshDomain(d, MeshOptions{});
    QVERIFY(result.ok());
    QVERIFY(verifyTopology(result.mesh, d).ok());
  }

  void keepBoundaryKeepsTheDomain() {
    const Domain d = octagon();
    const MeshPlan plan = planMesh(d, uniform(0.1, true));
    QVERIFY(plan.ok());
    QCOMPARE(plan.splitSegments, 0);
    QCOMPARE(plan.setup->domain->vertices.size(), size_t(8));
    QCOMPARE(plan.setup->domain->segments.size(), size_t(8));
  }

  // A size so small that the boundary would need billions of vertices is a problem of the
  // options, reported, not thrown.
  void tinySizeIsAnOptionProblem() {
    const MeshPlan plan = planMesh(octagon(), uniform(1e-9));
    QVERIFY(!plan.ok());
    QCOMPARE(plan.optionProblems.size(), size_t(1));
    QCOMPARE(plan.optionProblems.front().option, std::string("size/h"));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, makeMesher(octagon(), uniform(1e-9)));
  }
};

QTEST_APPLESS_MAIN(TestBoundaryDiscretisation)
#include "test_boundary_discretisation.moc"
