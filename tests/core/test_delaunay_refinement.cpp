// Ruppert / Shewchuk refinement (`--algorithm ruppert`): the angle bound on every sample, real
// outline and random polygon except where an input angle below it forces less (checked against
// the geometry, not only the report), area bounds global and per region, the Steiner budget,
// the steps and their records, and the command line.
#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>
#include <cmath>
#include <memory>

#include "core/delaunay/delaunay_mesher.h"
#include "core/domain/domain_topology.h"
#include "core/io/file_io.h"
#include "core/mesh/verify_topology.h"
#include "core/pipeline/make_mesher.h"
#include "core/pipeline/mesh_pipeline.h"
#include "core/quality/triangle_quality.h"
#include "support/cli_run.h"
#include "support/delaunay_checks.h"
#include "support/random_domain_families.h"
#include "support/random_domains.h"
#include "support/refinement_checks.h"
#include "support/test_files.h"

using namespace fm;
using fm::test::polyFiles;
using fm::testing::refinementProblem;

namespace {

MeshResult ruppert(const Domain& domain, double minAngle, double maxArea = 0.0,
                   std::int64_t budget = 0) {
  MeshOptions options;
  options.algorithm = Algorithm::Ruppert;
  options.delaunay.minAngle = minAngle;
  options.delaunay.maxArea = maxArea;
  options.delaunay.steinerBudget = budget;
  return meshDomain(domain, options);
}

Domain scaled(const Domain& domain, double factor) {
  Domain d = domain;
  for (DomainVertex& v : d.vertices) v.position *= factor;
  for (Vec2& h : d.holes) h *= factor;
  for (Region& r : d.regions) r.point *= factor;
  return d;
}

}  // namespace

class TestDelaunayRefinement : public QObject {
  Q_OBJECT

 private slots:
  void angleBoundOnEverySample_data() {
    QTest::addColumn<double>("minAngle");
    for (double d : {20.0, 25.0, 30.0, 33.0}) QTest::newRow(qPrintable(QString::number(d))) << d;
  }
  void angleBoundOnEverySample() {
    QFETCH(double, minAngle);
    for (const QString& path : polyFiles(FRONTMESH_SAMPLES)) {
      const Project project = readFile(path.toStdString());
      const MeshResult result = ruppert(project.domain, minAngle);
      const QString problem = refinementProblem(result, project.domain, minAngle);
      QVERIFY2(problem.isEmpty(), qPrintable(path + ": " + problem));
      QVERIFY(result.delaunay->steinerPoints > 0);
    }
  }

  void angleBoundOnRandomPolygons_data() { angleBoundOnEverySample_data(); }
  void angleBoundOnRandomPolygons() {
    QFETCH(double, minAngle);
    for (const auto& random : fm::testing::randomDomainSet(10, 31, 250)) {
      const MeshResult result = ruppert(random.domain, minAngle);
      const QString problem = refinementProblem(result, random.domain, minAngle);
      QVERIFY2(problem.isEmpty(),
               qPrintable(QString::fromStdString(random.description) + ": " + problem));
    }
  }

  void realOutlinesAt28Degrees() {
    const QStringList paths = polyFiles(FRONTMESH_TEST_DATA "/real");
    QVERIFY(paths.size() >= 10);
    for (const QString& path : paths) {
      const Project project = readFile(path.toStdString());
      const MeshResult result = ruppert(project.domain, 28.0);
      const QString problem = refinementProblem(result, project.domain, 28.0);
      QVERIFY2(problem.isEmpty(), qPrintable(path + ": " + problem));
    }
  }

  void theGigoNeedleIsReportedNotLoopedOn() {
    const Project project = readFile(FRONTMESH_SAMPLES "/gigo_tiny_angle.poly");
    const MeshResult result = ruppert(project.domain, 30.0);
    QVERIFY2(refinementProblem(result, project.domain, 30.0).isEmpty(),
             qPrintable(refinementProblem(result, project.domain, 30.0)));
    QCOMPARE(result.delaunay->belowBound.size(), size_t(1));
    QVERIFY(std::abs(result.delaunay->belowBound[0].inputAngle - 1.15) < 0.01);
  }

