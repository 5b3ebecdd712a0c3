// An Improvement owns its mesh and clones: a clone taken mid-run is an independent copy whose
// steps are the original's, so a StepTimeline seeks an improvement back and forth and lands on
// the mesh a straight run makes; the batch path moves the mesh in and out.
#include <QTest>
#include <map>
#include <random>

#include "core/improve/improvement.h"
#include "core/improve/light_cleanup.h"
#include "core/operation/step_timeline.h"
#include "support/test_meshes.h"

using namespace fm;

namespace {

bool sameMesh(const TriMesh& a, const TriMesh& b) {
  return a.points == b.points && a.triangles == b.triangles && a.tags == b.tags &&
         a.neighbours == b.neighbours && a.constrainedEdges == b.constrainedEdges &&
         a.segments.size() == b.segments.size() &&
         std::equal(a.segments.begin(), a.segments.end(), b.segments.begin(),
                    [](const Segment& s, const Segment& t) {
                      return s.a == t.a && s.b == t.b && s.marker == t.marker;
                    });
}

std::string verified(const TriMesh& mesh, const Domain& domain) {
  return test::improvedMeshProblem(mesh, domain);
}

ImproveOptions onePlan(const QString& name) {
  ImproveOptions plan;
  if (name == "light cleanup") return lightCleanupPlan();
  if (name == "cleanup then optimize") {
    plan.stages.push_back(CleanupOptions{});
    SmoothingOptions smoothing;
    smoothing.method = SmoothingMethod::Optimize;
    plan.stages.push_back(smoothing);
    return plan;
  }
  if (name == "cleanup") {
    plan.stages.push_back(CleanupOptions{});
    return plan;
  }
  if (const auto criterion = parseFlipCriterion(name.toStdString())) {
    FlipOptions flips;
    flips.criterion = *criterion;
    plan.stages.push_back(flips);
    return plan;
  }
  SmoothingOptions smoothing;
  smoothing.method = parseSmoothingMethod(name.toStdString()).value();
  plan.stages.push_back(smoothing);
  return plan;
}

std::int64_t stepsOfAStraightRun(const TriMesh& mesh, const ImproveOptions& plan) {
  Improvement improvement(mesh, plan);
  return runToEnd(improvement).steps;
}

}  // namespace

class TestImprovementTimeline : public QObject {
  Q_OBJECT

 private slots:
  void plans_data() {
    QTest::addColumn<QString>("plan");
    for (const char* plan : {"smart", "spring", "optimize", "delaunay", "valence", "cleanup",
                             "light cleanup", "cleanup then optimize"})
      QTest::newRow(plan) << QString(plan);
  }

  void aCloneStepsLikeTheOriginal_data() { plans_data(); }
  void aCloneStepsLikeTheOriginal() {
    QFETCH(QString, plan);
    const TriMesh start = test::crowdedMesh(5);
    const Domain domain = test::domainOf(start);
    const ImproveOptions options = onePlan(plan);
    const std::int64_t total = stepsOfAStraightRun(start, options);
    QVERIFY(total > 10);

    Improvement original(start, options);
    for (std::int64_t i = 0; i < total / 2; ++i) original.step();
    const std::unique_ptr<Operation> copy = original.clone();
    QVERIFY(copy);
    auto& clone = dynamic_cast<Improvement&>(*copy);
    QVERIFY(&clone.mesh() != &original.mesh());
    QVERIFY(sameMesh(clone.mesh(), original.mesh()));
    QCOMPARE(clone.stageIndex(), original.stageIndex());
    QCOMPARE(clone.progress(), original.progress());

    // The clone is independent: its steps leave the original where it was.
    const TriMesh halfway = original.mesh();
    for (int i = 0; i < 5; ++i) clone.step();
    QVERIFY(sameMesh(original.mesh(), halfway));

    // From the same state the two take the same steps: the original catches up, and they go
    // on in step to the end.
    for (int i = 0; i < 5; ++i) original.step();
    std::int64_t steps = total / 2 + 5;
    while (!original.done()) {
      QVERIFY(!clone.done());
      const StepEvent a = original.step();
      const StepEvent b = clone.step();
      QCOMPARE(a.index(), b.index());
      if (const auto* move = std::get_if<VertexMove>(&a)) {
        QCOMPARE(move->vertex, std::get<VertexMove>(b).vertex);
        QCOMPARE(move->to, std::get<VertexMove>(b).to);
      }
      ++steps;
    }
    QVERIFY(clone.done());
    QCOMPARE(steps, total);
    QVERIFY(sameMesh(clone.mesh(), original.mesh()));
    const std::string problem = verified(original.mesh(), domain);
    QVERIFY2(problem.empty(), problem.c_str());
    QCOMPARE(clone.report().counts.moves, original.report().counts.moves);
    QCOMPARE(clone.report().counts.flips, original.report().counts.flips);
    QCOMPARE(clone.report().counts.collapses, original.report().counts.collapses);
  }

