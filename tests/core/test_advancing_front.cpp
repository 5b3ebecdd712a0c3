#include <QTest>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "core/domain/domain_topology.h"
#include "core/front/advancing_front.h"
#include "core/io/file_io.h"
#include "core/io/step_trace.h"
#include "core/mesh/verify_topology.h"
#include "core/pipeline/mesh_pipeline.h"
#include "core/quality/triangle_quality.h"
#include "support/mesh_checks.h"
#include "support/test_domains.h"

using namespace fm;
using fm::test::squareMinusCircle;

Q_DECLARE_METATYPE(std::vector<fm::Vec2>)
Q_DECLARE_METATYPE(std::vector<fm::AdvancingFront::SeedEdge>)

namespace {

struct Run {
  TriMesh mesh;
  RunOutcome outcome;
  int fallbackSteps = 0;
};

Run runFront(const Domain& domain, double h, bool record = false) {
  const DomainTopology topology = analyseTopology(domain);
  AdvancingFront af(domain, topology, std::make_shared<UniformSizeField>(h));
  af.setRecording(record);
  Run run;
  run.outcome = runToEnd(af);
  run.fallbackSteps = af.fallbackSteps();
  run.mesh = af.takeMesh();
  return run;
}

double meanRadiusRatio(const TriMesh& mesh) {
  double sum = 0;
  for (const Triangle& t : mesh.triangles)
    sum += radiusRatio(mesh.point(t[0]), mesh.point(t[1]), mesh.point(t[2]));
  return sum / mesh.numTriangles();
}

std::vector<AdvancingFront::SeedEdge> loop(int first, int count) {
  std::vector<AdvancingFront::SeedEdge> edges;
  for (int i = 0; i < count; ++i) edges.push_back({{first + i, first + (i + 1) % count}, 0});
  return edges;
}

}  // namespace

class TestAdvancingFront : public QObject {
  Q_OBJECT

 private slots:
  void squareMinusCircleIsConformingAndEquilateral() {
    const Domain domain = squareMinusCircle(0.02);
    const Run run = runFront(domain, 0.02);
    QVERIFY(run.outcome.ok());
    const std::string problem =
        testing::checkBoundaryConformingMesh(run.mesh, domain, analyseTopology(domain));
    QVERIFY2(problem.empty(), problem.c_str());
    QVERIFY2(verifyTopology(run.mesh, domain).ok(),
             verifyTopology(run.mesh, domain).summary().c_str());
    // Close to the equilateral count: area / (sqrt(3)/4 h^2).
    const double expected = (1 - std::numbers::pi * 0.0625) / (0.4330127 * 0.02 * 0.02);
    QVERIFY2(std::abs(run.mesh.numTriangles() - expected) < 0.1 * expected,
             qPrintable(QString("%1 triangles").arg(run.mesh.numTriangles())));
    QVERIFY(meanRadiusRatio(run.mesh) > 0.97);
    QCOMPARE(run.mesh.segments.size(), domain.segments.size());
    QCOMPARE(run.outcome.steps, static_cast<std::int64_t>(run.mesh.numTriangles()));
    // The neighbour table built step by step is the one buildAdjacency derives.
    TriMesh rebuilt = run.mesh;
    rebuilt.buildAdjacency();
    QCOMPARE(run.mesh.neighbours, rebuilt.neighbours);
    QCOMPARE(run.mesh.constrainedEdges, rebuilt.constrainedEdges);
  }

  void recordingDoesNotChangeTheMesh() {
    const Domain domain = squareMinusCircle(0.05);
    const Run batch = runFront(domain, 0.05, false);
    const Run recorded = runFront(domain, 0.05, true);
    QCOMPARE(batch.mesh.triangles, recorded.mesh.triangles);
    QCOMPARE(batch.mesh.points, recorded.mesh.points);
  }