  void areaBoundsGlobalAndPerRegion() {
    const Project project = readFile(FRONTMESH_SAMPLES "/square_circle_hole.poly");
    const MeshResult global = ruppert(project.domain, 25.0, 0.001);
    QVERIFY2(refinementProblem(global, project.domain, 25.0).isEmpty(),
             qPrintable(refinementProblem(global, project.domain, 25.0)));
    for (const Triangle& c : global.mesh.triangles)
      QVERIFY(signedArea(global.mesh.point(c[0]), global.mesh.point(c[1]),
                         global.mesh.point(c[2])) <= 0.001);

    // A square cut in two by an interior segment; the left region asks for small triangles.
    Domain d;
    for (const Vec2& p : {Vec2(0, 0), Vec2(1, 0), Vec2(2, 0), Vec2(2, 1), Vec2(1, 1), Vec2(0, 1)})
      d.addVertex(p);
    for (int i = 0; i < 6; ++i) d.addSegment(i, (i + 1) % 6, 1);
    d.addSegment(1, 4, 3);
    d.regions.push_back({Vec2(0.5, 0.5), 7.0, 0.002});
    d.regions.push_back({Vec2(1.5, 0.5), 9.0, -1.0});
    const MeshResult regions = ruppert(d, 20.0);
    QVERIFY2(refinementProblem(regions, d, 20.0).isEmpty(),
             qPrintable(refinementProblem(regions, d, 20.0)));
    double leftMax = 0, rightMax = 0;
    for (int t = 0; t < regions.mesh.numTriangles(); ++t) {
      const Triangle& c = regions.mesh.triangle(t);
      const double area =
          signedArea(regions.mesh.point(c[0]), regions.mesh.point(c[1]), regions.mesh.point(c[2]));
      const int tag = regions.mesh.tags[static_cast<size_t>(t)];
      QVERIFY(tag == 7 || tag == 9);
      (tag == 7 ? leftMax : rightMax) = std::max(tag == 7 ? leftMax : rightMax, area);
    }
    QVERIFY(leftMax <= 0.002);
    QVERIFY(rightMax > 0.01);  // only the angle bound on the right
  }

