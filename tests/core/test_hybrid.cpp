// The front-Delaunay hybrid (seed 002, `--algorithm hybrid`) and its size field as the front's
// (`--size hybrid`): convergence on every sample in a bounded number of rounds, conformity, the
// size field's smoothness (a discrete maximum principle and a bounded neighbour ratio), pinned
// counts on a small square, the steps and their snapshots, the error when it cannot converge,
// and the command line.
#include <QDir>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <cmath>
#include <memory>

#include "core/domain/domain_topology.h"
#include "core/hybrid/hybrid_mesher.h"
#include "core/hybrid/mesh_size_field.h"
#include "core/io/file_io.h"
#include "core/mesh/verify_topology.h"
#include "core/pipeline/mesh_pipeline.h"
#include "support/cli_run.h"
#include "support/random_domain_families.h"
#include "support/test_domains.h"

using namespace fm;

namespace {

QStringList samplePaths() {
  QStringList paths;
  for (const QString& name : QDir(FRONTMESH_SAMPLES).entryList({"*.poly"}, QDir::Files))
    paths << QString(FRONTMESH_SAMPLES) + "/" + name;
  return paths;
}

HybridMesher hybridOf(const Domain& domain, const HybridOptions& options = {}) {
  auto shared = std::make_shared<const Domain>(domain);
  return HybridMesher(shared, std::make_shared<const DomainTopology>(analyseTopology(*shared)),
                      options);
}

// The largest ratio of the sizes at the two ends of a mesh edge between inner nodes (both
// inner), or between an inner node and a boundary node (!bothInner).
double neighbourRatio(const TriMesh& mesh, const std::vector<double>& sizes,
                      const std::vector<char>& boundary, bool bothInner) {
  double worst = 1.0;
  for (const Triangle& t : mesh.triangles)
    for (int i = 0; i < 3; ++i) {
      const int a = t[i], b = t[(i + 1) % 3];
      const int onBoundary = boundary[static_cast<size_t>(a)] + boundary[static_cast<size_t>(b)];
      if (onBoundary != (bothInner ? 0 : 1)) continue;
      const double sa = sizes[static_cast<size_t>(a)], sb = sizes[static_cast<size_t>(b)];
      worst = std::max(worst, std::max(sa, sb) / std::min(sa, sb));
    }
  return worst;
}

}  // namespace

class TestHybrid : public QObject {
  Q_OBJECT

 private slots:
  void convergesOnEverySample() {
    const QStringList paths = samplePaths();
    QVERIFY(paths.size() >= 10);
    for (const QString& path : paths) {
      const Project project = readFile(path.toStdString());
      MeshOptions options;
      options.algorithm = Algorithm::Hybrid;
      const MeshResult result = meshDomain(project.domain, options);
      QVERIFY2(result.ok(), qPrintable(path + ": " +
                                       QString::fromStdString(result.error ? result.error->message
                                                                           : std::string())));
      QVERIFY(result.hybrid.has_value());
      QVERIFY2(result.hybrid->converged, qPrintable(path));
      QVERIFY2(result.hybrid->rounds >= 2 && result.hybrid->rounds <= 40,
               qPrintable(path + ": " + QString::number(result.hybrid->rounds) + " rounds"));
      QVERIFY(result.hybrid->centroids > 0);
      const TopologyReport report = verifyTopology(result.mesh, *result.meshedDomain);
      QVERIFY2(report.ok(), qPrintable(path + ": " + QString::fromStdString(report.summary())));
      // The boundary keeps the input's points: the centroids all lie inside.
      QCOMPARE(result.mesh.numPoints(),
               static_cast<int>(project.domain.vertices.size() + result.hybrid->centroids));
    }
  }

