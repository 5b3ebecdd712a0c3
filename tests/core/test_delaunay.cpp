// The incremental constrained Delaunay triangulation and `--algorithm cdt`: exact empty circles,
// the constrained-Delaunay property with visibility, conforming meshes of every sample, real
// outline and random domain, and the degenerate inputs (collinear runs, cocircular grids,
// points 1 ulp apart, tiny and huge coordinates).
#include <QDir>
#include <QTest>
#include <cmath>
#include <memory>

#include "core/delaunay/delaunay_mesher.h"
#include "core/delaunay/delaunay_triangulation.h"
#include "core/delaunay/insertion_order.h"
#include "core/domain/domain_topology.h"
#include "core/domain/validate.h"
#include "core/geometry/predicates.h"
#include "core/io/file_io.h"
#include "core/mesh/verify_topology.h"
#include "core/operation/step_timeline.h"
#include "core/pipeline/mesh_pipeline.h"
#include "support/delaunay_checks.h"
#include "support/random_domains.h"
#include "support/test_files.h"

using namespace fm;
using fm::test::polyFiles;
using fm::testing::constrainedDelaunayViolation;
using fm::testing::emptyCircleViolation;

namespace {

// Every live triangle of the kernel is counter-clockwise and locally Delaunay across every
// unconstrained edge (the enclosing corners included: it is the exact Delaunay triangulation
// of the points and those corners).
QString kernelProblem(const DelaunayTriangulation& dt) {
  for (int t = 0; t < dt.numSlots(); ++t) {
    if (!dt.alive(t)) continue;
    const auto& c = dt.corners(t);
    if (!(orient2d(dt.point(c[0]), dt.point(c[1]), dt.point(c[2])) > 0))
      return QString("triangle %1 is not counter-clockwise").arg(t);
    for (int i = 0; i < 3; ++i) {
      const int u = dt.neighbour(t, i);
      if (u < 0) continue;
      if (dt.neighbour(u, 0) != t && dt.neighbour(u, 1) != t && dt.neighbour(u, 2) != t)
        return QString("triangles %1 and %2 disagree on their adjacency").arg(t).arg(u);
      if (dt.constrained(t, i)) continue;
      for (int v : dt.corners(u))
        if (v != c[(i + 1) % 3] && v != c[(i + 2) % 3] &&
            incircle(dt.point(c[0]), dt.point(c[1]), dt.point(c[2]), dt.point(v)) > 0)
          return QString("vertex %1 inside the circle of triangle %2").arg(v).arg(t);
    }
  }
  return {};
}

TriMesh meshWith(const Domain& domain, Algorithm algorithm, double minAngle = 20.0) {
  MeshOptions options;
  options.algorithm = algorithm;
  options.delaunay.minAngle = minAngle;
  MeshResult result = meshDomain(domain, options);
  if (!result.ok())
    throw std::runtime_error(result.error ? result.error->message : "invalid domain");
  return std::move(result.mesh);
}

QString meshProblem(const TriMesh& mesh, const Domain& domain) {
  const TopologyReport report = verifyTopology(mesh, domain);
  if (!report.ok()) return QString::fromStdString(report.summary(3));
  for (size_t v = 0; v < domain.vertices.size(); ++v)
    if (mesh.points[v] != domain.vertices[v].position)
      return QString("mesh vertex %1 is not domain vertex %1").arg(v);
  if (const std::string e = emptyCircleViolation(mesh); !e.empty())
    return QString::fromStdString(e);
  return {};
}

Domain square(int perSide, double scale = 1.0) {
  std::vector<Vec2> loop;
  for (int i = 0; i < perSide; ++i) loop.push_back(scale * Vec2(double(i) / perSide, 0));
  for (int i = 0; i < perSide; ++i) loop.push_back(scale * Vec2(1, double(i) / perSide));
  for (int i = 0; i < perSide; ++i) loop.push_back(scale * Vec2(1 - double(i) / perSide, 1));
  for (int i = 0; i < perSide; ++i) loop.push_back(scale * Vec2(0, 1 - double(i) / perSide));
  Domain d;
  d.addLoop(loop, 1);
  return d;
}

Domain scaled(const Domain& domain, double factor) {
  Domain d = domain;
  for (DomainVertex& v : d.vertices) v.position *= factor;
  for (Vec2& h : d.holes) h *= factor;
  for (Region& r : d.regions) {
    r.point *= factor;
    if (r.maxArea > 0) r.maxArea *= factor * factor;
  }
  return d;
}

}  // namespace

