// The step controls' model and the front debugger's core: rewinding an operation through kept
// snapshots, replaying a trace, the front checks, and front states saved as domains.
#include <QTest>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/domain/domain_topology.h"
#include "core/front/advancing_front.h"
#include "core/front/front_check.h"
#include "core/front/front_state.h"
#include "core/io/file_io.h"
#include "core/io/step_trace.h"
#include "core/io/trace_replay.h"
#include "core/io/triangle_format.h"
#include "core/mesh/verify_topology.h"
#include "core/operation/step_timeline.h"
#include "core/quality/triangle_quality.h"

using namespace fm;

namespace {

Domain sample(const char* name) {
  return readFile(std::string(FRONTMESH_SAMPLES) + "/" + name).domain;
}

StepTimeline::Factory mesherOf(const Domain& domain, double h) {
  auto topology = std::make_shared<DomainTopology>(analyseTopology(domain));
  auto size = std::make_shared<UniformSizeField>(h);
  return [domain, topology, size] {
    return std::make_unique<AdvancingFront>(domain, *topology, size);
  };
}

TriMesh meshAfter(const StepTimeline::Factory& factory, std::int64_t steps) {
  std::unique_ptr<Operation> op = factory();
  for (std::int64_t i = 0; i < steps && !op->done(); ++i) op->step();
  return op->mesh();
}

void compareMeshes(const TriMesh& a, const TriMesh& b) {
  QCOMPARE(a.points, b.points);
  QCOMPARE(a.triangles, b.triangles);
  QCOMPARE(a.tags, b.tags);
  QCOMPARE(a.neighbours, b.neighbours);
}

// Two counter-clockwise squares that overlap: balanced nodes, but edges that cross.
std::vector<Vec2> overlappingSquaresPoints() {
  return {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}, {1.5, 0.5}, {1.5, 1.5}, {0.5, 1.5}};
}
std::vector<DirectedEdge> overlappingSquaresEdges() {
  return {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}};
}

}  // namespace

class TestStepTimeline : public QObject {
  Q_OBJECT

 private slots:
  void cloneContinuesExactlyLikeTheOriginal() {
    const Domain domain = sample("plate_with_holes.poly");
    const auto factory = mesherOf(domain, 0.05);
    std::unique_ptr<Operation> op = factory();
    for (int i = 0; i < 137; ++i) op->step();
    std::unique_ptr<Operation> copy = op->clone();
    QVERIFY(copy);
    while (!op->done()) op->step();
    while (!copy->done()) copy->step();
    compareMeshes(op->mesh(), copy->mesh());
    QVERIFY(verifyTopology(copy->mesh(), domain).ok());
  }

  void theQueueHeadIsTheNextBaseEdge() {
    const Domain domain = sample("e_shape.poly");
    AdvancingFront af(domain, analyseTopology(domain), std::make_shared<UniformSizeField>(0.1));
    while (!af.done()) {
      const int head = af.nextBaseEdge();
      QVERIFY(head >= 0);
      const DirectedEdge expected{af.front().edge(head).a, af.front().edge(head).b};
      QCOMPARE(af.nextBaseEdge(), head);  // peeking leaves it queued
      const StepEvent event = af.step();
      QCOMPARE(std::get<FrontStep>(event).base, expected);
    }
    QCOMPARE(af.nextBaseEdge(), -1);
  }

