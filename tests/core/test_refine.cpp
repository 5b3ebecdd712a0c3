// h-refinement of marked triangles (seed 001 §4.4): Rivara's longest-edge bisection with
// propagation and red-green refinement keep the mesh conforming (verifyTopology), Rivara's
// smallest angle stays at least half the input's, repeated red-green keeps every triangle
// similar to an input triangle or to one of its bisections, segments keep their markers, and
// the marking rules and the command line.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <cmath>
#include <map>

#include "core/io/file_io.h"
#include "core/mesh/verify_topology.h"
#include "core/pipeline/mesh_pipeline.h"
#include "core/quality/triangle_quality.h"
#include "core/refine/mesh_refiner.h"
#include "core/refine/refine_marks.h"
#include "support/cli_run.h"

using namespace fm;

namespace {

double minAngleOf(const TriMesh& mesh) {
  double low = 180.0;
  for (const Triangle& t : mesh.triangles)
    low = std::min(low, minAngleDegrees(mesh.point(t[0]), mesh.point(t[1]), mesh.point(t[2])));
  return low;
}

// Per marker, the total length of the mesh's segments.
std::map<int, double> segmentLengths(const TriMesh& mesh) {
  std::map<int, double> lengths;
  for (const Segment& s : mesh.segments)
    lengths[s.marker] += (mesh.point(s.a) - mesh.point(s.b)).norm();
  return lengths;
}

struct Sample {
  TriMesh mesh;
  std::shared_ptr<const Domain> domain;
};

Sample meshed(const char* name) {
  const Project project = readFile(std::string(FRONTMESH_SAMPLES) + "/" + name);
  MeshResult result = meshDomain(project.domain, MeshOptions{});
  if (!result.ok()) qFatal("%s does not mesh", name);
  return {std::move(result.mesh), result.meshedDomain};
}

QString problemOf(const TriMesh& mesh, const Domain& domain, const std::map<int, double>& lengths) {
  const TopologyReport report = verifyTopology(mesh, domain);
  if (!report.ok()) return QString::fromStdString(report.summary(3));
  const std::map<int, double> now = segmentLengths(mesh);
  if (now.size() != lengths.size()) return "a segment marker was lost";
  for (const auto& [marker, length] : lengths)
    if (std::abs(now.at(marker) - length) > 1e-9 * length)
      return "the segments of marker " + QString::number(marker) + " changed length";
  // Every boundary edge of the mesh is one of its segments.
  TriMesh copy = mesh;
  copy.buildAdjacency();
  for (int t = 0; t < copy.numTriangles(); ++t)
    for (int i = 0; i < 3; ++i)
      if (copy.neighbours[size_t(t)][size_t(i)] < 0 && !copy.isConstrained(t, i))
        return "a boundary edge of triangle " + QString::number(t) + " is no segment";
  return {};
}

// The smallest angle of any triangle similar to an input triangle or to one of the halves of
// its three bisections (red-green's bound).
double redGreenBound(const TriMesh& mesh) {
  double low = minAngleOf(mesh);
  for (const Triangle& t : mesh.triangles)
    for (int i = 0; i < 3; ++i) {
      const Vec2 c = mesh.point(t[i]), a = mesh.point(t[(i + 1) % 3]),
                 b = mesh.point(t[(i + 2) % 3]);
      const Vec2 m = 0.5 * (a + b);
      low = std::min({low, minAngleDegrees(c, a, m), minAngleDegrees(c, m, b)});
    }
  return low;
}

TriMesh twoTriangles() {
  TriMesh mesh;
  for (const Vec2& p : {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)}) mesh.addPoint(p);
  mesh.addTriangle(0, 1, 2);
  mesh.addTriangle(0, 2, 3);
  mesh.segments = {{0, 1, 1}, {1, 2, 2}, {2, 3, 3}, {3, 0, 4}};
  mesh.buildAdjacency();
  return mesh;
}

Domain unitSquare() {
  Domain d;
  d.addLoop({Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)}, 1);
  return d;
}

}  // namespace