  void recordsAreFilledOnlyWhenAsked() {
    const Domain domain = squareMinusCircle(0.1);
    const DomainTopology topology = analyseTopology(domain);
    AdvancingFront af(domain, topology, std::make_shared<UniformSizeField>(0.1));
    StepEvent batch = af.step();
    QVERIFY(std::holds_alternative<FrontStep>(batch));
    QVERIFY(std::get<FrontStep>(batch).candidates.empty());
    QVERIFY(std::get<FrontStep>(batch).radii.empty());
    QCOMPARE(std::get<FrontStep>(batch).triangleId, 0);
    af.setRecording(true);
    while (!af.done()) {
      const StepEvent event = af.step();
      const FrontStep* s = std::get_if<FrontStep>(&event);
      QVERIFY(s);
      QVERIFY(!s->radii.empty());
      int accepted = 0;
      for (const Candidate& c : s->candidates)
        if (c.verdict == Verdict::Accepted) {
          ++accepted;
          QCOMPARE(c.vertex, s->newVertex ? -1 : s->chosen);
        }
      QCOMPARE(accepted, 1);
      QCOMPARE(s->removed.front(), s->base);
      QCOMPARE(static_cast<int>(s->removed.size() + s->added.size()), 3);
      QCOMPARE(s->triangle[2], s->chosen);
      QCOMPARE(s->frontSize, static_cast<std::int64_t>(af.front().size()));
    }
    QVERIFY(af.front().empty());
  }

