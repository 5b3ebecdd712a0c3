// repairDomain on constructed defects (duplicates, zero length, crossing, overlap, spike, gap):
// each change reported with where, the result valid and meshable; a valid domain never changes.
#include <QTest>
#include <filesystem>

#include "core/domain/repair.h"
#include "core/domain/validate.h"
#include "core/io/file_io.h"
#include "core/mesh/verify_topology.h"
#include "core/pipeline/mesh_pipeline.h"
#include "support/cli_run.h"

using namespace fm;
using K = RepairChange::Kind;

namespace {

Domain fromLoopPoints(const std::vector<Vec2>& points, bool closed = true) {
  Domain d;
  for (const Vec2& p : points) d.addVertex(p);
  const int n = static_cast<int>(points.size());
  for (int i = 0; i + 1 < n; ++i) d.addSegment(i, i + 1);
  if (closed) d.addSegment(n - 1, 0);
  return d;
}

int count(const RepairResult& r, K kind) {
  return static_cast<int>(std::count_if(r.changes.begin(), r.changes.end(),
                                        [&](const RepairChange& c) { return c.kind == kind; }));
}

const RepairChange& first(const RepairResult& r, K kind) {
  return *std::find_if(r.changes.begin(), r.changes.end(),
                       [&](const RepairChange& c) { return c.kind == kind; });
}

QString describe(const RepairResult& r) {
  QStringList lines;
  for (const RepairChange& c : r.changes) lines << QString::fromStdString(c.message());
  for (const DomainIssue& i : r.remaining) lines << "left: " + QString::fromStdString(i.message());
  return lines.join("\n");
}

// Valid, and meshes into a mesh that conforms to it.
void requireMeshable(const Domain& d) {
  QVERIFY(!hasErrors(validate(d)));
  MeshOptions options;
  options.size.automatic = false;
  options.size.h = 0.1;
  const MeshResult result = meshDomain(d, options);
  QVERIFY(result.ok());
  const TopologyReport report = verifyTopology(result.mesh, d);
  QVERIFY2(report.ok(), report.summary().c_str());
}

}  // namespace

class TestRepair : public QObject {
  Q_OBJECT

