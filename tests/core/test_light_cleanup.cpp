#include <QTest>

#include "core/improve/light_cleanup.h"
#include "support/test_meshes.h"

using namespace fm;

#define VERIFY_IMPROVED(mesh, domain)                                    \
  do {                                                                   \
    const std::string problem = test::improvedMeshProblem(mesh, domain); \
    QVERIFY2(problem.empty(), problem.c_str());                          \
  } while (false)

class TestLightCleanup : public QObject {
  Q_OBJECT

 private slots:
  void improvesAPerturbedMesh() {
    TriMesh mesh = test::squareWithHole(24);
    test::jitterInterior(mesh, 0.45, 17);
    const Domain domain = test::domainOf(mesh);
    const std::vector<bool> interior = test::interiorVertices(mesh);
    const TriMesh original = mesh;

    const ImproveReport report = lightCleanup(mesh);
    QCOMPARE(report.before.triangles, original.numTriangles());
    QCOMPARE(report.after.triangles, original.numTriangles());
    QVERIFY(report.after.minRadiusRatio > report.before.minRadiusRatio);
    QVERIFY(report.after.meanRadiusRatio > report.before.meanRadiusRatio + 0.02);
    QVERIFY(report.after.belowThreshold < report.before.belowThreshold);
    QVERIFY(report.counts.flips > 0);
    QVERIFY(report.counts.moves > 0);
    QCOMPARE(report.counts.sweeps, std::int64_t(LightCleanupOptions{}.sweeps));
    QCOMPARE(report.after.inverted, 0);
    VERIFY_IMPROVED(mesh, domain);
    for (int v = 0; v < mesh.numPoints(); ++v)
      if (!interior[static_cast<size_t>(v)]) QCOMPARE(mesh.point(v), original.point(v));
  }

  void planFollowsTheOptions() {
    LightCleanupOptions options;
    QCOMPARE(lightCleanupPlan(options).stages.size(), size_t(3));
    options.flips = false;
    QCOMPARE(lightCleanupPlan(options).stages.size(), size_t(1));
    options.sweeps = 0;
    QVERIFY(lightCleanupPlan(options).stages.empty());

    TriMesh mesh = test::structuredRectangle(6, 6);
    test::jitterInterior(mesh, 0.4, 3);
    const auto points = mesh.points;
    const ImproveReport report = lightCleanup(mesh, options);
    QVERIFY(mesh.points == points);
    QCOMPARE(report.steps, std::int64_t(0));
  }

  void cancelsAndReportsProgress() {
    TriMesh mesh = test::structuredRectangle(10, 10);
    test::jitterInterior(mesh, 0.45, 6);
    const auto points = mesh.points;
    CancelToken cancel;
    cancel.cancel();
    const ImproveReport cancelled = lightCleanup(mesh, {}, cancel);
    QCOMPARE(cancelled.steps, std::int64_t(0));
    QVERIFY(mesh.points == points);

    std::vector<double> seen;
    lightCleanup(mesh, {}, {}, [&](double p) { seen.push_back(p); });
    QVERIFY(!seen.empty());
    QVERIFY(std::is_sorted(seen.begin(), seen.end()));
    QCOMPARE(seen.back(), 1.0);
  }

  void stepsThroughTheStagesInOrder() {
    TriMesh mesh = test::structuredRectangle(10, 10);
    test::jitterInterior(mesh, 0.45, 5);
    const Domain domain = test::domainOf(mesh);
    Improvement improvement(mesh, lightCleanupPlan());
    bool sawMoveAfterFlip = false, sawFlip = false;
    int lastStage = 0;
    while (!improvement.done()) {
      QVERIFY(improvement.stageIndex() >= lastStage);
      lastStage = improvement.stageIndex();
      const StepEvent event = improvement.step();
      if (std::holds_alternative<EdgeFlip>(event)) sawFlip = true;
      if (std::holds_alternative<VertexMove>(event) && sawFlip) sawMoveAfterFlip = true;
    }
    QVERIFY(sawMoveAfterFlip);
    QCOMPARE(improvement.progress(), 1.0);
    QCOMPARE(improvement.stageIndex(), 3);
    VERIFY_IMPROVED(improvement.mesh(), domain);
  }

  void reportsEachStage() {
    TriMesh mesh = test::structuredRectangle(12, 12);
    test::jitterInterior(mesh, 0.45, 8);
    const Domain domain = test::domainOf(mesh);
    ImproveOptions plan = lightCleanupPlan();
    plan.reportThreshold = 0.7;
    SmoothingOptions none;
    none.iterations = 0;  // a stage with nothing to do still reports, unchanged
    plan.stages.push_back(none);
    const ImproveReport report = improveMesh(mesh, plan);
    QCOMPARE(report.stages.size(), size_t(4));
    QCOMPARE(report.stages[0].name, std::string("maxmin flips"));
    QCOMPARE(report.stages[1].name, std::string("smart smoothing"));
    QCOMPARE(report.stages[2].name, std::string("maxmin flips"));
    QCOMPARE(report.stages[0].before.meanRadiusRatio, report.before.meanRadiusRatio);
    ImproveCounts sum;
    std::int64_t steps = 0;
    for (size_t i = 0; i < report.stages.size(); ++i) {
      const StageReport& s = report.stages[i];
      if (i > 0) QCOMPARE(s.before.meanRadiusRatio, report.stages[i - 1].after.meanRadiusRatio);
      QCOMPARE(s.after.threshold, 0.7);
      sum += s.counts;
      steps += s.steps;
    }
    QVERIFY(report.stages[0].counts.flips > 0 && report.stages[0].counts.moves == 0);
    QVERIFY(report.stages[1].counts.moves > 0 && report.stages[1].counts.flips == 0);
    QVERIFY(report.stages[1].after.meanRadiusRatio > report.stages[1].before.meanRadiusRatio);
    QCOMPARE(report.stages[3].steps, std::int64_t(0));
    QCOMPARE(report.stages[3].after.meanRadiusRatio, report.stages[3].before.meanRadiusRatio);
    QCOMPARE(sum.moves, report.counts.moves);
    QCOMPARE(sum.flips, report.counts.flips);
    QCOMPARE(steps, report.steps);
    // The last stage's quality is the run's, and it is the mesh's as it is now.
    const QualitySnapshot now = measureQuality(mesh, 0.7);
    QCOMPARE(report.stages.back().after.meanRadiusRatio, now.meanRadiusRatio);
    QCOMPARE(report.after.belowThreshold, now.belowThreshold);
    QCOMPARE(report.after.minAngle, now.minAngle);
    VERIFY_IMPROVED(mesh, domain);
  }

  void reportsTheRunningStage() {
    TriMesh mesh = test::structuredRectangle(10, 10);
    test::jitterInterior(mesh, 0.45, 9);
    Improvement improvement(mesh, lightCleanupPlan());
    while (improvement.stageIndex() < 1) improvement.step();
    improvement.step();
    const ImproveReport partial = improvement.report();
    QCOMPARE(partial.stages.size(), size_t(2));
    QCOMPARE(partial.stages[1].steps, std::int64_t(1));
    QCOMPARE(partial.stages[1].after.meanRadiusRatio,
             measureQuality(improvement.mesh()).meanRadiusRatio);
  }
};

QTEST_APPLESS_MAIN(TestLightCleanup)
#include "test_light_cleanup.moc"