  void isolatedVerticesAndConstraintsAreKept() {
    Domain domain;
    domain.addLoop({Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)}, 1);
    const int a = domain.addVertex(Vec2(0.3, 0.3));
    const int b = domain.addVertex(Vec2(0.7, 0.6));
    domain.addSegment(a, b, 5);
    domain.addVertex(Vec2(0.25, 0.75));
    domain.addVertex(Vec2(0.8, 0.2));
    const DomainTopology topology = analyseTopology(domain);
    QCOMPARE(topology.isolatedVertices.size(), size_t(2));
    AdvancingFront af(domain, topology, std::make_shared<UniformSizeField>(0.1));
    QVERIFY(runToEnd(af).ok());
    QVERIFY(af.freeVertices().empty());
    const TriMesh mesh = af.takeMesh();
    TriMesh rebuilt = mesh;
    rebuilt.buildAdjacency();
    QCOMPARE(mesh.neighbours, rebuilt.neighbours);
    QCOMPARE(mesh.constrainedEdges, rebuilt.constrainedEdges);
    const std::string problem = testing::checkBoundaryConformingMesh(mesh, domain, topology);
    QVERIFY2(problem.empty(), problem.c_str());
    QVERIFY2(verifyTopology(mesh, domain).ok(), verifyTopology(mesh, domain).summary().c_str());
    bool constraintKept = false;
    for (const Segment& s : mesh.segments) constraintKept = constraintKept || s.marker == 5;
    QVERIFY(constraintKept);
  }

  void fallbackDecidesWhenTheBallIsDefeated() {
    // A sliver region: base A(0,0)->B(1,0) is the shortest edge, Opt lies beyond the long top
    // edge, and the only other nodes are 100 sizes away: every ball radius fails.
    std::vector<Vec2> points = {Vec2(0, 0), Vec2(1, 0), Vec2(100, 0), Vec2(-100, 0.6)};
    std::vector<AdvancingFront::SeedEdge> edges = loop(0, 4);
    AdvancingFront af(points, edges, {}, {}, std::make_shared<UniformSizeField>(1.0));
    af.setRecording(true);
    const StepEvent first = af.step();
    const FrontStep* s = std::get_if<FrontStep>(&first);
    QVERIFY(s);
    QVERIFY(s->fallback);
    QCOMPARE(s->base, DirectedEdge(0, 1));
    QCOMPARE(s->chosen, 3);
    QCOMPARE(static_cast<int>(s->radii.size()), FrontOptions{}.maxBallDoublings + 1);
    QCOMPARE(s->candidates.front().verdict, Verdict::CrossesFront);  // Opt
    QVERIFY(runToEnd(af).ok());
    QVERIFY(af.fallbackSteps() >= 1);
    QCOMPARE(af.mesh().numTriangles(), 2);
    QCOMPARE(af.mesh().area(), 0.5 * 100 * 0.6);
  }

  void brokenFrontsAreErrorEvents_data() {
    QTest::addColumn<std::vector<Vec2>>("points");
    QTest::addColumn<std::vector<AdvancingFront::SeedEdge>>("edges");
    // The kind expected (-1: any that a run finds, not the start) and the vertices named.
    QTest::addColumn<int>("kind");
    QTest::addColumn<std::vector<int>>("vertices");
    const int invalidFront = static_cast<int>(OperationError::Kind::InvalidFront);
    const std::vector<Vec2> square = {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)};
    QTest::newRow("open chain") << square
                                << std::vector<AdvancingFront::SeedEdge>{{{0, 1}, 0}, {{1, 2}, 0}}
                                << invalidFront << std::vector<int>{0};
    QTest::newRow("clockwise") << square
                               << std::vector<AdvancingFront::SeedEdge>{{{1, 0}, 0},
                                                                        {{2, 1}, 0},
                                                                        {{3, 2}, 0},
                                                                        {{0, 3}, 0}}
                               << invalidFront << std::vector<int>{};
    QTest::newRow("bow tie") << std::vector<Vec2>{Vec2(0, 0), Vec2(1, 1), Vec2(1, 0), Vec2(0, 1)}
                             << loop(0, 4) << invalidFront << std::vector<int>{};
    QTest::newRow("edge twice") << square
                                << std::vector<AdvancingFront::SeedEdge>{{{0, 1}, 0}, {{1, 2}, 0},
                                                                         {{2, 0}, 0}, {{0, 1}, 0},
                                                                         {{1, 2}, 0}, {{2, 0}, 0}}
                                << invalidFront << std::vector<int>{0, 1};
    QTest::newRow("bad vertex") << square
                                << std::vector<AdvancingFront::SeedEdge>{{{0, 1}, 0},
                                                                         {{1, 7}, 0},
                                                                         {{7, 0}, 0}}
                                << invalidFront << std::vector<int>{1, 7};
    std::vector<Vec2> overlapping = {Vec2(0, 0), Vec2(2, 0), Vec2(2, 2), Vec2(0, 2),
                                     Vec2(1, 1), Vec2(3, 1), Vec2(3, 3), Vec2(1, 3)};
    std::vector<AdvancingFront::SeedEdge> both = loop(0, 4);
    for (const auto& e : loop(4, 4)) both.push_back(e);
    QTest::newRow("crossing loops") << overlapping << both << -1 << std::vector<int>{};
  }
  void brokenFrontsAreErrorEvents() {
    QFETCH(std::vector<Vec2>, points);
    QFETCH(std::vector<AdvancingFront::SeedEdge>, edges);
    QFETCH(int, kind);
    QFETCH(std::vector<int>, vertices);
    AdvancingFront af(points, edges, {}, {}, std::make_shared<UniformSizeField>(0.25));
    const RunOutcome outcome = runToEnd(af);
    QCOMPARE(outcome.status, RunOutcome::Status::Failed);
    QVERIFY(outcome.error);
    if (kind >= 0) {
      QCOMPARE(static_cast<int>(outcome.error->kind), kind);
      QCOMPARE(outcome.error->vertices, vertices);
    } else {
      QVERIFY2(outcome.error->kind != OperationError::Kind::InvalidFront &&
                   outcome.error->kind != OperationError::Kind::InvalidOptions,
               outcome.error->message.c_str());
    }
    QVERIFY(af.done());
    QVERIFY(af.failed());
  }

  void goldenTraceOfTheFirst50Steps() {
    const std::string sample = std::string(FRONTMESH_TEST_DATA) + "/af_golden_plate.poly";
    const std::string golden = std::string(FRONTMESH_TEST_DATA) + "/af_golden_plate.trace.jsonl";
    const Project project = readFile(sample);
    const DomainTopology topology = analyseTopology(project.domain);
    AdvancingFront af(project.domain, topology, std::make_shared<UniformSizeField>(0.1));
    af.setRecording(true);
    std::vector<FrontStep> steps;
    for (int i = 0; i < 50 && !af.done(); ++i) {
      StepEvent event = af.step();
      QVERIFY(std::holds_alternative<FrontStep>(event));
      steps.push_back(std::get<FrontStep>(std::move(event)));
    }
    QCOMPARE(steps.size(), size_t(50));
    if (!std::filesystem::exists(golden) || std::getenv("FRONTMESH_UPDATE_GOLDEN")) {
      std::ofstream out(golden);
      StepTraceWriter writer(out);
      std::vector<Vec2> points;
      for (const DomainVertex& v : project.domain.vertices) points.push_back(v.position);
      std::vector<DirectedEdge> front;
      for (const auto& be : topology.boundaryEdges) front.push_back(be.edge);
      writer.writeHeader(points, front);
      for (const FrontStep& s : steps) writer.write(s);
      QFAIL("golden trace written; inspect and commit it, then rerun");
    }
    const StepTrace expected = readStepTrace(golden);
    QCOMPARE(expected.steps.size(), size_t(50));
    for (size_t i = 0; i < steps.size(); ++i) {
      const FrontStep& got = steps[i];
      const FrontStep& want = expected.steps[i];
      const QString where = QString("step %1").arg(i);
      QVERIFY2(got.base == want.base, qPrintable(where));
      QVERIFY2(got.chosen == want.chosen && got.newVertex == want.newVertex, qPrintable(where));
      QVERIFY2(got.triangle == want.triangle, qPrintable(where));
      QVERIFY2(got.removed == want.removed && got.added == want.added, qPrintable(where));
      QVERIFY2((got.apex - want.apex).norm() < 1e-12, qPrintable(where));
      QVERIFY2((got.opt - want.opt).norm() < 1e-12, qPrintable(where));
      QVERIFY2(got.radii.size() == want.radii.size(), qPrintable(where));
      QVERIFY2(got.candidates.size() == want.candidates.size(), qPrintable(where));
      for (size_t c = 0; c < got.candidates.size(); ++c) {
        QVERIFY2(got.candidates[c].vertex == want.candidates[c].vertex, qPrintable(where));
        QVERIFY2(got.candidates[c].verdict == want.candidates[c].verdict, qPrintable(where));
        QVERIFY2(std::abs(got.candidates[c].score - want.candidates[c].score) < 1e-12,
                 qPrintable(where));
      }
    }
  }

  void gradedAirfoilGradesSmoothly() {
    // The NACA sample: airfoil edges ~100x shorter than the far field's. Across every interior
    // edge the two triangles' areas stay within a small factor of each other.
    const std::string path = std::string(FRONTMESH_SAMPLES) + "/naca0012.poly";
    if (!std::filesystem::exists(path)) QSKIP("no NACA sample");
    const Project project = readFile(path);
    MeshOptions options;
    options.cleanup = false;
    const MeshResult result = meshDomain(project.domain, options);
    QVERIFY(result.ok());
    const TriMesh& mesh = result.mesh;
    auto area = [&](int t) {
      const Triangle& tri = mesh.triangle(t);
      return signedArea(mesh.point(tri[0]), mesh.point(tri[1]), mesh.point(tri[2]));
    };
    std::vector<double> ratios;
    for (int t = 0; t < mesh.numTriangles(); ++t)
      for (int k = 0; k < 3; ++k)
        if (const int u = mesh.neighbours[static_cast<size_t>(t)][static_cast<size_t>(k)]; u > t)
          ratios.push_back(std::max(area(t), area(u)) / std::min(area(t), area(u)));
    std::sort(ratios.begin(), ratios.end());
    const double p99 = ratios[ratios.size() * 99 / 100];
    QVERIFY2(p99 < 3.0, qPrintable(QString("99th percentile area ratio %1").arg(p99)));
    QVERIFY2(ratios.back() < 20.0, qPrintable(QString("largest area ratio %1").arg(ratios.back())));
    QVERIFY(meanRadiusRatio(mesh) > 0.9);
    // The sizes span the airfoil's spacing up to the far field's.
    double smallest = 1e300, largest = 0;
    for (int t = 0; t < mesh.numTriangles(); ++t) {
      smallest = std::min(smallest, area(t));
      largest = std::max(largest, area(t));
    }
    QVERIFY(largest / smallest > 1e3);
  }

  void everySampleMeshes_data() {
    QTest::addColumn<QString>("path");
    int rows = 0;
    if (std::filesystem::exists(FRONTMESH_SAMPLES))
      for (const auto& entry : std::filesystem::directory_iterator(FRONTMESH_SAMPLES))
        if (entry.path().extension() == ".poly") {
          QTest::newRow(entry.path().filename().string().c_str())
              << QString::fromStdString(entry.path().string());
          ++rows;
        }
    if (rows == 0) QTest::newRow("no samples") << QString();
  }
  void everySampleMeshes() {
    QFETCH(QString, path);
    if (path.isEmpty()) QSKIP("samples/ has no .poly files yet");
    const Project project = readFile(path.toStdString());
    MeshOptions options;
    options.cleanup = false;
    const MeshResult result = meshDomain(project.domain, options);
    QVERIFY2(result.ok(), result.error ? result.error->message.c_str() : "invalid domain");
    const std::string problem = testing::checkBoundaryConformingMesh(
        result.mesh, *result.meshedDomain, analyseTopology(*result.meshedDomain));
    QVERIFY2(problem.empty(), problem.c_str());
    const TopologyReport report = verifyTopology(result.mesh, project.domain);
    QVERIFY2(report.ok(), report.summary().c_str());
  }
};

QTEST_APPLESS_MAIN(TestAdvancingFront)
#include "test_advancing_front.moc"