 private slots:
  // A loop closed through a copy of its first vertex, and a side through a copy of a corner.
  void duplicatesAndZeroLength() {
    Domain d;
    for (Vec2 p : {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1), Vec2(0, 0), Vec2(1, 0)})
      d.addVertex(p);
    d.addSegment(0, 1);
    d.addSegment(1, 5);  // zero length once 5 is 1
    d.addSegment(5, 2);
    d.addSegment(2, 3);
    d.addSegment(3, 4);
    const RepairResult r = repairDomain(d);
    QVERIFY2(!hasErrors(r.remaining), qPrintable(describe(r)));
    QCOMPARE(count(r, K::MergedVertices), 2);
    QCOMPARE(first(r, K::MergedVertices).vertices, (std::vector<int>{0, 4}));
    QCOMPARE(count(r, K::RemovedSegment), 1);
    QCOMPARE(first(r, K::RemovedSegment).segments, std::vector<int>{1});
    QCOMPARE(first(r, K::RemovedSegment).point, Vec2(1, 0));
    QCOMPARE(r.domain.vertices.size(), size_t(4));
    QCOMPARE(r.domain.segments.size(), size_t(4));
    requireMeshable(r.domain);
  }

  // A bow tie: its two crossing sides are split at the crossing, leaving two triangles that
  // touch there.
  void crossing() {
    const Domain d = fromLoopPoints({{0, 0}, {1, 1}, {1, 0}, {0, 1}});
    const RepairResult r = repairDomain(d);
    QVERIFY2(!hasErrors(r.remaining), qPrintable(describe(r)));
    QCOMPARE(r.changes.size(), size_t(1));
    QCOMPARE(r.changes[0].kind, K::SplitCrossing);
    QCOMPARE(r.changes[0].segments, (std::vector<int>{0, 2}));
    QCOMPARE(r.changes[0].point, Vec2(0.5, 0.5));
    QCOMPARE(r.changes[0].message(1),
             std::string("split segments 1 and 3 where they cross at (0.5, 0.5)"));
    QCOMPARE(r.domain.vertices.size(), size_t(5));
    QCOMPARE(r.domain.segments.size(), size_t(6));
    requireMeshable(r.domain);
  }

  // The top side runs left to (3, 10), back right 0.0002 above itself and down across itself
  // (Natural Earth's Chile at 1:10m twists so): the crossing leaves a sliver lobe turning the
  // other way, 2e-6 of the square, which goes, so no corner of 0.006 degrees is left.
  void twistedSliverLobe() {
    const Domain d =
        fromLoopPoints({{0, 0}, {10, 0}, {10, 10}, {3, 10}, {5, 10.0002}, {4.9, 9.9999}, {0, 10}});
    const RepairResult r = repairDomain(d);
    QVERIFY2(!hasErrors(r.remaining), qPrintable(describe(r)));
    QCOMPARE(count(r, K::SplitCrossing), 1);
    QCOMPARE(count(r, K::RemovedLobe), 1);
    const RepairChange& lobe = first(r, K::RemovedLobe);
    QCOMPARE(lobe.segments, (std::vector<int>{2, 3, 4}));
    QCOMPARE(lobe.vertices, (std::vector<int>{3, 4}));
    QVERIFY2(lobe.message(1).starts_with("removed an inverted lobe of segments 3, 4 and 5 at ("),
             lobe.message(1).c_str());
    // The square, its top through the crossing point and (4.9, 9.9999).
    QCOMPARE(r.domain.vertices.size(), size_t(6));
    QCOMPARE(r.domain.segments.size(), size_t(6));
    for (const DomainVertex& v : r.domain.vertices) QVERIFY(v.position.y() <= 10);
    requireMeshable(r.domain);
  }

  // The same twist on the top and, mirrored, on the bottom: both lobes go, each cycle followed
  // straight through the other crossing.
  void twoTwistedSliverLobes() {
    const Domain d = fromLoopPoints({{0, 0},
                                     {7, 0},
                                     {5, -0.0002},
                                     {5.1, 0.0001},
                                     {10, 0},
                                     {10, 10},
                                     {3, 10},
                                     {5, 10.0002},
                                     {4.9, 9.9999},
                                     {0, 10}});
    const RepairResult r = repairDomain(d);
    QVERIFY2(!hasErrors(r.remaining), qPrintable(describe(r)));
    QCOMPARE(count(r, K::SplitCrossing), 2);
    QCOMPARE(count(r, K::RemovedLobe), 2);
    QCOMPARE(r.domain.segments.size(), size_t(8));
    requireMeshable(r.domain);
  }

  // A loop dips 1e-13 below its own bottom side: the two crossings lie a rounding error from
  // the dipping vertex, which becomes the split point (a pinch), instead of two new vertices
  // 1e-13 from it that no mesher can separate (Natural Earth's Norway at 1:10m has one).
  void crossingAtARoundingErrorFromAVertexSnapsToIt() {
    const Domain d =
        fromLoopPoints({{0, 0}, {2, 0}, {2, 2}, {1.5, 2}, {1 + 1e-13, -1e-13}, {0.5, 2}, {0, 2}});
    const RepairResult r = repairDomain(d);
    QVERIFY2(!hasErrors(r.remaining), qPrintable(describe(r)));
    QCOMPARE(r.domain.vertices.size(), size_t(7));
    for (const RepairChange& c : r.changes)
      if (c.kind == K::SplitCrossing) QCOMPARE(c.vertices, (std::vector<int>{4}));
    QCOMPARE(r.changes[0].message(1),
             std::string(
                 "split segments 1 and 4 where they cross at vertex 5 (1.0000000000001, -1e-13)"));
    requireMeshable(r.domain);
  }

  // A second square whose left side lies along part of the first's right side: the shared run
  // becomes one segment, an interior constraint between the two.
  void overlap() {
    Domain d = fromLoopPoints({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
    d.addLoop({{1, 0.25}, {2, 0.25}, {2, 0.75}, {1, 0.75}});
    const RepairResult r = repairDomain(d);
    QVERIFY2(!hasErrors(r.remaining), qPrintable(describe(r)));
    QCOMPARE(count(r, K::MergedOverlap), 1);
    QCOMPARE(first(r, K::MergedOverlap).segments, (std::vector<int>{1, 7}));
    QCOMPARE(r.domain.vertices.size(), size_t(8));
    QCOMPARE(r.domain.segments.size(), size_t(9));
    requireMeshable(r.domain);
  }

  // An out-and-back spike on the top side, back to a copy of its base: the base is merged, the
  // doubled side kept once, and the dead end left removed.
  void spike() {
    const Domain d =
        fromLoopPoints({{0, 0}, {1, 0}, {1, 1}, {0.5, 1}, {0.5, 1.5}, {0.5, 1}, {0, 1}});
    const RepairResult r = repairDomain(d);
    QVERIFY2(!hasErrors(r.remaining), qPrintable(describe(r)));
    QCOMPARE(count(r, K::RemovedSpike), 1);
    const RepairChange& spike = first(r, K::RemovedSpike);
    QCOMPARE(spike.point, Vec2(0.5, 1.5));
    QCOMPARE(spike.vertices, std::vector<int>{4});
    QCOMPARE(r.domain.vertices.size(), size_t(5));
    QCOMPARE(r.domain.segments.size(), size_t(5));
    for (const DomainVertex& v : r.domain.vertices) QVERIFY(v.position.y() <= 1);
    requireMeshable(r.domain);
  }

  // A loop that stops 0.001 short of its start: closed with a tolerance of 0.01, left open (and
  // invalid) without one.
  void gap() {
    const Domain d = fromLoopPoints({{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0.001}}, false);
    RepairResult r = repairDomain(d, 0.01);
    QVERIFY2(!hasErrors(r.remaining), qPrintable(describe(r)));
    QCOMPARE(r.changes.size(), size_t(1));
    QCOMPARE(r.changes[0].kind, K::ClosedGap);
    QCOMPARE(r.changes[0].vertices, (std::vector<int>{0, 4}));
    QCOMPARE(r.domain.segments.size(), size_t(5));
    requireMeshable(r.domain);
    r = repairDomain(d, 0.0001);
    QVERIFY(hasErrors(r.remaining));
    QVERIFY(r.changes.empty());
  }

  // Markers pass to the pieces of a split segment.
  void piecesKeepMarkers() {
    Domain d;
    for (Vec2 p : {Vec2(0, 0), Vec2(1, 1), Vec2(1, 0), Vec2(0, 1)}) d.addVertex(p);
    for (int i = 0; i < 4; ++i) d.addSegment(i, (i + 1) % 4, 10 + i);
    const RepairResult r = repairDomain(d);
    std::vector<int> markers;
    for (const Segment& s : r.domain.segments) markers.push_back(s.marker);
    std::sort(markers.begin(), markers.end());
    QCOMPARE(markers, (std::vector<int>{10, 10, 11, 12, 12, 13}));
  }

  // Every sample and real outline is valid, so repair leaves it exactly as it is.
  void validDomainsNeverChange() {
    int checked = 0;
    for (const char* folder : {FRONTMESH_SAMPLES, FRONTMESH_TEST_DATA "/real"})
      for (const auto& entry : std::filesystem::directory_iterator(folder)) {
        if (entry.path().extension() != ".poly") continue;
        const Domain d = readFile(entry.path().string()).domain;
        QVERIFY(!hasErrors(validate(d)));
        const RepairResult r = repairDomain(d, 1e-3);
        QVERIFY2(!r.changed(),
                 qPrintable(QString::fromStdString(entry.path().string()) + "\n" + describe(r)));
        QCOMPARE(r.domain.vertices.size(), d.vertices.size());
        for (size_t v = 0; v < d.vertices.size(); ++v)
          QCOMPARE(r.domain.vertices[v].position, d.vertices[v].position);
        QCOMPARE(r.domain.segments.size(), d.segments.size());
        for (size_t s = 0; s < d.segments.size(); ++s) {
          QCOMPARE(r.domain.segments[s].a, d.segments[s].a);
          QCOMPARE(r.domain.segments[s].b, d.segments[s].b);
        }
        ++checked;
      }
    QVERIFY(checked >= 20);
  }

  // Natural Earth's 1:10m Greece, refused as it comes: two vertices coincide and two segments
  // cross. One repair makes it valid, and it meshes.
  void realOutlineRepairs() {
    const Domain d = readFile(FRONTMESH_TEST_DATA "/real/greece_10m.geojson").domain;
    QVERIFY(hasErrors(validate(d)));
    const RepairResult r = repairDomain(d);
    QVERIFY2(!hasErrors(r.remaining), qPrintable(describe(r)));
    QCOMPARE(r.changes.size(), size_t(2));
    QCOMPARE(count(r, K::MergedVertices), 1);
    QCOMPARE(count(r, K::SplitCrossing), 1);
    QCOMPARE(r.domain.vertices.size(), d.vertices.size());  // one merged, one added
    MeshOptions options;
    const MeshResult result = meshDomain(r.domain, options);
    QVERIFY(result.ok());
    const TopologyReport report = verifyTopology(result.mesh, r.domain);
    QVERIFY2(report.ok(), report.summary().c_str());
  }

  // The command prints each change with the file's numbering and writes a valid domain.
  void commandRepairsAFile() {
    const QString in = QDir::tempPath() + "/fm_repair_bowtie.poly";
    const QString out = QDir::tempPath() + "/fm_repair_bowtie_fixed.poly";
    {
      Project p;
      p.domain = fromLoopPoints({{0, 0}, {1, 1}, {1, 0}, {0, 1}});
      p.domain.idBase = 1;
      writeFile(in.toStdString(), p);
    }
    test::CliRun r = test::runCli({"repair", in, "-o", out});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    QVERIFY2(r.out.contains("split segments 1 and 3 where they cross at (0.5, 0.5)"),
             qPrintable(r.out));
    QVERIFY(!hasErrors(validate(readFile(out.toStdString()).domain)));
    r = test::runCli({"check", out});
    QCOMPARE(r.exitCode, 0);
    r = test::runCli({"repair", in, "-o", out, "--json"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY(r.out.contains("\"split_crossing\""));
    // An open chain with no tolerance stays invalid: exit 1, the error named.
    {
      Project p;
      p.domain = fromLoopPoints({{0, 0}, {1, 0}, {1, 1}}, false);
      writeFile(in.toStdString(), p);
    }
    r = test::runCli({"repair", in, "-o", out});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.out.contains("error: "), qPrintable(r.out));
    QCOMPARE(test::runCli({"repair", in}).exitCode, 2);
    QCOMPARE(test::runCli({"repair", in, "-o", out, "--tolerance", "-1"}).exitCode, 2);
  }
};

QTEST_APPLESS_MAIN(TestRepair)
#include "test_repair.moc"
