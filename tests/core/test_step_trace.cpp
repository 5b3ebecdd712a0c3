#include <QTest>
#include <fstream>

#include "core/domain/domain_topology.h"
#include "core/front/advancing_front.h"
#include "core/io/file_io.h"
#include "core/io/step_trace.h"

using namespace fm;

class TestStepTrace : public QObject {
  Q_OBJECT

 private slots:
  void writeThenReadGivesTheSameSteps() {
    Domain domain;
    domain.addLoop({Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)}, 1);
    const DomainTopology topology = analyseTopology(domain);
    AdvancingFront af(domain, topology, std::make_shared<UniformSizeField>(0.3));
    af.setRecording(true);
    const std::string path = QDir::tempPath().toStdString() + "/frontmesh_trace_test.jsonl";
    std::vector<FrontStep> steps;
    {
      std::ofstream out(path);
      StepTraceWriter writer(out);
      std::vector<DirectedEdge> front;
      for (const auto& be : topology.boundaryEdges) front.push_back(be.edge);
      writer.writeHeader(af.mesh().points, front);
      while (!af.done()) {
        const StepEvent event = af.step();
        writer.write(event);
        steps.push_back(std::get<FrontStep>(event));
      }
    }
    const StepTrace trace = readStepTrace(path);
    QCOMPARE(trace.points.size(), size_t(4));
    QCOMPARE(trace.front.size(), size_t(4));
    QVERIFY(!trace.error);
    QCOMPARE(trace.steps.size(), steps.size());
    for (size_t i = 0; i < steps.size(); ++i) {
      const FrontStep &a = steps[i], &b = trace.steps[i];
      QCOMPARE(b.step, a.step);
      QCOMPARE(b.base, a.base);
      QCOMPARE(b.opt, a.opt);
      QCOMPARE(b.radii, a.radii);
      QCOMPARE(b.candidates.size(), a.candidates.size());
      for (size_t c = 0; c < a.candidates.size(); ++c) {
        QCOMPARE(b.candidates[c].vertex, a.candidates[c].vertex);
        QCOMPARE(b.candidates[c].position, a.candidates[c].position);
        QCOMPARE(b.candidates[c].verdict, a.candidates[c].verdict);
        QCOMPARE(b.candidates[c].score, a.candidates[c].score);
      }
      QCOMPARE(b.chosen, a.chosen);
      QCOMPARE(b.apex, a.apex);
      QCOMPARE(b.newVertex, a.newVertex);
      QCOMPARE(b.triangle, a.triangle);
      QCOMPARE(b.removed, a.removed);
      QCOMPARE(b.added, a.added);
      QCOMPARE(b.frontSize, a.frontSize);
    }
    // Keys in the documented order, starting with "step".
    std::ifstream in(path);
    std::string header, first;
    std::getline(in, header);
    std::getline(in, first);
    QVERIFY(QString::fromStdString(first).startsWith("{\"step\":0,\"base\":"));
  }

  void errorsAreKeptAndMalformedLinesAreLocated() {
    const std::string path = QDir::tempPath().toStdString() + "/frontmesh_trace_bad.jsonl";
    {
      std::ofstream out(path);
      StepTraceWriter writer(out);
      writer.writeHeader({Vec2(0, 0), Vec2(1, 0)}, {{0, 1}, {1, 0}});
      writer.write(operationError(OperationError::Kind::AreaOverrun, "the front is broken",
                                  Vec2(0.5, 0), {0, 1}));
    }
    const StepTrace trace = readStepTrace(path);
    QVERIFY(trace.error);
    QCOMPARE(trace.error->message, std::string("the front is broken"));
    QCOMPARE(trace.error->kind, OperationError::Kind::AreaOverrun);
    QCOMPARE(trace.error->vertices, (std::vector<int>{0, 1}));
    {
      std::ofstream out(path, std::ios::app);
      out << "{\"step\": 0, \"base\": [0]}\n";
    }
    try {
      readStepTrace(path);
      QFAIL("a line after the error was accepted");
    } catch (const FormatError& e) {
      QCOMPARE(e.line(), 3);
    }
    {
      std::ofstream out(path);
      out << "{\"format\": \"frontmesh-af-trace\", \"version\": 1, \"points\": [], \"front\": "
             "[]}\n";
      out << "{\"step\": 0, \"base\": [0, 1], \"opt\": [0, 0], \"radii\": [], \"candidates\": "
             "[{\"vertex\": 1, \"x\": 0, \"y\": 0, \"verdict\": \"maybe\", \"score\": 0}]}\n";
    }
    try {
      readStepTrace(path);
      QFAIL("an unknown verdict was accepted");
    } catch (const FormatError& e) {
      QCOMPARE(e.line(), 2);
      QVERIFY(QString(e.what()).contains("maybe"));
    }
  }
};

QTEST_APPLESS_MAIN(TestStepTrace)
#include "test_step_trace.moc"