class TestDelaunay : public QObject {
  Q_OBJECT

 private slots:
  void brioOrderIsAPermutationAndDeterministic() {
    fm::testing::SplitMix64 rng(7);
    std::vector<Vec2> points;
    for (int i = 0; i < 1000; ++i) points.emplace_back(rng.uniform(), rng.uniform());
    const std::vector<int> order = brioOrder(points);
    std::vector<int> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    for (int i = 0; i < 1000; ++i) QCOMPARE(sorted[static_cast<size_t>(i)], i);
    QCOMPARE(brioOrder(points), order);
    // Neighbours along the curve are close: a Hilbert order, not a random one.
    double walk = 0.0;
    for (size_t i = 1; i < order.size(); ++i)
      walk += (points[static_cast<size_t>(order[i])] - points[static_cast<size_t>(order[i - 1])])
                  .norm();
    QVERIFY2(walk < 150.0, qPrintable(QString::number(walk)));  // random order: about 520
  }

  void randomPointsAreDelaunayAndDuplicatesFound() {
    fm::testing::SplitMix64 rng(3);
    BBox box;
    box.extend(Vec2(0, 0));
    box.extend(Vec2(1, 1));
    DelaunayTriangulation dt(box);
    std::vector<Vec2> points;
    for (int i = 0; i < 3000; ++i) points.emplace_back(rng.uniform(), rng.uniform());
    for (int i : brioOrder(points)) {
      const auto inserted = dt.insert(points[static_cast<size_t>(i)]);
      QVERIFY(inserted.vertex >= DelaunayTriangulation::kFirstVertex && !inserted.existing);
    }
    // Euler: the points and the three corners, no point on the enclosing triangle's edges.
    QCOMPARE(dt.numTriangles(), 2 * (3000 + 3) - 2 - 3);
    QVERIFY2(kernelProblem(dt).isEmpty(), qPrintable(kernelProblem(dt)));
    for (int i = 0; i < 50; ++i) {
      const auto again = dt.insert(points[static_cast<size_t>(i * 7)]);
      QVERIFY(again.existing);
      QCOMPARE(dt.point(again.vertex), points[static_cast<size_t>(i * 7)]);
    }
    QCOMPARE(dt.numVertices(), 3000 + 3);
  }

  void collinearRunsAndCocircularGrids() {
    BBox box;
    box.extend(Vec2(-1, -1));
    box.extend(Vec2(20, 20));
    DelaunayTriangulation line(box);
    for (int i = 0; i < 200; ++i) line.insert(Vec2(0.1 * (i * 37 % 200), 0.05 * (i * 37 % 200)));
    line.insert(Vec2(3, 9));
    QVERIFY2(kernelProblem(line).isEmpty(), qPrintable(kernelProblem(line)));

    DelaunayTriangulation grid(box);
    std::vector<Vec2> points;
    for (int i = 0; i < 20; ++i)
      for (int j = 0; j < 20; ++j) points.emplace_back(i, j);
    for (int i : brioOrder(points)) grid.insert(points[static_cast<size_t>(i)]);
    QVERIFY2(kernelProblem(grid).isEmpty(), qPrintable(kernelProblem(grid)));
  }