class TestRefine : public QObject {
  Q_OBJECT

 private slots:
  void pinnedCountsOnTwoTriangles() {
    MeshRefiner rivara(twoTriangles());
    const RefineReport r = rivara.refine({1, 0}, RefineMethod::Rivara);
    // The diagonal is both triangles' longest edge: one midpoint, four right triangles.
    QCOMPARE(r.split, 2);
    QCOMPARE(r.addedVertices, 1);
    QCOMPARE(rivara.mesh().numTriangles(), 4);
    QCOMPARE(rivara.mesh().point(4), Vec2(0.5, 0.5));

    MeshRefiner redGreen(twoTriangles());
    const RefineReport first = redGreen.refine({1, 0}, RefineMethod::RedGreen);
    QCOMPARE(first.split, 2);  // one red, one green
    QCOMPARE(first.addedVertices, 3);
    QCOMPARE(redGreen.mesh().numTriangles(), 6);
    QCOMPARE(redGreen.mesh().segments.size(), size_t{6});
    // Marking a green half glues the pair back and splits the parent red.
    std::vector<char> marks(6, 0);
    marks[4] = 1;
    const RefineReport second = redGreen.refine(marks, RefineMethod::RedGreen);
    QCOMPARE(second.glued, 1);
    QCOMPARE(second.addedVertices, 2);
    QCOMPARE(redGreen.mesh().numTriangles(), 8);
    QCOMPARE(redGreen.mesh().segments.size(), size_t{8});
    QVERIFY(verifyTopology(redGreen.mesh(), unitSquare()).ok());
    QCOMPARE(minAngleOf(redGreen.mesh()), 45.0);  // all similar to the input's
  }

  void rivaraKeepsHalfTheSmallestAngle_data() {
    QTest::addColumn<QString>("sample");
    QTest::addColumn<QString>("mark");
    QTest::newRow("plate quality") << "plate_with_holes.poly"
                                   << "quality<0.95";
    QTest::newRow("plate box") << "plate_with_holes.poly"
                               << "box:1.5,0.5,2.5,1.5";
    QTest::newRow("naca quality") << "naca0012.poly"
                                  << "quality<0.9";
    QTest::newRow("slit angle") << "narrow_slit.poly"
                                << "angle<40";
  }
  void rivaraKeepsHalfTheSmallestAngle() {
    QFETCH(QString, sample);
    QFETCH(QString, mark);
    const Sample s = meshed(qPrintable(sample));
    const double inputAngle = minAngleOf(s.mesh);
    const auto lengths = segmentLengths(s.mesh);
    const MarkRule rule = parseMarkRule(mark.toStdString());
    MeshRefiner refiner(s.mesh);
    for (int pass = 0; pass < 3; ++pass) {
      const std::vector<char> marks = applyMarkRule(refiner.mesh(), rule);
      const RefineReport r = refiner.refine(marks, RefineMethod::Rivara);
      QVERIFY(r.marked > 0);
      QVERIFY(r.split >= r.marked);
      QVERIFY(r.trianglesAfter >= r.trianglesBefore + r.marked);
      const QString problem = problemOf(refiner.mesh(), *s.domain, lengths);
      QVERIFY2(problem.isEmpty(), qPrintable(problem));
      QVERIFY2(
          minAngleOf(refiner.mesh()) >= 0.5 * inputAngle - 1e-9,
          qPrintable(QString("%1 < half of %2").arg(minAngleOf(refiner.mesh())).arg(inputAngle)));
    }
  }