  void aTimelineSeeksToTheMeshOfAStraightRun_data() { plans_data(); }
  void aTimelineSeeksToTheMeshOfAStraightRun() {
    QFETCH(QString, plan);
    const auto start = std::make_shared<const TriMesh>(test::crowdedMesh(8));
    const Domain domain = test::domainOf(*start);
    const ImproveOptions options = onePlan(plan);

    // The mesh after each of a few steps of a straight run.
    std::map<std::int64_t, TriMesh> expected;
    Improvement straight(*start, options);
    std::int64_t position = 0;
    expected.emplace(0, straight.mesh());
    std::mt19937 random(static_cast<std::uint32_t>(qHash(plan)));
    while (!straight.done()) {
      straight.step();
      ++position;
      if (random() % 23 == 0 || straight.done()) expected.emplace(position, straight.mesh());
    }
    const std::int64_t end = position;
    const std::string problem = verified(straight.mesh(), domain);
    QVERIFY2(problem.empty(), problem.c_str());

    // Few snapshots far apart: most seeks replay from one.
    StepTimeline timeline(
        [start, options] { return std::make_unique<Improvement>(*start, options); },
        TimelineOptions{16, 4});
    timeline.seek(end);
    QCOMPARE(timeline.position(), end);
    QVERIFY(timeline.done());
    QVERIFY(sameMesh(timeline.operation().mesh(), expected.at(end)));
    QVERIFY(timeline.snapshotCount() >= 2 && timeline.snapshotCount() <= 4);
    std::vector<std::int64_t> targets;
    for (const auto& [k, mesh] : expected) targets.push_back(k);
    std::shuffle(targets.begin(), targets.end(), random);
    for (std::int64_t k : targets) {
      timeline.seek(k);
      QCOMPARE(timeline.position(), k);
      QVERIFY2(sameMesh(timeline.operation().mesh(), expected.at(k)),
               qPrintable(QString("after seeking to step %1 of %2").arg(k).arg(end)));
    }
    // Step by step back from the end, and forward again one step at a time.
    timeline.seek(end);
    for (int i = 0; i < 3 && timeline.position() > 0; ++i) timeline.seek(timeline.position() - 1);
    while (!timeline.done()) timeline.forward();
    QVERIFY(sameMesh(timeline.operation().mesh(), expected.at(end)));
  }

  void theBatchPathMovesTheMeshInAndOut() {
    TriMesh mesh = test::crowdedMesh(2);
    const Domain domain = test::domainOf(mesh);
    const ImproveOptions plan = onePlan("cleanup then optimize");
    Improvement stepped(mesh, plan);
    runToEnd(stepped);

    const Vec2* storage = mesh.points.data();
    const ImproveReport report = improveMesh(mesh, plan);
    QVERIFY(sameMesh(mesh, stepped.mesh()));
    // The points array the mesh ends with is the one it came with: nothing was copied.
    QCOMPARE(mesh.points.data(), storage);
    QVERIFY(report.counts.collapses > 0);
    QCOMPARE(report.after.triangles, mesh.numTriangles());
    const std::string problem = verified(mesh, domain);
    QVERIFY2(problem.empty(), problem.c_str());

    TriMesh released = stepped.releaseMesh();
    QVERIFY(sameMesh(released, mesh));
    QVERIFY(stepped.done());
  }
};

QTEST_APPLESS_MAIN(TestImprovementTimeline)
#include "test_improvement_timeline.moc"
