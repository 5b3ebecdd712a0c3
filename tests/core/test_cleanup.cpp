#include <QTest>
#include <set>

#include "core/improve/improve_report.h"
#include "core/improve/mesh_cleanup.h"
#include "support/test_meshes.h"

using namespace fm;

#define VERIFY_IMPROVED(mesh, domain)                                    \
  do {                                                                   \
    const std::string problem = test::improvedMeshProblem(mesh, domain); \
    QVERIFY2(problem.empty(), problem.c_str());                          \
  } while (false)

namespace {

using Corners = std::array<std::pair<double, double>, 3>;

// The triangles as point triples, each rotated to start at its smallest point: a comparison
// that does not depend on vertex or triangle ids.
std::multiset<Corners> geometricTriangles(const TriMesh& mesh) {
  std::multiset<Corners> out;
  for (const Triangle& t : mesh.triangles) {
    Corners c;
    for (int k = 0; k < 3; ++k) c[k] = {mesh.point(t[k]).x(), mesh.point(t[k]).y()};
    std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());
    out.insert(c);
  }
  return out;
}

std::multiset<std::pair<std::pair<double, double>, std::pair<double, double>>> geometricSegments(
    const TriMesh& mesh) {
  std::multiset<std::pair<std::pair<double, double>, std::pair<double, double>>> out;
  for (const Segment& s : mesh.segments) {
    std::pair<double, double> a{mesh.point(s.a).x(), mesh.point(s.a).y()};
    std::pair<double, double> b{mesh.point(s.b).x(), mesh.point(s.b).y()};
    out.insert({std::min(a, b), std::max(a, b)});
  }
  return out;
}

// The interior vertex of the equilateral strip at row j, column i, and its right neighbour.
std::pair<int, int> latticeEdge(int nx, int i, int j) {
  return {j * (nx + 1) + i, j * (nx + 1) + i + 1};
}

CleanupOptions only(bool collapse, bool valence3, bool balance) {
  CleanupOptions options;
  options.collapseTinyEdges = collapse;
  options.removeValence3 = valence3;
  options.balanceValence = balance;
  return options;
}

}  // namespace

class TestCleanup : public QObject {
  Q_OBJECT

 private slots:
  void collapsesOneTinyEdge() {
    const int nx = 10;
    TriMesh mesh = test::equilateralStrip(nx, 8);
    const auto [v, w] = latticeEdge(nx, 4, 4);
    mesh.points[static_cast<size_t>(v)] += 0.9 * (mesh.point(w) - mesh.point(v));
    const Vec2 expected = 0.5 * (mesh.point(v) + mesh.point(w));
    const Domain domain = test::domainOf(mesh);
    const QualitySnapshot before = measureQuality(mesh);
    QCOMPARE(before.inverted, 0);
    const int points = mesh.numPoints(), triangles = mesh.numTriangles();

    MeshCleanup cleanup(mesh, only(true, false, false));
    const StepEvent event = cleanup.step();
    const LocalEdit& edit = std::get<LocalEdit>(event);
    QCOMPARE(edit.kind, LocalEdit::Kind::EdgeCollapse);
    QCOMPARE(edit.removedVertex, v);
    QCOMPARE(edit.position, expected);
    QCOMPARE(cleanup.mesh().point(edit.keptVertex), expected);
    QCOMPARE(cleanup.mesh().numPoints(), points - 1);
    QCOMPARE(cleanup.mesh().numTriangles(), triangles - 2);
    VERIFY_IMPROVED(cleanup.mesh(), domain);
    runToEnd(cleanup);
    QCOMPARE(cleanup.counts().collapses, std::int64_t(1));
    QVERIFY(measureQuality(cleanup.mesh()).minRadiusRatio > before.minRadiusRatio);
    QVERIFY(std::abs(cleanup.mesh().area() - TriMesh(test::equilateralStrip(nx, 8)).area()) < 1e-9);
  }

  void collapsesIntoAFixedVertexButNeverAConstrainedEdge() {
    // A free vertex next to the boundary merges into the boundary vertex, which stays put; two
    // boundary vertices close together are left alone.
    const int n = 8;
    TriMesh mesh = test::structuredRectangle(n, n);
    const int nearBottom = (n + 1) + 3;  // (3/8, 1/8), above bottom vertex 3
    mesh.points[static_cast<size_t>(nearBottom)].y() = 0.01;
    mesh.points[7].x() = 6.0 / 8 + 0.005;  // bottom vertex 7 crowds bottom vertex 6
    QCOMPARE(measureQuality(mesh).inverted, 0);
    const auto segments = geometricSegments(mesh);
    const Vec2 bottom3 = mesh.point(3);
    const Domain domain = test::domainOf(mesh);

    MeshCleanup cleanup(mesh, only(true, false, false));
    runToEnd(cleanup);
    QCOMPARE(cleanup.counts().collapses, std::int64_t(1));
    QVERIFY(geometricSegments(cleanup.mesh()) == segments);
    QCOMPARE(cleanup.mesh().point(3), bottom3);
    VERIFY_IMPROVED(cleanup.mesh(), domain);
  }

  void refusesACollapseThatWouldInvert() {
    // Vertex 0's shortest edge goes to (0, 0.1), but from there the ring edge (1.85, -0.75) to
    // (0.47, -0.18) faces away: merging into it would fold that triangle over.
    TriMesh mesh;
    mesh.addPoint(Vec2(0, 0));
    for (Vec2 p : {Vec2(0, 0.1), Vec2(-1.87, -0.7), Vec2(-2.43, -1.76), Vec2(-0.15, -0.48),
                   Vec2(1.85, -0.75), Vec2(0.47, -0.18)})
      mesh.addPoint(p);
    for (int i = 1; i <= 6; ++i) mesh.addTriangle(0, i, i % 6 + 1);
    test::addBoundarySegments(mesh);
    QCOMPARE(measureQuality(mesh).inverted, 0);
    MeshCleanup cleanup(mesh, only(true, false, false));
    runToEnd(cleanup);
    QCOMPARE(cleanup.counts().collapses, std::int64_t(0));
    QCOMPARE(cleanup.mesh().numTriangles(), 6);
    QCOMPARE(cleanup.mesh().point(0), Vec2(0, 0));
  }