  void repeatedRedGreenDoesNotDegrade_data() { rivaraKeepsHalfTheSmallestAngle_data(); }
  void repeatedRedGreenDoesNotDegrade() {
    QFETCH(QString, sample);
    QFETCH(QString, mark);
    const Sample s = meshed(qPrintable(sample));
    const double bound = redGreenBound(s.mesh);
    const auto lengths = segmentLengths(s.mesh);
    const MarkRule rule = parseMarkRule(mark.toStdString());
    MeshRefiner refiner(s.mesh);
    int glued = 0;
    for (int pass = 0; pass < 3; ++pass) {
      const RefineReport r =
          refiner.refine(applyMarkRule(refiner.mesh(), rule), RefineMethod::RedGreen);
      glued += r.glued;
      const QString problem = problemOf(refiner.mesh(), *s.domain, lengths);
      QVERIFY2(problem.isEmpty(), qPrintable(problem));
      QVERIFY2(
          minAngleOf(refiner.mesh()) >= bound - 1e-9,
          qPrintable(
              QString("pass %1: %2 < %3").arg(pass).arg(minAngleOf(refiner.mesh())).arg(bound)));
    }
    QVERIFY(glued > 0);  // the green pairs were glued back, not split again
  }

  void markingRules() {
    const TriMesh mesh = twoTriangles();
    QCOMPARE(applyMarkRule(mesh, parseMarkRule("box:0.5,0,1,0.5")), (std::vector<char>{1, 0}));
    QCOMPARE(applyMarkRule(mesh, parseMarkRule("ids:1")), (std::vector<char>{0, 1}));
    QCOMPARE(applyMarkRule(mesh, parseMarkRule("quality<0.9")), (std::vector<char>{1, 1}));
    QCOMPARE(applyMarkRule(mesh, parseMarkRule("angle<45")), (std::vector<char>{0, 0}));
    for (const char* bad :
         {"quality<abc", "quality<2", "box:1,2,3", "box:1,1,0,0", "ids:1.5", "angle<", "bogus"})
      QVERIFY_THROWS_EXCEPTION(std::invalid_argument, parseMarkRule(bad));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, applyMarkRule(mesh, parseMarkRule("ids:2")));
    MeshRefiner refiner(mesh);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, refiner.refine({1}, RefineMethod::Rivara));
  }

  void commandLine() {
    QTemporaryDir dir;
    const QString meshFile = dir.filePath("plate.fmproj"), out = dir.filePath("refined.fmproj");
    QCOMPARE(
        test::runCli({"mesh", FRONTMESH_SAMPLES "/plate_with_holes.poly", "-o", meshFile}).exitCode,
        0);
    const test::CliRun run = test::runCli({"refine", meshFile, "-o", out, "--method", "red-green",
                                           "--mark", "quality<0.9", "--times", "2", "--stats"});
    QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    const QJsonObject stats = QJsonDocument::fromJson(run.out.toUtf8()).object();
    QCOMPARE(stats["passes"].toArray().size(), 2);
    QVERIFY(stats["triangles"].toInt() > stats["triangles_before"].toInt());
    const Project refined = readFile(out.toStdString());
    QCOMPARE(refined.mesh->numTriangles(), stats["triangles"].toInt());

    const test::CliRun box =
        test::runCli({"refine", meshFile, "-o", out, "--mark", "box:0,0,0.5,0.5", "--stats"});
    QVERIFY2(box.exitCode == 0, qPrintable(box.err));
    QCOMPARE(QJsonDocument::fromJson(box.out.toUtf8()).object()["method"].toString(),
             QString("rivara"));

    for (const QStringList& bad : {QStringList{"--method", "green", "--mark", "quality<0.5"},
                                   QStringList{"--mark", "box:1,2"}, QStringList{}}) {
      const test::CliRun u = test::runCli(QStringList{"refine", meshFile, "-o", out} + bad);
      QVERIFY2(u.exitCode == 2, qPrintable(bad.join(' ') + ": " + u.err));
      QVERIFY(!u.err.isEmpty());
    }
    const test::CliRun missing =
        test::runCli({"refine", meshFile, "-o", out, "--mark", "ids:99999999"});
    QCOMPARE(missing.exitCode, 1);
    QVERIFY(missing.err.contains("99999999"));
  }
};

QTEST_APPLESS_MAIN(TestRefine)
#include "test_refine.moc"