  void theSizeFieldIsSmooth() {
    for (const QString& path : samplePaths()) {
      const Project project = readFile(path.toStdString());
      HybridMesher hybrid = hybridOf(project.domain);
      QVERIFY(runToEnd(hybrid).ok());
      const TriMesh& mesh = hybrid.mesh();
      const std::vector<double>& sizes = hybrid.sizes();
      QCOMPARE(sizes.size(), mesh.points.size());
      std::vector<char> boundary(sizes.size(), 0);
      double low = INFINITY, high = 0;
      for (const Segment& s : mesh.segments)
        for (int v : {s.a, s.b}) boundary[static_cast<size_t>(v)] = 1;
      for (size_t v = 0; v < sizes.size(); ++v)
        if (boundary[v]) low = std::min(low, sizes[v]), high = std::max(high, sizes[v]);
      // A discrete harmonic function takes its extremes on the boundary.
      for (size_t v = 0; v < sizes.size(); ++v)
        QVERIFY2(sizes[v] >= low * (1 - 1e-9) && sizes[v] <= high * (1 + 1e-9),
                 qPrintable(path + ": size " + QString::number(sizes[v])));
      const double ratio = neighbourRatio(mesh, sizes, boundary, true);
      const double toBoundary = neighbourRatio(mesh, sizes, boundary, false);
      // Where the boundary's sizes grade smoothly, inner neighbours differ by a few percent. The
      // boundary's own jumps (gigo_tiny_edge's segments differ 250 times, naca0012's double at
      // the trailing edge) reach inside damped; at the airfoil's trailing edge, a tip where a
      // harmonic function's gradient is singular, inner neighbours differ up to 2.2 times and an
      // inner node is up to 14 times its boundary neighbour (measured).
      double boundaryRatio = 1.0;
      for (const Segment& s : mesh.segments) {
        const double sa = sizes[static_cast<size_t>(s.a)], sb = sizes[static_cast<size_t>(s.b)];
        boundaryRatio = std::max(boundaryRatio, std::max(sa, sb) / std::min(sa, sb));
      }
      const double bound = boundaryRatio > 1.5 ? 2.5 : 1.3;
      QVERIFY2(ratio < bound, qPrintable(path + ": neighbour ratio " + QString::number(ratio)));
      const double boundBoundary = boundaryRatio > 1.5 ? 16.0 : 1.5;
      QVERIFY2(toBoundary < boundBoundary,
               qPrintable(path + ": ratio to the boundary " + QString::number(toBoundary)));
    }
  }

  // The unit square with 8 points a side: every boundary node's size is 1/8.
  void pinnedCountsOnASquare() {
    Domain domain;
    domain.addLoop(test::unitSquareLoop(8), 1);
    HybridMesher hybrid = hybridOf(domain);
    const RunOutcome outcome = runToEnd(hybrid);
    QVERIFY(outcome.ok());
    const HybridReport& r = hybrid.report();
    QVERIFY(r.converged);
    QCOMPARE(r.rounds, 6);
    QCOMPARE(r.centroids, std::int64_t{42});
    QCOMPARE(hybrid.mesh().numTriangles(), 114);
    QCOMPARE(hybrid.mesh().numPoints(), 74);
    for (size_t v = 0; v < 32; ++v) QCOMPARE(hybrid.sizes()[v], 0.125);
    QVERIFY(verifyTopology(hybrid.mesh(), domain).ok());
  }