  void removesValence3VerticesAndRenumbers() {
    const TriMesh lattice = test::equilateralStrip(8, 6);
    const Domain domain = test::domainOf(lattice);
    TriMesh mesh = lattice;
    test::splitAtCentroid(mesh, 20);
    test::splitAtCentroid(mesh, 41);
    const int points = mesh.numPoints(), triangles = mesh.numTriangles();
    MeshCleanup cleanup(mesh, only(false, true, false));
    const LocalEdit first = std::get<LocalEdit>(cleanup.step());
    QCOMPARE(first.kind, LocalEdit::Kind::VertexRemoval);
    QCOMPARE(first.removedVertex, points - 2);
    QCOMPARE(first.movedVertex, points - 1);  // the other new vertex takes the freed id
    QCOMPARE(cleanup.mesh().numPoints(), points - 1);
    QCOMPARE(cleanup.mesh().numTriangles(), triangles - 2);
    VERIFY_IMPROVED(cleanup.mesh(), domain);
    runToEnd(cleanup);
    QCOMPARE(cleanup.counts().vertexRemovals, std::int64_t(2));
    QCOMPARE(cleanup.mesh().numPoints(), lattice.numPoints());
    QVERIFY(geometricTriangles(cleanup.mesh()) == geometricTriangles(lattice));
    VERIFY_IMPROVED(cleanup.mesh(), domain);
  }

  void everyStepKeepsTheMeshValid_data() {
    QTest::addColumn<int>("seed");
    for (int seed = 1; seed <= 6; ++seed) QTest::newRow(std::to_string(seed).c_str()) << seed;
  }
  void everyStepKeepsTheMeshValid() {
    // A jittered mesh with an interior constraint, a hole, crowded vertices and valence-3
    // vertices: every step of the full cleanup leaves a valid mesh with the same segments.
    QFETCH(int, seed);
    const TriMesh mesh = test::crowdedMesh(static_cast<std::uint32_t>(seed));
    const auto segments = geometricSegments(mesh);
    const double area = mesh.area();
    const Domain domain = test::domainOf(mesh);
    const QualitySnapshot before = measureQuality(mesh);
    QCOMPARE(before.inverted, 0);

    MeshCleanup cleanup(mesh);
    int edits = 0;
    double progress = cleanup.progress();
    while (!cleanup.done()) {
      const StepEvent event = cleanup.step();
      QVERIFY(cleanup.progress() >= progress);
      progress = cleanup.progress();
      if (std::holds_alternative<LocalEdit>(event)) ++edits;
      VERIFY_IMPROVED(cleanup.mesh(), domain);
    }
    QVERIFY(edits > 0);
    QCOMPARE(edits, int(cleanup.counts().collapses + cleanup.counts().vertexRemovals));
    QVERIFY(cleanup.counts().vertexRemovals > 0);
    QVERIFY(cleanup.counts().collapses > 0);
    QVERIFY(cleanup.counts().flips > 0);
    QVERIFY(geometricSegments(cleanup.mesh()) == segments);
    QVERIFY(std::abs(cleanup.mesh().area() - area) < 1e-12);
    QCOMPARE(cleanup.progress(), 1.0);
  }

  void recordedEditsNameEverythingTheyChange() {
    // A viewer that copies only what the events name (the changed triangles, the kept and the
    // renumbered vertex, the flipped pair) and cuts its arrays to the mesh's counts draws the
    // operation's mesh after every step.
    MeshCleanup cleanup(test::crowdedMesh(3));
    cleanup.setRecording(true);
    TriMesh shown = cleanup.mesh();
    int edits = 0, flips = 0;
    while (!cleanup.done()) {
      const StepEvent event = cleanup.step();
      const TriMesh& mesh = cleanup.mesh();
      shown.points.resize(mesh.points.size());
      shown.triangles.resize(mesh.triangles.size());
      if (const auto* edit = std::get_if<LocalEdit>(&event)) {
        ++edits;
        QVERIFY(!edit->changedTriangles.empty());
        for (int t : edit->changedTriangles)
          shown.triangles[static_cast<size_t>(t)] = mesh.triangle(t);
        for (int v : {edit->keptVertex, edit->removedVertex})
          if (v >= 0 && v < mesh.numPoints()) shown.points[static_cast<size_t>(v)] = mesh.point(v);
      } else if (const auto* flip = std::get_if<EdgeFlip>(&event)) {
        ++flips;
        for (int t : {flip->t0, flip->t1})
          shown.triangles[static_cast<size_t>(t)] = mesh.triangle(t);
      }
      QVERIFY(shown.points == mesh.points);
      QVERIFY(shown.triangles == mesh.triangles);
    }
    QVERIFY(edits > 5);
    QVERIFY(flips > 0);

    // Without recording, the batch path does not pay for the list.
    MeshCleanup batch(test::crowdedMesh(3));
    while (!batch.done()) {
      const StepEvent event = batch.step();
      if (const auto* edit = std::get_if<LocalEdit>(&event))
        QVERIFY(edit->changedTriangles.empty());
    }
    QVERIFY(batch.mesh().points == cleanup.mesh().points);
  }
};

QTEST_APPLESS_MAIN(TestCleanup)
#include "test_cleanup.moc"