  void seekingBackAndForthGivesTheSameMeshes() {
    const Domain domain = sample("plate_with_holes.poly");
    const auto factory = mesherOf(domain, 0.04);
    TimelineOptions options;
    options.snapshotInterval = 64;
    options.maxSnapshots = 6;  // forces the thinning
    StepTimeline timeline(factory, options);
    timeline.seek(1'000'000'000);
    QVERIFY(timeline.done());
    const std::int64_t end = *timeline.end();
    QCOMPARE(static_cast<std::int64_t>(timeline.operation().mesh().numTriangles()), end);
    QVERIFY(end > 64 * 6);
    QVERIFY(timeline.snapshotCount() <= 6);
    QVERIFY(verifyTopology(timeline.operation().mesh(), domain).ok());
    for (std::int64_t k : {end / 2, std::int64_t{0}, std::int64_t{1}, end / 3 + 1, end - 1, end,
                           std::int64_t{64}, std::int64_t{65}}) {
      timeline.seek(k);
      QCOMPARE(timeline.position(), k);
      compareMeshes(timeline.operation().mesh(), meshAfter(factory, k));
      const FrontStep* s = std::get_if<FrontStep>(&timeline.lastEvent());
      QCOMPARE(s != nullptr, k > 0);
      if (s) {
        QCOMPARE(s->step, k - 1);
        QVERIFY(!s->candidates.empty());  // the step landed on is recorded in full
      }
    }
    // Back one step, then forward one: exactly the same mesh.
    timeline.seek(300);
    const TriMesh at300 = timeline.operation().mesh();
    timeline.seek(299);
    QCOMPARE(timeline.operation().mesh().numTriangles(), 299);
    timeline.forward();
    compareMeshes(timeline.operation().mesh(), at300);
  }

  void advanceStopsWhereTheCheckSaysSo() {
    const Domain domain = sample("e_shape.poly");
    StepTimeline timeline(mesherOf(domain, 0.1));
    int seen = 0;
    const std::int64_t taken = timeline.advance(1000, [&seen](const StepEvent& event) {
      const FrontStep* s = std::get_if<FrontStep>(&event);
      if (!s || s->candidates.empty()) return false;  // every checked step is recorded
      return ++seen < 25;
    });
    QCOMPARE(taken, std::int64_t{25});
    QCOMPARE(timeline.position(), std::int64_t{25});
    QCOMPARE(std::get<FrontStep>(timeline.lastEvent()).step, std::int64_t{24});
  }

  void replayedTraceRebuildsTheMesh() {
    const Domain domain = sample("e_shape.poly");
    const auto factory = mesherOf(domain, 0.1);
    std::unique_ptr<Operation> op = factory();
    op->setRecording(true);
    auto trace = std::make_shared<StepTrace>();
    trace->points = op->mesh().points;
    trace->front = static_cast<AdvancingFront&>(*op).front().edges();
    while (!op->done()) trace->steps.push_back(std::get<FrontStep>(op->step()));
    // Through the file format, as the CLI writes it.
    const std::string path = (std::filesystem::temp_directory_path() / "fm_replay.jsonl").string();
    {
      std::ofstream out(path);
      StepTraceWriter writer(out);
      writer.writeHeader(trace->points, trace->front);
      for (const FrontStep& s : trace->steps) writer.write(s);
    }
    StepTimeline timeline([read = std::make_shared<const StepTrace>(readStepTrace(path))] {
      return std::make_unique<TraceReplay>(read);
    });
    timeline.seek(1'000'000);
    QCOMPARE(timeline.position(), static_cast<std::int64_t>(trace->steps.size()));
    QCOMPARE(timeline.operation().mesh().triangles, op->mesh().triangles);
    QCOMPARE(timeline.operation().mesh().points, op->mesh().points);
    QVERIFY(static_cast<const TraceReplay&>(timeline.operation()).front().empty());
    timeline.seek(10);
    QCOMPARE(std::get<FrontStep>(timeline.lastEvent()).base, trace->steps[9].base);
    std::filesystem::remove(path);
  }

  void replayRefusesATraceThatContradictsItself() {
    auto trace = std::make_shared<StepTrace>();
    trace->points = {{0, 0}, {1, 0}, {0, 1}};
    trace->front = {{0, 1}, {1, 2}, {2, 0}};
    FrontStep s;
    s.base = {0, 1};
    s.triangle = {0, 1, 2};
    s.chosen = 2;
    s.removed = {{0, 1}, {1, 2}, {2, 1}};  // 2->1 is not on the front
    trace->steps.push_back(s);
    TraceReplay replay(trace);
    const StepEvent event = replay.step();
    const OperationError* error = std::get_if<OperationError>(&event);
    QVERIFY(error);
    QCOMPARE(error->kind, OperationError::Kind::TraceMismatch);
    QCOMPARE(error->vertices, (std::vector<int>{2, 1}));
    QVERIFY(replay.done());
  }

  void checkFrontFindsCrossingsAndUnbalancedNodes() {
    const auto points = overlappingSquaresPoints();
    const auto problems = checkFront(points, overlappingSquaresEdges());
    QCOMPARE(static_cast<int>(problems.size()), 2);
    for (const FrontProblem& p : problems) {
      QCOMPARE(p.kind, FrontProblem::Kind::CrossingEdges);
      QCOMPARE(static_cast<int>(p.edges.size()), 2);
    }
    QCOMPARE(problems[0].edges, (std::vector<DirectedEdge>{{1, 2}, {4, 5}}));
    QCOMPARE(problems[1].edges, (std::vector<DirectedEdge>{{2, 3}, {7, 4}}));
    QVERIFY((problems[0].where - Vec2(1, 0.5)).norm() < 1e-12);

    // A valid square is clean; one edge dropped leaves two unbalanced nodes.
    QVERIFY(checkFront(points, {{0, 1}, {1, 2}, {2, 3}, {3, 0}}).empty());
    const auto open = checkFront(points, {{0, 1}, {1, 2}, {2, 3}});
    QCOMPARE(static_cast<int>(open.size()), 2);
    QCOMPARE(open[0].kind, FrontProblem::Kind::UnbalancedNode);
    QCOMPARE(open[0].vertices, std::vector<int>{0});
    QCOMPARE(open[1].vertices, std::vector<int>{3});

    // A node on another edge's interior is as bad as a crossing.
    const std::vector<Vec2> touching{{0, 0}, {2, 0}, {1, 1}, {1, 0}, {1.5, -1}, {0.5, -1}};
    const auto touch = checkFront(touching, {{0, 1}, {1, 2}, {2, 0}, {3, 4}, {4, 5}, {5, 3}});
    QVERIFY(!touch.empty());
    QCOMPARE(touch[0].kind, FrontProblem::Kind::CrossingEdges);
  }

  void checkStepSeesABadStepOfABadFront() {
    // The mesher on the overlapping squares: its first triangles are fine locally, but the
    // edges they add cross the other square's edges sooner or later.
    const auto points = overlappingSquaresPoints();
    std::vector<AdvancingFront::SeedEdge> seeds;
    for (const DirectedEdge& e : overlappingSquaresEdges()) seeds.push_back({e, 0});
    AdvancingFront af(points, seeds, {}, {}, std::make_shared<UniformSizeField>(0.25));
    af.setRecording(true);
    std::int64_t firstBad = -1;
    for (int i = 0; i < 400 && !af.done() && firstBad < 0; ++i) {
      const StepEvent event = af.step();
      if (const auto* s = std::get_if<FrontStep>(&event)) {
        for (const FrontProblem& p : checkStep(af.mesh().points, af.front(), *s))
          if (p.kind == FrontProblem::Kind::CrossingEdges) firstBad = p.step;
      } else if (std::holds_alternative<OperationError>(event)) {
        firstBad = af.stepsTaken();
      }
    }
    QVERIFY2(firstBad >= 0, "the broken front was never noticed");
  }

  void checkStepOnAValidRunFindsNothingButFallbacks() {
    const Domain domain = sample("narrow_slit.poly");
    const auto factory = mesherOf(domain, 0.05);
    std::unique_ptr<Operation> op = factory();
    op->setRecording(true);
    auto& af = static_cast<AdvancingFront&>(*op);
    int fallbacks = 0;
    while (!op->done()) {
      const StepEvent event = op->step();
      const FrontStep* s = std::get_if<FrontStep>(&event);
      QVERIFY(s);
      for (const FrontProblem& p : checkStep(op->mesh().points, af.front(), *s)) {
        QVERIFY2(p.kind == FrontProblem::Kind::Fallback, p.message.c_str());
        ++fallbacks;
      }
    }
    QCOMPARE(fallbacks, af.fallbackSteps());
  }

  void frontStateRoundTripsThroughAPolyFile() {
    const Domain domain = sample("plate_with_holes.poly");
    const auto factory = mesherOf(domain, 0.05);
    std::unique_ptr<Operation> op = factory();
    for (int i = 0; i < 200; ++i) op->step();
    auto& af = static_cast<AdvancingFront&>(*op);
    const UniformSizeField size(0.05);
    const Domain state = frontStateDomain(af.mesh(), af.front(), af.freeVertices(), &size);
    QCOMPARE(static_cast<int>(state.segments.size()), af.front().size());
    const std::string path = (std::filesystem::temp_directory_path() / "fm_front.poly").string();
    writePoly(path, state);
    const FrontStart start = frontStartFromDomain(readPoly(path));
    std::filesystem::remove(path);
    QCOMPARE(start.edges.size(), state.segments.size());
    QCOMPARE(start.size, 0.05);
    QVERIFY(checkFront(start.points,
                       [&] {
                         std::vector<DirectedEdge> edges;
                         for (const auto& seed : start.edges) edges.push_back(seed.edge);
                         return edges;
                       }())
                .empty());
    // The saved front meshes to the end, and its triangles fill what was left.
    AdvancingFront rest(start.points, start.edges, start.freeVertices, start.segments,
                        std::make_shared<UniformSizeField>(start.size));
    QVERIFY(runToEnd(rest).ok());
    QVERIFY(rest.mesh().numTriangles() > 0);
    double left = 0.0;
    for (const Triangle& t : rest.mesh().triangles)
      left += signedArea(rest.mesh().point(t[0]), rest.mesh().point(t[1]), rest.mesh().point(t[2]));
    double done = 0.0;
    for (const Triangle& t : af.mesh().triangles)
      done += signedArea(af.mesh().point(t[0]), af.mesh().point(t[1]), af.mesh().point(t[2]));
    std::unique_ptr<Operation> whole = factory();
    runToEnd(*whole);
    double all = 0.0;
    for (const Triangle& t : whole->mesh().triangles)
      all += signedArea(whole->mesh().point(t[0]), whole->mesh().point(t[1]),
                        whole->mesh().point(t[2]));
    QVERIFY(std::abs(left + done - all) < 1e-9 * all);
  }
};

QTEST_APPLESS_MAIN(TestStepTimeline)
#include "test_step_timeline.moc"
