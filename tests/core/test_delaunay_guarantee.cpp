// The front's quality guarantee (`mesh --min-angle D` for af and dc): after the front and its
// light cleanup, local Delaunay refinement until every triangle meets the bound (input angles
// below it aside), keeping the front's mesh where it was good.
#include <QDir>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>
#include <set>

#include "core/io/file_io.h"
#include "core/pipeline/mesh_pipeline.h"
#include "core/quality/quality_stats.h"
#include "support/cli_run.h"
#include "support/random_domains.h"
#include "support/refinement_checks.h"
#include "support/test_files.h"

using namespace fm;
using fm::test::polyFiles;
using fm::testing::refinementProblem;

namespace {

MeshResult front(const Domain& domain, Algorithm algorithm, double minAngle) {
  MeshOptions options;
  options.algorithm = algorithm;
  if (minAngle > 0) {
    options.minAngleGuarantee = true;
    options.delaunay.minAngle = minAngle;
  }
  return meshDomain(domain, options);
}

double meanRho(const TriMesh& mesh) {
  return summarizeQuality(qualityValues(mesh, Metric::RadiusRatio), 0.5).mean;
}

// The share of a's triangles that are in b too, by their corners' coordinates.
double kept(const TriMesh& a, const TriMesh& b) {
  auto key = [](const TriMesh& m, const Triangle& c) {
    std::array<std::pair<double, double>, 3> k;
    for (int i = 0; i < 3; ++i)
      k[static_cast<size_t>(i)] = {m.point(c[static_cast<size_t>(i)]).x(),
                                   m.point(c[static_cast<size_t>(i)]).y()};
    std::sort(k.begin(), k.end());
    return k;
  };
  std::set<std::array<std::pair<double, double>, 3>> inB;
  for (const Triangle& c : b.triangles) inB.insert(key(b, c));
  int same = 0;
  for (const Triangle& c : a.triangles) same += inB.count(key(a, c)) ? 1 : 0;
  return double(same) / std::max(1, a.numTriangles());
}

}  // namespace

class TestDelaunayGuarantee : public QObject {
  Q_OBJECT

 private slots:
  void realOutlinesAt28DegreesKeepTheFrontsMean() {
    for (const QString& path : polyFiles(FRONTMESH_TEST_DATA "/real")) {
      const Project project = readFile(path.toStdString());
      const MeshResult plain = front(project.domain, Algorithm::AdvancingFront, 0);
      const MeshResult sure = front(project.domain, Algorithm::AdvancingFront, 28);
      const QString problem = refinementProblem(sure, project.domain, 28.0, false);
      QVERIFY2(problem.isEmpty(), qPrintable(path + ": " + problem));
      QVERIFY2(meanRho(sure.mesh) >= meanRho(plain.mesh),
               qPrintable(path + QString(": mean radius ratio %1 < %2")
                                     .arg(meanRho(sure.mesh))
                                     .arg(meanRho(plain.mesh))));
      // Local: most of the front's triangles are still there.
      QVERIFY2(kept(plain.mesh, sure.mesh) > 0.8,
               qPrintable(path + ": kept " + QString::number(kept(plain.mesh, sure.mesh))));
      QVERIFY(sure.delaunay->steinerPoints > 0);
    }
  }

  void everySampleWithTheFrontAndDivideAndConquer() {
    for (const QString& path : polyFiles(FRONTMESH_SAMPLES)) {
      const Project project = readFile(path.toStdString());
      for (Algorithm algorithm : {Algorithm::AdvancingFront, Algorithm::DivideAndConquer}) {
        const MeshResult sure = front(project.domain, algorithm, 30);
        const QString problem = refinementProblem(sure, project.domain, 30.0, false);
        QVERIFY2(problem.isEmpty(), qPrintable(path + ": " + problem));
      }
    }
  }

  void aGoodMeshIsLeftAsTheFrontMadeIt() {
    const Project project = readFile(FRONTMESH_SAMPLES "/square_circle_hole.poly");
    const MeshResult plain = front(project.domain, Algorithm::AdvancingFront, 0);
    const MeshResult sure = front(project.domain, Algorithm::AdvancingFront, 28);
    QCOMPARE(sure.delaunay->steinerPoints, std::int64_t(0));
    QCOMPARE(sure.mesh.points, plain.mesh.points);
    QCOMPARE(kept(plain.mesh, sure.mesh), 1.0);
  }

  void randomPolygons() {
    for (const auto& random : fm::testing::randomDomainSet(10, 51, 400)) {
      const MeshResult sure = front(random.domain, Algorithm::AdvancingFront, 28);
      const QString problem = refinementProblem(sure, random.domain, 28.0, false);
      QVERIFY2(problem.isEmpty(),
               qPrintable(QString::fromStdString(random.description) + ": " + problem));
    }
  }

  void commandLineCountsTheSplits() {
    const QString out = QDir::tempPath() + "/fm_guarantee_florida.msh";
    const fm::test::CliRun r =
        fm::test::runCli({"mesh", FRONTMESH_TEST_DATA "/real/florida_10m.poly", "-o", out,
                          "--min-angle", "28", "--stats"});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
    QCOMPARE(o["algorithm"].toString(), QString("af"));
    const QJsonObject d = o["delaunay"].toObject();
    QVERIFY(d["segment_splits"].toInt() > 0);
    QVERIFY(d["steiner_points"].toInt() >= d["segment_splits"].toInt());
    QVERIFY(o["seconds"].toObject().contains("guarantee"));
    QCOMPARE(d["below_bound"].toInt(), d["below_bound_forced_by_input_angle"].toInt());
  }
};

QTEST_APPLESS_MAIN(TestDelaunayGuarantee)
#include "test_delaunay_guarantee.moc"