  void extremeScalesAndOneUlpGaps() {
    const Project project = readFile(FRONTMESH_SAMPLES "/plate_with_holes.poly");
    const MeshResult unit = ruppert(project.domain, 30.0);
    for (double factor : {1e-6, 1e6}) {
      const Domain d = scaled(project.domain, factor);
      const MeshResult result = ruppert(d, 30.0);
      QVERIFY2(refinementProblem(result, d, 30.0).isEmpty(),
               qPrintable(refinementProblem(result, d, 30.0)));
      QCOMPARE(result.mesh.numTriangles(), unit.mesh.numTriangles());
    }
    // Two vertices 1 ulp apart ask for triangles below double precision: the run ends, valid or
    // with a clear error, within its budget.
    Domain d;
    d.addLoop({Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)}, 1);
    d.addVertex(Vec2(0.5, 0.5));
    d.addVertex(Vec2(std::nextafter(0.5, 1.0), 0.5));
    const MeshResult tight = ruppert(d, 25.0, 0.0, 50000);
    if (tight.ok())
      QVERIFY(verifyTopology(tight.mesh, d).ok());
    else
      QVERIFY(tight.error && !tight.error->message.empty());
  }

  void aSegmentPieceTooShortToSplitIsLeftWhole() {
    // A square with a 1-ulp segment on its bottom: no double lies inside that piece, so it stays
    // whole and the refinement goes on around it to the bound (stress seed 9 failed the run).
    const testing::RandomDomain drawn = testing::familyDomain(testing::DomainFamily::UlpApart, 9);
    MeshOptions options;
    options.algorithm = Algorithm::Ruppert;
    options.delaunay.minAngle = 20.0;
    const MeshResult result = meshDomain(drawn.domain, options);
    QVERIFY(result.ok() && result.delaunay);
    QCOMPARE(result.delaunay->unsplittablePieces, 1);
    QVERIFY2(refinementProblem(result, drawn.domain, 20.0).isEmpty(),
             qPrintable(refinementProblem(result, drawn.domain, 20.0)));
  }

  void anAreaBoundPastTheTriangleLimitIsRefused() {
    // A region bound of 3 on a triangle 2e108 wide asks for 1e108 triangles: refused before it
    // starts, as too large a size is (a fuzzed file; the refinement ran for hours).
    Domain d;
    d.addLoop({Vec2(0, 0), Vec2(2e108, 0), Vec2(0, 4)});
    d.regions.push_back({Vec2(0.5, 0.5), 0, 3.0});
    MeshOptions options;
    options.algorithm = Algorithm::Ruppert;
    const MeshResult result = meshDomain(d, options);
    QVERIFY(!result.ok() && result.error);
    QCOMPARE(result.error->kind, OperationError::Kind::TooLarge);
    // The same from --max-area: 1e-4 on the unit square asks for 10,000 triangles at least.
    Domain square;
    square.addLoop({Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)});
    options.delaunay.maxArea = 1e-4;
    options.maxTriangles = 9999;
    const MeshResult refused = meshDomain(square, options);
    QVERIFY(refused.error && refused.error->kind == OperationError::Kind::TooLarge);
    options.maxTriangles = 0;
    const MeshResult forced = meshDomain(square, options);
    QVERIFY(forced.ok());
    QVERIFY(forced.mesh.numTriangles() >= 10000);
  }

  void theBudgetStopsARunWithAClearError() {
    const Project project = readFile(FRONTMESH_SAMPLES "/naca0012.poly");
    const MeshResult result = ruppert(project.domain, 33.0, 0.0, 100);
    QCOMPARE(result.status, MeshResult::Status::Failed);
    QVERIFY(result.error);
    QVERIFY2(result.error->kind == OperationError::Kind::BudgetExhausted,
             result.error->message.c_str());
  }

  void optionProblemsOnePerBadOption() {
    MeshOptions options;
    options.algorithm = Algorithm::Ruppert;
    options.delaunay.minAngle = 40;
    options.delaunay.maxArea = -1;
    options.delaunay.steinerBudget = -5;
    const std::vector<OptionProblem> problems = optionProblems(options);
    QCOMPARE(problems.size(), size_t(3));
    QCOMPARE(problems[0].option, std::string("delaunay/min_angle"));
    QVERIFY(problems[0].message.find("not 40") != std::string::npos);
    QCOMPARE(problems[1].option, std::string("delaunay/max_area"));
    QCOMPARE(problems[2].option, std::string("delaunay/steiner_budget"));
    options.algorithm = Algorithm::ConstrainedDelaunay;  // cdt adds no points: no bounds
    QVERIFY(optionProblems(options).empty());
    QCOMPARE(optionProblems(options, true).size(), size_t(3));
  }

  void stepsRecordWhyEachPointWentIn() {
    // Two nearby nodes: vertices encroach on segments from the start, and circumcentres near
    // them on the boundary are refused.
    const Project project = readFile(FRONTMESH_SAMPLES "/gigo_nearby_nodes.poly");
    auto domain = std::make_shared<const Domain>(project.domain);
    auto topology = std::make_shared<const DomainTopology>(analyseTopology(*domain));
    DelaunayOptions options;
    options.minAngle = 30;
    DelaunayMesher mesher(domain, topology, DelaunayMesher::Mode::Refine, options);
    mesher.setRecording(true);
    std::map<InsertionStep::Reason, int> reasons;
    std::unique_ptr<Operation> copy;
    std::int64_t steps = 0;
    while (!mesher.done()) {
      const StepEvent event = mesher.step();
      QVERIFY(!std::holds_alternative<OperationError>(event));
      if (const auto* insertion = std::get_if<InsertionStep>(&event)) {
        ++reasons[insertion->reason];
        if (insertion->reason != InsertionStep::Reason::InputVertex) {
          QVERIFY(!insertion->cavity.empty());
          QVERIFY(insertion->fan.size() >= insertion->cavity.size());
          QCOMPARE(mesher.mesh().point(insertion->vertex), insertion->position);
        }
        if (insertion->reason == InsertionStep::Reason::BadAngle) {
          const auto& c = insertion->badTriangle;
          const TriMesh& now = mesher.mesh();
          QVERIFY(minAngleDegrees(now.point(c[0]), now.point(c[1]), now.point(c[2])) < 30);
        }
        if (insertion->reason == InsertionStep::Reason::EncroachedSegment ||
            insertion->reason == InsertionStep::Reason::RejectedCentre)
          QVERIFY(insertion->segment[0] >= 0 && insertion->segment[1] >= 0);
      }
      if (++steps == 500) copy = mesher.clone();
    }
    QVERIFY(reasons[InsertionStep::Reason::EncroachedSegment] > 0);
    QVERIFY(reasons[InsertionStep::Reason::RejectedCentre] > 0);
    QVERIFY(reasons[InsertionStep::Reason::BadAngle] > 0);
    QCOMPARE(reasons[InsertionStep::Reason::InputVertex],
             static_cast<int>(domain->vertices.size()));
    QVERIFY(copy);
    while (!copy->done()) copy->step();
    QCOMPARE(copy->mesh().triangles, mesher.mesh().triangles);
    QCOMPARE(copy->mesh().points, mesher.mesh().points);
  }

  void commandLine() {
    const QString out = QDir::tempPath() + "/fm_ruppert_plate.msh";
    const fm::test::CliRun r =
        fm::test::runCli({"mesh", FRONTMESH_SAMPLES "/plate_with_holes.poly", "-o", out,
                          "--algorithm", "ruppert", "--min-angle", "30", "--stats"});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
    QCOMPARE(o["algorithm"].toString(), QString("ruppert"));
    QVERIFY(o["quality"].toObject()["min_angle"].toObject()["min"].toDouble() >= 30.0);
    const QJsonObject d = o["delaunay"].toObject();
    QVERIFY(d["steiner_points"].toInt() > 0);
    QCOMPARE(d["below_bound"].toInt(), 0);
    QCOMPARE(d["steiner_points"].toInt(), o["vertices"].toInt() - d["input_vertices"].toInt());

    const fm::test::CliRun tiny =
        fm::test::runCli({"mesh", FRONTMESH_SAMPLES "/gigo_tiny_angle.poly", "-o", out,
                          "--algorithm", "ruppert", "--stats"});
    QVERIFY2(tiny.exitCode == 0, qPrintable(tiny.err));
    const QJsonArray below = QJsonDocument::fromJson(tiny.out.toUtf8())
                                 .object()["delaunay"]
                                 .toObject()["below_bound_triangles"]
                                 .toArray();
    QCOMPARE(below.size(), 1);
    QCOMPARE(below[0].toObject()["cause"].toString(), QString("input angle"));

    for (const QStringList& bad : {QStringList{"--algorithm", "ruppert", "--min-angle", "40"},
                                   QStringList{"--algorithm", "cdt", "--min-angle", "20"},
                                   QStringList{"--algorithm", "ruppert", "--max-area", "-1"}}) {
      const fm::test::CliRun u =
          fm::test::runCli(QStringList{"mesh", FRONTMESH_SAMPLES "/e_shape.poly", "-o", out} + bad);
      QVERIFY2(u.exitCode == 2, qPrintable(bad.join(' ') + ": " + u.err));
      QVERIFY(!u.err.isEmpty());
    }
    const fm::test::CliRun cdt = fm::test::runCli(
        {"mesh", FRONTMESH_SAMPLES "/e_shape.poly", "-o", out, "--algorithm", "cdt", "--stats"});
    QVERIFY2(cdt.exitCode == 0, qPrintable(cdt.err));
    const QJsonObject c = QJsonDocument::fromJson(cdt.out.toUtf8()).object();
    QCOMPARE(c["delaunay"].toObject()["steiner_points"].toInt(), 0);
  }
};

QTEST_APPLESS_MAIN(TestDelaunayRefinement)
#include "test_delaunay_refinement.moc"
