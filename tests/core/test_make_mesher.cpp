// makeMesher: the one way from a domain and options to a mesher, with the options checked once.
#include <QTest>
#include <stdexcept>

#include "core/mesh/verify_topology.h"
#include "core/pipeline/make_mesher.h"
#include "core/pipeline/mesh_pipeline.h"
#include "support/test_domains.h"

using namespace fm;

namespace {

MeshOptions uniform(double h, Algorithm algorithm = Algorithm::AdvancingFront) {
  MeshOptions options;
  options.algorithm = algorithm;
  options.size.automatic = false;
  options.size.h = h;
  options.cleanup = false;
  return options;
}

Domain bowtie() {
  Domain d;
  d.addVertex({0, 0});
  d.addVertex({1, 1});
  d.addVertex({1, 0});
  d.addVertex({0, 1});
  for (int i = 0; i < 4; ++i) d.addSegment(i, (i + 1) % 4);
  return d;
}

}  // namespace

class TestMakeMesher : public QObject {
  Q_OBJECT

 private slots:
  void oneProblemPerError() {
    MeshOptions options = uniform(-1, Algorithm::DivideAndConquer);
    options.partition.leafTriangles = 0;
    options.threads = -2;
    options.front.minApexRatio = 0.1;
    const std::vector<OptionProblem> problems = optionProblems(options);
    QCOMPARE(problems.size(), size_t(4));
    QCOMPARE(problems[0].option, std::string("size/h"));
    QVERIFY(problems[0].message.find("not -1") != std::string::npos);
    QCOMPARE(problems[1].option, std::string("front"));
    QCOMPARE(problems[2].option, std::string("partition"));
    QCOMPARE(problems[3].option, std::string("threads"));
    // The advancing front does not use the partition's options or the threads...
    options.algorithm = Algorithm::AdvancingFront;
    QCOMPARE(optionProblems(options).size(), size_t(2));
    // ...which a project file still holds, so its reader checks them all.
    QCOMPARE(optionProblems(options, true).size(), size_t(4));
    QVERIFY(optionProblems(MeshOptions{}).empty());
  }

  void planRefusesWhatIsInvalid() {
    MeshPlan plan = planMesh(bowtie(), MeshOptions{});
    QVERIFY(!plan.ok());
    QVERIFY(!plan.issues.empty());
    plan = planMesh(test::squareMinusCircle(0.1), uniform(0));
    QVERIFY(!plan.ok());
    QCOMPARE(plan.optionProblems.size(), size_t(1));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, makeMesher(bowtie(), MeshOptions{}));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             makeMesher(test::squareMinusCircle(0.1), uniform(0)));
  }

  void makesTheChosenMesher_data() {
    QTest::addColumn<int>("algorithm");
    QTest::newRow("af") << int(Algorithm::AdvancingFront);
    QTest::newRow("dc") << int(Algorithm::DivideAndConquer);
  }
  void makesTheChosenMesher() {
    QFETCH(int, algorithm);
    const Domain domain = test::squareMinusCircle(0.05);
    MeshOptions options = uniform(0.03, Algorithm(algorithm));
    options.partition.leafTriangles = 300;
    const MeshPlan plan = planMesh(domain, options);
    QVERIFY(plan.ok());
    // Two meshers from one setup step alike: a timeline may replay from a fresh one.
    std::unique_ptr<Operation> first = makeMesher(*plan.setup);
    std::unique_ptr<Operation> second = makeMesher(*plan.setup);
    QVERIFY(runToEnd(*first).ok());
    QVERIFY(runToEnd(*second).ok());
    const TopologyReport report = verifyTopology(first->mesh(), domain);
    QVERIFY2(report.ok(), report.summary().c_str());
    QCOMPARE(first->mesh().triangles, second->mesh().triangles);
    // meshDomain is the same path.
    const MeshResult result = meshDomain(domain, options);
    QVERIFY(result.ok());
    QCOMPARE(result.mesh.triangles, first->mesh().triangles);
    QCOMPARE(result.partition.has_value(), Algorithm(algorithm) == Algorithm::DivideAndConquer);
  }
};

QTEST_APPLESS_MAIN(TestMakeMesher)
#include "test_make_mesher.moc"