  void constraintsCutThroughAndSplitAtVerticesOnThem() {
    BBox box;
    box.extend(Vec2(0, 0));
    box.extend(Vec2(10, 10));
    DelaunayTriangulation dt(box);
    std::vector<int> ids;
    for (int i = 0; i <= 10; ++i)
      for (int j = 0; j <= 10; ++j) ids.push_back(dt.insert(Vec2(i, j + 0.5 * (i % 2))).vertex);
    const int a = dt.insert(Vec2(0.25, 6.3)).vertex;
    const int b = dt.insert(Vec2(3.75, 9.1)).vertex;
    QVERIFY(dt.insertConstraint(a, b, 7));
    QVERIFY2(kernelProblem(dt).isEmpty(), qPrintable(kernelProblem(dt)));
    // The constraint is a chain of labelled edges from a to b, along ab.
    int constrainedEdges = 0;
    for (int t = 0; t < dt.numSlots(); ++t)
      for (int i = 0; dt.alive(t) && i < 3; ++i)
        if (dt.constrained(t, i)) {
          QCOMPARE(dt.label(t, i), 7);
          const auto& c = dt.corners(t);
          QCOMPARE(orient2d(dt.point(a), dt.point(b), dt.point(c[(i + 1) % 3])), 0.0);
          ++constrainedEdges;
        }
    QCOMPARE(constrainedEdges, 2);  // one edge, both sides
    // Through vertices: the diagonal of the even columns meets (0, 0), (2, 2), (4, 4)...
    const int c = ids[0], d = ids[static_cast<size_t>(10 * 11 + 10)];
    QVERIFY(dt.insertConstraint(c, d, 8));
    QVERIFY2(kernelProblem(dt).isEmpty(), qPrintable(kernelProblem(dt)));
    QVERIFY(dt.findEdge(c, ids[static_cast<size_t>(2 * 11 + 2)]).first >= 0 ||
            dt.findEdge(ids[static_cast<size_t>(2 * 11 + 2)], c).first >= 0);
    // A point on a constraint splits it; both halves keep the label.
    const auto on = dt.insert(Vec2(1, 1));
    QVERIFY(on.onConstraint);
    const auto [t, i] = dt.findEdge(c, on.vertex);
    QVERIFY(t >= 0);
    QCOMPARE(dt.label(t, i), 8);
    // A constraint across another one is refused.
    QVERIFY(
        !dt.insertConstraint(ids[static_cast<size_t>(10)], ids[static_cast<size_t>(10 * 11)], 9));
  }

  void cdtOfEverySampleAndRealOutline() {
    QStringList paths = polyFiles(FRONTMESH_SAMPLES) + polyFiles(FRONTMESH_TEST_DATA "/real");
    QVERIFY(paths.size() >= 20);
    for (const QString& path : paths) {
      const Project project = readFile(path.toStdString());
      const TriMesh mesh = meshWith(project.domain, Algorithm::ConstrainedDelaunay);
      QVERIFY2(meshProblem(mesh, project.domain).isEmpty(),
               qPrintable(path + ": " + meshProblem(mesh, project.domain)));
      // No Steiner points: the mesh's vertices are the domain's.
      QCOMPARE(mesh.numPoints(), static_cast<int>(project.domain.vertices.size()));
    }
  }

  void cdtHasTheConstrainedDelaunayPropertyWithVisibility() {
    for (const char* name : {"/interior_constraint.poly", "/e_shape.poly", "/narrow_slit.poly"}) {
      const Project project = readFile(std::string(FRONTMESH_SAMPLES) + name);
      const TriMesh mesh = meshWith(project.domain, Algorithm::ConstrainedDelaunay);
      const std::string problem = constrainedDelaunayViolation(mesh);
      QVERIFY2(problem.empty(), qPrintable(QString(name) + ": " + QString::fromStdString(problem)));
    }
  }

  void cdtOfRandomDomains() {
    for (const auto& random : fm::testing::randomDomainSet(15, 11, 400)) {
      const TriMesh mesh = meshWith(random.domain, Algorithm::ConstrainedDelaunay);
      QVERIFY2(meshProblem(mesh, random.domain).isEmpty(),
               qPrintable(QString::fromStdString(random.description) + ": " +
                          meshProblem(mesh, random.domain)));
    }
  }