  void stepsAndSnapshots() {
    const Domain domain = test::squareMinusCircle(0.1);
    HybridMesher hybrid = hybridOf(domain);
    hybrid.setRecording(true);
    int insertions = 0, moves = 0, flips = 0, recoveries = 0;
    std::unique_ptr<Operation> snapshot;
    std::vector<StepEvent> afterSnapshot;
    while (!hybrid.done()) {
      const StepEvent event = hybrid.step();
      QVERIFY(!std::holds_alternative<OperationError>(event));
      if (const auto* insertion = std::get_if<InsertionStep>(&event)) {
        if (insertion->reason == InsertionStep::Reason::TooLarge) {
          ++insertions;
          QCOMPARE(insertion->fan.size(), size_t{3});
          QCOMPARE(insertion->trianglesAdded.size(), size_t{3});
          if (!snapshot && insertions == 20) snapshot = hybrid.clone();
        }
      }
      if (std::holds_alternative<VertexMove>(event)) ++moves;
      if (std::holds_alternative<EdgeFlip>(event)) ++flips;
      if (std::holds_alternative<SegmentRecovery>(event)) ++recoveries;
      if (snapshot && afterSnapshot.size() < 50) afterSnapshot.push_back(event);
    }
    QCOMPARE(insertions, static_cast<int>(hybrid.report().centroids));
    QCOMPARE(flips, static_cast<int>(hybrid.report().flips));
    QVERIFY(moves > 0);
    QVERIFY(recoveries > 0);
    // The snapshot takes the same steps, and ends on the same mesh.
    QVERIFY(snapshot);
    afterSnapshot.erase(afterSnapshot.begin());  // the step that made the snapshot
    for (const StepEvent& expected : afterSnapshot) {
      const StepEvent event = snapshot->step();
      QCOMPARE(event.index(), expected.index());
      if (const auto* a = std::get_if<InsertionStep>(&event))
        QCOMPARE(a->vertex, std::get<InsertionStep>(expected).vertex);
    }
    QVERIFY(runToEnd(*snapshot).ok());
    QCOMPARE(snapshot->mesh().triangles, hybrid.mesh().triangles);
  }

  // Each step names its phase: the triangulation's steps first, then rounds of centroids, sweeps
  // and flips in that order; a centroid is an Insert step, a sweep's move a Smooth one, a flip a
  // Reconnect one.
  void eachStepNamesItsPhase() {
    Domain domain;
    domain.addLoop(test::unitSquareLoop(8), 1);
    HybridMesher hybrid = hybridOf(domain);
    using Phase = HybridMesher::Phase;
    QCOMPARE(hybrid.lastStepPhase(), Phase::Triangulate);
    Phase previous = Phase::Triangulate;
    int rounds = 0, sweeps = 0;
    while (!hybrid.done()) {
      const StepEvent event = hybrid.step();
      const Phase phase = hybrid.lastStepPhase();
      if (const auto* insertion = std::get_if<InsertionStep>(&event))
        QCOMPARE(phase, insertion->reason == InsertionStep::Reason::TooLarge ? Phase::Insert
                                                                             : Phase::Triangulate);
      if (std::holds_alternative<VertexMove>(event)) QCOMPARE(phase, Phase::Smooth);
      if (std::holds_alternative<EdgeFlip>(event)) QCOMPARE(phase, Phase::Reconnect);
      if (phase == Phase::Smooth) {
        QVERIFY(hybrid.sweep() >= 1 && hybrid.sweep() <= HybridOptions{}.sweepsPerRound);
        ++sweeps;
      }
      if (phase != previous) {
        // Forward through a round (a round with nothing too large starts with its sweeps), or
        // from the triangulation or a round's reconnection to the next round.
        const bool newRound = previous == Phase::Triangulate || previous == Phase::Reconnect;
        QVERIFY(newRound ? phase == Phase::Insert || phase == Phase::Smooth
                         : static_cast<int>(phase) == static_cast<int>(previous) + 1);
        if (newRound) ++rounds;
      }
      previous = phase;
    }
    QCOMPARE(rounds, hybrid.report().rounds);
    QCOMPARE(sweeps, hybrid.report().rounds * HybridOptions{}.sweepsPerRound);
  }

  void convergesOnAStronglyGradedWedge() {
    // The stress suite's graded seed 866 (a wedge whose boundary spacing shrinks 1000:1): its last
    // centroids go in one a round along the narrow end, so it takes more than 100 rounds.
    const testing::RandomDomain drawn = testing::familyDomain(testing::DomainFamily::Graded, 866);
    MeshOptions options;
    options.algorithm = Algorithm::Hybrid;
    const MeshResult result = meshDomain(drawn.domain, options);
    QVERIFY2(result.ok(), result.error ? result.error->message.c_str() : "");
    QVERIFY(result.hybrid && result.hybrid->converged);
    QVERIFY2(result.hybrid->rounds > 100, qPrintable(QString::number(result.hybrid->rounds)));
    QVERIFY(verifyTopology(result.mesh, drawn.domain).ok());
  }

