// Warnings about valid input that bounds the mesh's quality: sharp corners, vertices near other
// segments, length jumps. Located, shown by check, and never a reason to refuse meshing.
#include <QTest>
#include <cmath>

#include "core/domain/input_warnings.h"
#include "core/domain/validate.h"
#include "core/io/file_io.h"
#include "core/mesh/verify_topology.h"
#include "core/pipeline/mesh_pipeline.h"
#include "support/cli_run.h"

using namespace fm;
using Kind = DomainIssue::Kind;

namespace {

std::vector<DomainIssue> ofKind(const std::vector<DomainIssue>& issues, Kind kind) {
  std::vector<DomainIssue> found;
  for (const DomainIssue& i : issues)
    if (i.kind == kind) found.push_back(i);
  return found;
}

QString describe(const std::vector<DomainIssue>& issues) {
  QStringList lines;
  for (const DomainIssue& i : issues) lines << QString::fromStdString(i.message());
  return lines.join("\n");
}

// A unit square whose top side has a spike of the given tip angle pointing up, its tip vertex 5
// (the spike's base is 2 .. 4 on the top side, about its middle).
Domain squareWithSpike(double tipDegrees, bool outward = true) {
  const double halfBase = 0.1;
  const double height = halfBase / std::tan(tipDegrees * M_PI / 360.0);
  Domain d;
  const double tipY = outward ? 1 + height : 1 - std::min(height, 0.9);
  const double base =
      outward ? halfBase : std::min(halfBase, 0.9 * std::tan(tipDegrees * M_PI / 360.0));
  d.addLoop({{0, 0}, {1, 0}, {1, 1}, {0.5 + base, 1}, {0.5, tipY}, {0.5 - base, 1}, {0, 1}});
  return d;
}

}  // namespace

class TestInputWarnings : public QObject {
  Q_OBJECT

 private slots:
  // A spike of the meshed region sharper than 5 degrees is warned at its tip; 6 degrees is not.
  void sharpCornerOfTheRegion() {
    std::vector<DomainIssue> issues = validate(squareWithSpike(3));
    QVERIFY(!hasErrors(issues));
    std::vector<DomainIssue> sharp = ofKind(issues, Kind::SmallAngle);
    QVERIFY2(sharp.size() == 1, qPrintable(describe(issues)));
    QCOMPARE(sharp[0].severity, DomainIssue::Severity::Warning);
    QCOMPARE(sharp[0].vertices, std::vector<int>{4});
    QCOMPARE(sharp[0].point, squareWithSpike(3).point(4));
    std::vector<int> segments = sharp[0].segments;
    std::sort(segments.begin(), segments.end());
    QCOMPARE(segments, (std::vector<int>{3, 4}));
    QVERIFY2(sharp[0].message().find("the angle is 3 degrees") != std::string::npos,
             sharp[0].message().c_str());
    QVERIFY(ofKind(validate(squareWithSpike(6)), Kind::SmallAngle).empty());
  }

  // A notch cut into the region at 3 degrees leaves a corner of 357 inside: no sharp corner of
  // the region (its sides are near each other, which the proximity warning tells).
  void notchIsNoSharpCorner() {
    const std::vector<DomainIssue> issues = validate(squareWithSpike(3, false));
    QVERIFY(!hasErrors(issues));
    QVERIFY2(ofKind(issues, Kind::SmallAngle).empty(), qPrintable(describe(issues)));
  }

  // A hole whose corner comes 0.001 from the outer side: the vertex and the segment are named.
  void vertexNearAnotherSegment() {
    Domain d;
    d.addLoop({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
    d.addLoop({{0.4, 0.001}, {0.4, 0.2}, {0.6, 0.2}});
    d.holes.push_back({0.45, 0.1});
    std::vector<DomainIssue> issues = validate(d);
    QVERIFY(!hasErrors(issues));
    const std::vector<DomainIssue> near = ofKind(issues, Kind::VertexNearSegment);
    QVERIFY2(near.size() == 1, qPrintable(describe(issues)));
    QCOMPARE(near[0].vertices, std::vector<int>{4});
    QCOMPARE(near[0].segments, std::vector<int>{0});
    QVERIFY(near[0].message().find("vertex 4 at (0.4, 0.001) is very close to segment 0") !=
            std::string::npos);
    // At 0.05 it is further than a tenth of the hole's spacing (about 0.2).
    d.vertices[4].position = {0.4, 0.05};
    QVERIFY(ofKind(validate(d), Kind::VertexNearSegment).empty());
  }

  // A segment 200 times longer than its neighbour; 50 times is not warned.
  void lengthJump() {
    Domain d;
    d.addLoop({{0, 0}, {1, 0}, {1, 0.005}, {1, 1}, {0, 1}});
    std::vector<DomainIssue> jumps = ofKind(validate(d), Kind::SegmentLengthJump);
    QCOMPARE(jumps.size(), size_t(2));  // at both ends of the short segment
    QCOMPARE(jumps[0].segments, (std::vector<int>{0, 1}));
    QCOMPARE(jumps[0].vertices, std::vector<int>{1});
    QVERIFY(jumps[0].message().find("200 times longer") != std::string::npos);
    d.vertices[2].position = {1, 0.02};
    QVERIFY(ofKind(validate(d), Kind::SegmentLengthJump).empty());
  }

  // Warnings do not stop the mesher; the mesh conforms.
  void warningsNeverRefuseMeshing() {
    const Domain d = squareWithSpike(3);
    MeshOptions options;
    options.size.automatic = false;
    options.size.h = 0.05;
    const MeshResult result = meshDomain(d, options);
    QVERIFY(result.ok());
    QVERIFY(!ofKind(result.issues, Kind::SmallAngle).empty());
    const TopologyReport report = verifyTopology(result.mesh, d);
    QVERIFY2(report.ok(), report.summary().c_str());
  }

  // check prints the warnings with the file's numbering and exits 0.
  void checkShowsTheWarnings() {
    const QString path = QDir::tempPath() + "/fm_warn_spike.fmproj";
    Project project;
    project.domain = squareWithSpike(3);
    writeFile(path.toStdString(), project);
    const test::CliRun r = test::runCli({"check", path});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.contains("warning: segments") && r.out.contains("sharp angle at vertex 4"),
             qPrintable(r.out));
    // The spike's base corners are also near the other side of the top, for the spike's spacing.
    QVERIFY2(r.out.contains("; 3 warnings"), qPrintable(r.out));
    const test::CliRun json = test::runCli({"check", path, "--json"});
    QCOMPARE(json.exitCode, 0);
    QVERIFY(json.out.contains("\"small_angle\""));
  }
};

QTEST_APPLESS_MAIN(TestInputWarnings)
#include "test_input_warnings.moc"