  void cocircularGridDomainHasThePinnedCount() {
    // A 12 x 12 grid of isolated vertices inside a square whose sides carry the grid's points:
    // every cell is a cocircular quad, two triangles each.
    Domain d = square(11);
    for (int i = 1; i < 11; ++i)
      for (int j = 1; j < 11; ++j) d.addVertex(Vec2(i / 11.0, j / 11.0));
    const TriMesh mesh = meshWith(d, Algorithm::ConstrainedDelaunay);
    QVERIFY2(meshProblem(mesh, d).isEmpty(), qPrintable(meshProblem(mesh, d)));
    QCOMPARE(mesh.numTriangles(), 2 * 11 * 11);
  }

  void pointsOneUlpApartAndExtremeScales() {
    Domain d = square(8);
    const Vec2 p(0.5, 0.5);
    d.addVertex(p);
    d.addVertex(Vec2(std::nextafter(0.5, 1.0), 0.5));
    d.addVertex(Vec2(0.5, std::nextafter(0.5, 1.0)));
    d.addVertex(Vec2(std::nextafter(0.5, 0.0), std::nextafter(0.5, 0.0)));
    QVERIFY(!hasErrors(validate(d)));
    const TriMesh mesh = meshWith(d, Algorithm::ConstrainedDelaunay);
    QVERIFY2(meshProblem(mesh, d).isEmpty(), qPrintable(meshProblem(mesh, d)));
    const Project e = readFile(std::string(FRONTMESH_SAMPLES) + "/plate_with_holes.poly");
    for (double factor : {1e-6, 1e6}) {
      const Domain s = scaled(e.domain, factor);
      const TriMesh m = meshWith(s, Algorithm::ConstrainedDelaunay);
      QVERIFY2(meshProblem(m, s).isEmpty(), qPrintable(meshProblem(m, s)));
      QCOMPARE(m.numTriangles(), meshWith(e.domain, Algorithm::ConstrainedDelaunay).numTriangles());
    }
  }

  void stepsCloneAndReplay() {
    const Project project = readFile(std::string(FRONTMESH_SAMPLES) + "/interior_constraint.poly");
    auto domain = std::make_shared<const Domain>(project.domain);
    auto topology = std::make_shared<const DomainTopology>(analyseTopology(*domain));
    DelaunayMesher mesher(domain, topology, DelaunayMesher::Mode::Triangulate);
    mesher.setRecording(true);
    QCOMPARE(mesher.plannedSteps(),
             static_cast<std::int64_t>(domain->vertices.size() + domain->segments.size() + 1));
    int insertions = 0, recoveries = 0;
    std::unique_ptr<Operation> copy;
    std::int64_t steps = 0;
    while (!mesher.done()) {
      if (steps == 40) copy = mesher.clone();
      const StepEvent event = mesher.step();
      ++steps;
      QVERIFY(!std::holds_alternative<OperationError>(event));
      if (const auto* insertion = std::get_if<InsertionStep>(&event)) {
        QCOMPARE(insertion->reason, InsertionStep::Reason::InputVertex);
        QCOMPARE(insertion->position, domain->point(insertion->vertex));
        ++insertions;
      }
      if (std::holds_alternative<SegmentRecovery>(event)) ++recoveries;
    }
    QCOMPARE(steps, mesher.plannedSteps());
    QCOMPARE(insertions, static_cast<int>(domain->vertices.size()));
    QCOMPARE(recoveries, static_cast<int>(domain->segments.size()));
    QVERIFY(copy);
    while (!copy->done()) copy->step();
    QCOMPARE(copy->mesh().triangles, mesher.mesh().triangles);
    QVERIFY(verifyTopology(mesher.mesh(), *domain).ok());
  }
};

QTEST_APPLESS_MAIN(TestDelaunay)
#include "test_delaunay.moc"