  void stopsWithAnErrorWhenRoundsRunOut() {
    const Domain domain = test::squareMinusCircle(0.1);
    HybridOptions options;
    options.maxRounds = 2;
    HybridMesher hybrid = hybridOf(domain, options);
    const RunOutcome outcome = runToEnd(hybrid);
    QCOMPARE(outcome.status, RunOutcome::Status::Failed);
    QVERIFY(outcome.error);
    QCOMPARE(outcome.error->kind, OperationError::Kind::NotConverged);
    QVERIFY(outcome.error->message.find("2 rounds") != std::string::npos);
    // What it made is still a conforming mesh.
    QVERIFY(verifyTopology(hybrid.mesh(), domain).ok());
  }

  void theFrontOnTheHybridSize() {
    const Project project = readFile(FRONTMESH_SAMPLES "/plate_with_holes.poly");
    MeshOptions options;
    options.size.hybrid = true;
    const MeshResult front = meshDomain(project.domain, options);
    QVERIFY(front.ok());
    QVERIFY(verifyTopology(front.mesh, *front.meshedDomain).ok());
    options.size.hybrid = false;
    const MeshResult automatic = meshDomain(project.domain, options);
    QVERIFY(automatic.ok());
    // Both grade from the same boundary sizes: counts within a quarter of each other.
    const double ratio =
        static_cast<double>(front.mesh.numTriangles()) / automatic.mesh.numTriangles();
    QVERIFY2(ratio > 0.75 && ratio < 1.25, qPrintable(QString::number(ratio)));

    // The field interpolates the hybrid's nodal sizes.
    HybridMesher hybrid = hybridOf(project.domain);
    QVERIFY(runToEnd(hybrid).ok());
    const MeshSizeField field(hybrid.mesh(), hybrid.sizes());
    for (int v = 0; v < hybrid.mesh().numPoints(); v += 7)
      QVERIFY(std::abs(field.size(hybrid.mesh().point(v)) - hybrid.sizes()[size_t(v)]) <
              1e-9 * hybrid.sizes()[size_t(v)]);
    QVERIFY(field.minSize(hybrid.mesh().bounds()) <= field.maxSize());
    QVERIFY(field.size(Vec2(1e6, 1e6)) > 0);  // far outside: the nearest triangle's value
  }

  void commandLine() {
    QTemporaryDir dir;
    const QString out = dir.filePath("hybrid.msh");
    const test::CliRun run = test::runCli({"mesh", FRONTMESH_SAMPLES "/naca0012.poly", "-o", out,
                                           "--algorithm", "hybrid", "--stats"});
    QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    const QJsonObject stats = QJsonDocument::fromJson(run.out.toUtf8()).object();
    QCOMPARE(stats["algorithm"].toString(), QString("hybrid"));
    QVERIFY(stats["hybrid"].toObject()["converged"].toBool());
    QVERIFY(stats["hybrid"].toObject()["rounds"].toInt() > 1);

    const test::CliRun sized = test::runCli(
        {"mesh", FRONTMESH_SAMPLES "/e_shape.poly", "-o", out, "--size", "hybrid", "--stats"});
    QVERIFY2(sized.exitCode == 0, qPrintable(sized.err));
    QCOMPARE(QJsonDocument::fromJson(sized.out.toUtf8()).object()["size"].toString(),
             QString("hybrid"));

    const test::CliRun refused = test::runCli({"mesh", FRONTMESH_SAMPLES "/e_shape.poly", "-o", out,
                                               "--size", "hybrid", "--algorithm", "ruppert"});
    QCOMPARE(refused.exitCode, 2);
    QVERIFY(refused.err.contains("--size hybrid"));
  }
};

QTEST_APPLESS_MAIN(TestHybrid)
#include "test_hybrid.moc"
