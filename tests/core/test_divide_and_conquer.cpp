// Divide and conquer: conforming meshes of the samples and the random set, the same mesh for any
// thread count, a well-formed partition event stream, and the empty zone's effect on the merge
// zones (seed 000, slide 27).
#include <QTest>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <thread>

#include "core/domain/domain_topology.h"
#include "core/domain/validate.h"
#include "core/io/file_io.h"
#include "core/mesh/verify_topology.h"
#include "core/operation/step_timeline.h"
#include "core/partition/divide_and_conquer.h"
#include "core/pipeline/make_mesher.h"
#include "core/pipeline/mesh_pipeline.h"
#include "core/quality/triangle_quality.h"
#include "core/sizing/domain_size_field.h"
#include "support/random_domains.h"
#include "support/test_domains.h"

using namespace fm;
using fm::test::squareMinusCircle;

namespace {

std::string samplePath(const QString& name) {
  return std::string(FRONTMESH_SAMPLES) + "/" + name.toStdString();
}

MeshOptions dcOptions(double leafTriangles, double emptyZone = PartitionOptions{}.emptyZone,
                      int threads = 0, bool cleanup = false) {
  MeshOptions options;
  options.algorithm = Algorithm::DivideAndConquer;
  options.partition.leafTriangles = leafTriangles;
  options.partition.emptyZone = emptyZone;
  options.threads = threads;
  options.cleanup = cleanup;
  return options;
}

QString failure(const MeshResult& result) {
  if (result.error) return QString::fromStdString(result.error->message);
  return result.ok() ? QString() : QString("status %1").arg(static_cast<int>(result.status));
}

bool strictlyInside(const BBox& box, const Vec2& p) {
  return p.x() > box.min.x() && p.x() < box.max.x() && p.y() > box.min.y() && p.y() < box.max.y();
}

// The neighbour table and constrained edges kept while assembling are the ones a rebuild gives.
QString checkAdjacency(const TriMesh& mesh) {
  TriMesh rebuilt = mesh;
  rebuilt.buildAdjacency();
  if (mesh.neighbours != rebuilt.neighbours) return "the neighbour table differs from a rebuild";
  if (mesh.constrainedEdges != rebuilt.constrainedEdges)
    return "the constrained edges differ from a rebuild";
  return {};
}

// Every triangle tagged with a node of the tree and strictly inside that node's box.
QString checkTags(const TriMesh& mesh, const PartitionTree& tree) {
  if (mesh.tags.size() != mesh.triangles.size()) return "one tag per triangle expected";
  for (int t = 0; t < mesh.numTriangles(); ++t) {
    const int tag = mesh.tags[static_cast<size_t>(t)];
    if (tag < 1 || tag > tree.size()) return QString("triangle %1 has tag %2").arg(t).arg(tag);
    const PartitionNode& node = tree.node(tag);
    if (!node.walled) continue;
    for (int v : mesh.triangle(t))
      if (!strictlyInside(node.box, mesh.point(v)))
        return QString("triangle %1 of node %2 leaves its box").arg(t).arg(tag);
  }
  return {};
}

struct ZoneQuality {
  double leafMean = 0, mergeMean = 0;
  int leafCount = 0, mergeCount = 0;
};

ZoneQuality zoneQuality(const TriMesh& mesh, const PartitionTree& tree) {
  ZoneQuality q;
  for (int t = 0; t < mesh.numTriangles(); ++t) {
    const Triangle& tri = mesh.triangle(t);
    const double rho = radiusRatio(mesh.point(tri[0]), mesh.point(tri[1]), mesh.point(tri[2]));
    if (tree.node(mesh.tags[static_cast<size_t>(t)]).leaf()) {
      q.leafMean += rho;
      ++q.leafCount;
    } else {
      q.mergeMean += rho;
      ++q.mergeCount;
    }
  }
  q.leafMean /= std::max(1, q.leafCount);
  q.mergeMean /= std::max(1, q.mergeCount);
  return q;
}

std::vector<PartitionEvent> runEvents(DivideAndConquer& dc) {
  std::vector<PartitionEvent> events;
  while (!dc.done()) {
    StepEvent event = dc.step();
    if (auto* p = std::get_if<PartitionEvent>(&event)) events.push_back(std::move(*p));
    if (auto* e = std::get_if<OperationError>(&event)) qWarning("%s", e->message.c_str());
  }
  return events;
}

}  // namespace

class TestDivideAndConquer : public QObject {
  Q_OBJECT

 private slots:
  void samplesMesh_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<double>("leafTriangles");
    for (const QString& name : QDir(FRONTMESH_SAMPLES).entryList({"*.poly"}, QDir::Files))
      for (double leaf : {150.0, 600.0, PartitionOptions{}.leafTriangles})
        QTest::newRow(qPrintable(QString("%1 leaf %2").arg(name).arg(leaf))) << name << leaf;
  }
  void samplesMesh() {
    QFETCH(QString, name);
    QFETCH(double, leafTriangles);
    const Domain domain = readFile(samplePath(name)).domain;
    for (bool cleanup : {false, true}) {
      const MeshResult result = meshDomain(domain, dcOptions(leafTriangles, 1.0, 0, cleanup));
      QVERIFY2(result.ok(), qPrintable(failure(result)));
      const TopologyReport report = verifyTopology(result.mesh, domain);
      QVERIFY2(report.ok(), report.summary().c_str());
      QVERIFY(result.partition);
      if (!cleanup) {
        const QString tags = checkTags(result.mesh, *result.partition);
        QVERIFY2(tags.isEmpty(), qPrintable(tags));
        const QString adjacency = checkAdjacency(result.mesh);
        QVERIFY2(adjacency.isEmpty(), qPrintable(adjacency));
      }
    }
  }

  void randomPolygonsMesh_data() {
    QTest::addColumn<int>("index");
    for (int i = 0; i < 100; ++i) QTest::newRow(qPrintable(QString("domain %1").arg(i))) << i;
  }
  void randomPolygonsMesh() {
    QFETCH(int, index);
    static const std::vector<testing::RandomDomain> domains = testing::randomDomainSet(100);
    const testing::RandomDomain& random = domains[static_cast<size_t>(index)];
    const Domain& domain = random.domain;
    QVERIFY2(!hasErrors(validate(domain)), random.description.c_str());
    for (double emptyZone : {0.0, 1.0}) {
      const MeshResult result = meshDomain(domain, dcOptions(120, emptyZone));
      QVERIFY2(result.ok(),
               qPrintable(QString::fromStdString(random.description) + ": " + failure(result)));
      QVERIFY(result.partition->size() > 1);
      const TopologyReport report = verifyTopology(result.mesh, domain);
      QVERIFY2(report.ok(), (random.description + ": " + report.summary()).c_str());
      const QString tags = checkTags(result.mesh, *result.partition);
      QVERIFY2(tags.isEmpty(), qPrintable(tags));
      const QString adjacency = checkAdjacency(result.mesh);
      QVERIFY2(adjacency.isEmpty(), qPrintable(adjacency));
    }
  }

  void threadCountDoesNotChangeTheMesh_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<double>("leafTriangles");
    QTest::newRow("plate_with_holes") << "plate_with_holes.poly" << 800.0;
    QTest::newRow("naca0012") << "naca0012.poly" << 200.0;
    QTest::newRow("square minus circle") << "" << 800.0;
  }
  void threadCountDoesNotChangeTheMesh() {
    QFETCH(QString, name);
    QFETCH(double, leafTriangles);
    const Domain domain =
        name.isEmpty() ? squareMinusCircle(0.008) : readFile(samplePath(name)).domain;
    const MeshResult one = meshDomain(domain, dcOptions(leafTriangles, 1.0, 1, true));
    const MeshResult two = meshDomain(domain, dcOptions(leafTriangles, 1.0, 2, true));
    QVERIFY2(one.ok(), qPrintable(failure(one)));
    QVERIFY2(two.ok(), qPrintable(failure(two)));
    QVERIFY(one.partition->size() >= 7);
    QCOMPARE(one.mesh.points, two.mesh.points);
    QCOMPARE(one.mesh.triangles, two.mesh.triangles);
    QCOMPARE(one.mesh.tags, two.mesh.tags);
    QCOMPARE(one.steps, two.steps);
  }

  // A node's triangles are freed once they are in the mesh, its exposed edges once its parent is:
  // after a run only the nodes' points are left (their own and copies of their inputs, with room
  // to grow), here 45 bytes per mesh vertex; before, its triangles stayed too (172 bytes).
  void finishedNodesFreeTheirWork() {
    const Domain domain = readFile(samplePath("plate_with_holes.poly")).domain;
    const DomainTopology topology = analyseTopology(domain);
    const auto size = makeSizeField(domain, topology, SizeOptions{});
    DivideAndConquer dc(domain, topology, size, {}, PartitionOptions{300, 1.0}, 1);
    QVERIFY(dc.tree().leafCount() >= 8);
    runEvents(dc);
    QVERIFY(dc.done() && !dc.failed());
    const std::size_t points = 4 * sizeof(Vec2) * static_cast<size_t>(dc.mesh().numPoints());
    QVERIFY2(
        dc.heldBytes() <= points,
        qPrintable(QString("%1 bytes held, %2 expected at most").arg(dc.heldBytes()).arg(points)));
  }

  void eventStreamIsWellFormed() {
    const Domain domain = readFile(samplePath("plate_with_holes.poly")).domain;
    const DomainTopology topology = analyseTopology(domain);
    const auto size = makeSizeField(domain, topology, SizeOptions{});
    DivideAndConquer dc(domain, topology, size, {}, PartitionOptions{300, 1.0}, 2);
    const PartitionTree& tree = dc.tree();
    QVERIFY(tree.leafCount() >= 8);
    const int expectedEvents = (tree.size() - tree.leafCount()) + 2 * tree.size();
    QCOMPARE(dc.eventCount(), expectedEvents);

    std::vector<PartitionEvent> events;
    std::vector<int> started(static_cast<size_t>(tree.size() + 1), 0),
        ended(static_cast<size_t>(tree.size() + 1), 0);
    std::vector<char> triangleSeen;
    double lastProgress = 0.0;
    bool leavesOver = false, cutsOver = false;
    int open = 0;  // the node whose start has not been ended yet
    int cuts = 0, lastCutDepth = 0;
    std::set<int> cutSeen;
    while (!dc.done()) {
      const int trianglesBefore = dc.mesh().numTriangles();
      const StepEvent stepped = dc.step();
      const PartitionEvent* e = std::get_if<PartitionEvent>(&stepped);
      QVERIFY(e);
      QVERIFY(e->node >= 1 && e->node <= tree.size());
      const PartitionNode& node = tree.node(e->node);
      QCOMPARE(e->parent, node.parent);
      QCOMPARE(e->depth, node.depth);
      QVERIFY(dc.progress() >= lastProgress);
      lastProgress = dc.progress();
      using Kind = PartitionEvent::Kind;
      switch (e->kind) {
        case Kind::Cut:
          QVERIFY(!cutsOver);
          QVERIFY(!node.leaf());
          QCOMPARE(e->axis, node.axis);
          QCOMPARE(e->position, node.cut);
          QVERIFY(e->position > e->box.min[e->axis] && e->position < e->box.max[e->axis]);
          QVERIFY(e->zoneWidth > 0);
          // Breadth first: a node's cut after its parent's, at most one level deeper than the
          // previous cut.
          if (node.parent > 0) QVERIFY(cutSeen.count(node.parent));
          QVERIFY(node.depth >= lastCutDepth && node.depth <= lastCutDepth + 1);
          lastCutDepth = node.depth;
          cutSeen.insert(e->node);
          ++cuts;
          break;
        case Kind::LeafStart:
        case Kind::MergeStart:
          cutsOver = true;
          QCOMPARE(open, 0);
          QCOMPARE(e->kind == Kind::LeafStart, node.leaf());
          if (e->kind == Kind::MergeStart) {
            leavesOver = true;
            for (int c : node.children) QCOMPARE(ended[static_cast<size_t>(c)], 1);
          } else {
            QVERIFY(!leavesOver);
          }
          QCOMPARE(started[static_cast<size_t>(e->node)]++, 0);
          open = e->node;
          for (const auto& [a, b] : e->front)
            QVERIFY(a >= 0 && b >= 0 && a < dc.mesh().numPoints() && b < dc.mesh().numPoints());
          QCOMPARE(dc.mesh().numTriangles(), trianglesBefore);
          break;
        case Kind::LeafEnd:
        case Kind::MergeEnd: {
          QCOMPARE(open, e->node);
          open = 0;
          QCOMPARE(ended[static_cast<size_t>(e->node)]++, 0);
          QCOMPARE(e->trianglesMade, static_cast<int>(e->triangleIds.size()));
          QCOMPARE(dc.mesh().numTriangles(), trianglesBefore + e->trianglesMade);
          triangleSeen.resize(static_cast<size_t>(dc.mesh().numTriangles()), 0);
          for (int t : e->triangleIds) {
            QCOMPARE(dc.mesh().tags[static_cast<size_t>(t)], e->node);
            QCOMPARE(triangleSeen[static_cast<size_t>(t)]++, char(0));
          }
          if (node.leaf() && !node.seeded) QVERIFY(e->trianglesMade > 0);
          if (e->node == 1) QVERIFY(e->front.empty());  // the root closes the mesh
          for (const auto& [a, b] : e->front)
            QVERIFY(a >= 0 && b >= 0 && a < dc.mesh().numPoints() && b < dc.mesh().numPoints());
          break;
        }
      }
      events.push_back(*e);
    }
    QVERIFY(!dc.failed());
    QCOMPARE(static_cast<int>(events.size()), expectedEvents);
    QCOMPARE(cuts, tree.size() - tree.leafCount());
    for (int id = 1; id <= tree.size(); ++id) {
      QCOMPARE(started[static_cast<size_t>(id)], 1);
      QCOMPARE(ended[static_cast<size_t>(id)], 1);
    }
    QCOMPARE(static_cast<int>(triangleSeen.size()), dc.mesh().numTriangles());
    QCOMPARE(events.back().kind, PartitionEvent::Kind::MergeEnd);
    QCOMPARE(events.back().node, 1);
    QCOMPARE(dc.progress(), 1.0);
    QVERIFY(dc.mesh().hasAdjacency());
    const TopologyReport report = verifyTopology(dc.mesh(), domain);
    QVERIFY2(report.ok(), report.summary().c_str());

    // The same stream on one thread.
    DivideAndConquer serial(domain, topology, size, {}, PartitionOptions{300, 1.0}, 1);
    const std::vector<PartitionEvent> again = runEvents(serial);
    QCOMPARE(again.size(), events.size());
    for (size_t i = 0; i < events.size(); ++i) {
      QCOMPARE(again[i].kind, events[i].kind);
      QCOMPARE(again[i].node, events[i].node);
      QCOMPARE(again[i].triangleIds, events[i].triangleIds);
      QCOMPARE(again[i].front, events[i].front);
    }
  }

  void cutsAlternateAndBoxesTile() {
    const Domain domain = squareMinusCircle(0.01);
    const DomainTopology topology = analyseTopology(domain);
    const UniformSizeField size(0.01);
    const PartitionTree tree = buildPartitionTree(domain, topology, size, {1000, 1.0});
    QVERIFY(tree.leafCount() >= 8);
    QVERIFY(std::abs(tree.expectedTriangles - topology.meshedArea / (0.4330127 * 1e-4)) <
            1e-3 * tree.expectedTriangles);
    double leafArea = 0;
    for (const PartitionNode& n : tree.nodes) {
      if (n.leaf()) {
        leafArea += n.box.size().x() * n.box.size().y();
        QVERIFY(n.expectedTriangles <= 1000);
        continue;
      }
      const PartitionNode& low = tree.node(n.children[0]);
      const PartitionNode& high = tree.node(n.children[1]);
      QCOMPARE(low.box.max[n.axis], n.cut);
      QCOMPARE(high.box.min[n.axis], n.cut);
      // Each child's wall is its box less an empty zone beside the cut, inside its parent's wall.
      QCOMPARE(low.wall.max[n.axis], n.cut - n.zoneWidth);
      QCOMPARE(high.wall.min[n.axis], n.cut + n.zoneWidth);
      QVERIFY(std::abs(n.zoneWidth - 0.01) < 1e-12);
      for (const PartitionNode* c : {&low, &high}) {
        QCOMPARE(c->parent, n.id);
        QCOMPARE(c->depth, n.depth + 1);
        if (!c->leaf()) QCOMPARE(c->axis, 1 - n.axis);
        QVERIFY(c->wall.min.x() >= n.wall.min.x() && c->wall.max.x() <= n.wall.max.x());
        QVERIFY(c->wall.min.y() >= n.wall.min.y() && c->wall.max.y() <= n.wall.max.y());
        QVERIFY(c->id > n.id);
      }
      // Near the front-node median: neither side is tiny.
      const double share = (n.cut - n.box.min[n.axis]) / n.box.size()[n.axis];
      QVERIFY(share >= 0.25 && share <= 0.75);
      // The area splits exactly.
      QVERIFY(std::abs(regionAreaInBox(domain, topology, n.box) -
                       regionAreaInBox(domain, topology, low.box) -
                       regionAreaInBox(domain, topology, high.box)) < 1e-12);
    }
    const BBox rootBox = tree.root().box;
    QVERIFY(std::abs(leafArea - rootBox.size().x() * rootBox.size().y()) < 1e-9);
    QVERIFY(std::abs(regionAreaInBox(domain, topology, rootBox) - topology.meshedArea) < 1e-12);
    // Each front edge belongs to exactly one node.
    size_t owned = 0;
    for (const PartitionNode& n : tree.nodes) owned += n.edges.size();
    QCOMPARE(owned, topology.boundaryEdges.size());
  }

  void areaInBoxIsExact() {
    // The unit square minus the square hole [0.25, 0.75]^2.
    Domain domain;
    domain.addLoop({Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)}, 1);
    domain.addLoop({Vec2(0.25, 0.25), Vec2(0.25, 0.75), Vec2(0.75, 0.75), Vec2(0.75, 0.25)}, 2);
    domain.holes.push_back(Vec2(0.5, 0.5));
    const DomainTopology topology = analyseTopology(domain);
    auto area = [&](double x0, double y0, double x1, double y1) {
      return regionAreaInBox(domain, topology, BBox{Vec2(x0, y0), Vec2(x1, y1)});
    };
    QVERIFY(std::abs(area(-1, -1, 2, 2) - 0.75) < 1e-15);
    QVERIFY(std::abs(area(0.5, 0.5, 2, 2) - 0.1875) < 1e-15);  // a quarter
    QVERIFY(std::abs(area(0.3, 0.3, 0.7, 0.7)) < 1e-15);       // inside the hole
    QVERIFY(std::abs(area(0.1, 0.1, 0.3, 0.3) - (0.04 - 0.0025)) < 1e-15);
    QVERIFY(std::abs(area(2, 2, 3, 3)) < 1e-15);
    QVERIFY(insideRegion(domain, topology, Vec2(0.1, 0.5)));
    QVERIFY(!insideRegion(domain, topology, Vec2(0.5, 0.5)));
    QVERIFY(!insideRegion(domain, topology, Vec2(1.5, 0.5)));
  }

  void emptyLeavesAreSeeded() {
    // A big square with only its boundary: the inner leaves have no front and grow from a seed.
    Domain domain;
    domain.addLoop(test::unitSquareLoop(60), 1);
    const MeshResult result = meshDomain(domain, dcOptions(150));
    QVERIFY2(result.ok(), qPrintable(failure(result)));
    int seeded = 0;
    for (const PartitionNode& node : result.partition->nodes) {
      if (!node.seeded) continue;
      ++seeded;
      QVERIFY(node.leaf() && node.edges.empty() && node.obstacles.empty());
      // Its first triangle is the seed: equilateral at the wall's centre.
      int first = -1;
      for (int t = 0; t < result.mesh.numTriangles() && first < 0; ++t)
        if (result.mesh.tags[static_cast<size_t>(t)] == node.id) first = t;
      QVERIFY(first >= 0);
      const Triangle& tri = result.mesh.triangle(first);
      const Vec2 centroid =
          (result.mesh.point(tri[0]) + result.mesh.point(tri[1]) + result.mesh.point(tri[2])) / 3;
      QVERIFY((centroid - node.wall.center()).norm() < 1e-12);
      QVERIFY(radiusRatio(result.mesh.point(tri[0]), result.mesh.point(tri[1]),
                          result.mesh.point(tri[2])) > 0.999999);
    }
    QVERIFY(seeded >= 4);
    // Stepped, a seeded leaf's end counts its seed among the triangles it made.
    const DomainTopology topology = analyseTopology(domain);
    const MeshOptions options = dcOptions(150);
    DivideAndConquer dc(domain, topology, makeSizeField(domain, topology, options.size),
                        options.front, options.partition, 1);
    int seededEnds = 0;
    while (!dc.done()) {
      const int before = dc.mesh().numTriangles();
      const StepEvent stepped = dc.step();
      const PartitionEvent* e = std::get_if<PartitionEvent>(&stepped);
      QVERIFY(e);
      if (e->kind != PartitionEvent::Kind::LeafEnd && e->kind != PartitionEvent::Kind::MergeEnd)
        continue;
      QCOMPARE(e->trianglesMade, dc.mesh().numTriangles() - before);
      QCOMPARE(static_cast<int>(e->triangleIds.size()), e->trianglesMade);
      if (e->trianglesMade > 0) QCOMPARE(e->triangleIds.front(), before);
      if (e->seeded) ++seededEnds;
    }
    QCOMPARE(seededEnds, seeded);
    QCOMPARE(dc.mesh().numTriangles(), result.mesh.numTriangles());
    const TopologyReport report = verifyTopology(result.mesh, domain);
    QVERIFY2(report.ok(), report.summary().c_str());
    const QString tags = checkTags(result.mesh, *result.partition);
    QVERIFY2(tags.isEmpty(), qPrintable(tags));
  }

  void oneLeafIsTheAdvancingFront() {
    const Domain domain = readFile(samplePath("plate_with_holes.poly")).domain;
    MeshOptions af;
    af.cleanup = false;
    const MeshResult front = meshDomain(domain, af);
    const MeshResult dc = meshDomain(domain, dcOptions(1e9));
    QVERIFY(front.ok() && dc.ok());
    QCOMPARE(dc.partition->size(), 1);
    QCOMPARE(dc.mesh.points, front.mesh.points);
    QCOMPARE(dc.mesh.triangles, front.mesh.triangles);
    QCOMPARE(dc.mesh.tags, std::vector<int>(dc.mesh.triangles.size(), 1));
  }

  void emptyZoneImprovesMergeZones() {
    // Seed 000, slide 27: a small empty zone between the leaves improves the merge areas.
    const Domain domain = squareMinusCircle(0.01);
    const MeshResult tight = meshDomain(domain, dcOptions(1000, 0.0));
    const MeshResult zoned = meshDomain(domain, dcOptions(1000, 1.0));
    QVERIFY(tight.ok() && zoned.ok());
    const ZoneQuality q0 = zoneQuality(tight.mesh, *tight.partition);
    const ZoneQuality q1 = zoneQuality(zoned.mesh, *zoned.partition);
    qInfo(
        "merge zones: zone 0 mean rho %.4f (%d triangles), zone 1 mean rho %.4f (%d); leaves "
        "%.4f / %.4f",
        q0.mergeMean, q0.mergeCount, q1.mergeMean, q1.mergeCount, q0.leafMean, q1.leafMean);
    QVERIFY(q0.mergeCount > 100 && q1.mergeCount > 100);
    QVERIFY(q1.mergeMean > q0.mergeMean + 0.01);
    // The wider zone leaves more to the merges (slide 27: quality against merge work).
    QVERIFY(q1.mergeCount > q0.mergeCount);
  }

  void badOptionsAreErrors() {
    const Domain domain = squareMinusCircle(0.1);
    const std::vector<std::pair<MeshOptions, std::string>> cases = {
        {dcOptions(0), "partition"},
        {dcOptions(100, -1), "partition"},
        {dcOptions(100, 1, -2), "threads"}};
    for (const auto& [options, option] : cases) {
      const MeshResult result = meshDomain(domain, options);
      QCOMPARE(result.status, MeshResult::Status::Failed);
      QCOMPARE(result.error->kind, OperationError::Kind::InvalidOptions);
      const std::vector<OptionProblem> problems = planMesh(domain, options).optionProblems;
      QCOMPARE(problems.size(), size_t{1});
      QCOMPARE(problems[0].option, option);
    }
  }

  // A clone taken at any step goes on exactly as the original did: the same events from there
  // and the same final mesh, tags and neighbour table, whichever of them computed the nodes.
  void clonesContinueTheSameRun() {
    const Domain domain = readFile(samplePath("plate_with_holes.poly")).domain;
    const DomainTopology topology = analyseTopology(domain);
    const auto size = makeSizeField(domain, topology, SizeOptions{});
    DivideAndConquer dc(domain, topology, size, {}, PartitionOptions{300, 1.0}, 2);
    QVERIFY(dc.tree().leafCount() >= 8);
    std::vector<std::unique_ptr<Operation>> clones;
    std::vector<PartitionEvent> events;
    std::vector<int> trianglesAt;
    while (!dc.done()) {
      clones.push_back(dc.clone());
      QVERIFY(clones.back());
      QCOMPARE(clones.back()->mesh().triangles, dc.mesh().triangles);
      trianglesAt.push_back(dc.mesh().numTriangles());
      StepEvent event = dc.step();
      QVERIFY(std::holds_alternative<PartitionEvent>(event));
      events.push_back(std::get<PartitionEvent>(event));
    }
    QCOMPARE(static_cast<int>(events.size()), dc.eventCount());
    const TriMesh& whole = dc.mesh();
    QVERIFY(verifyTopology(whole, domain).ok());
    // Every fourth clone, from the last back (the first ones also run nodes nobody computed yet
    // when they were taken, but the original has since).
    for (size_t k = 0; k < clones.size(); k += 4) {
      Operation& copy = *clones[k];
      QCOMPARE(copy.mesh().numTriangles(), trianglesAt[k]);
      for (size_t e = k; !copy.done(); ++e) {
        StepEvent event = copy.step();
        const auto* p = std::get_if<PartitionEvent>(&event);
        QVERIFY2(p, qPrintable(QString("clone %1, event %2").arg(k).arg(e)));
        QCOMPARE(static_cast<int>(p->kind), static_cast<int>(events[e].kind));
        QCOMPARE(p->node, events[e].node);
        QCOMPARE(p->triangleIds, events[e].triangleIds);
        QCOMPARE(p->front, events[e].front);
      }
      QCOMPARE(copy.mesh().points, whole.points);
      QCOMPARE(copy.mesh().triangles, whole.triangles);
      QCOMPARE(copy.mesh().tags, whole.tags);
      QCOMPARE(copy.mesh().neighbours, whole.neighbours);
      QCOMPARE(copy.mesh().constrainedEdges, whole.constrainedEdges);
      QCOMPARE(static_cast<const DivideAndConquer&>(copy).frontSteps(), dc.frontSteps());
    }
  }

  // Runs sharing node results may step on different threads: a clone stepped on its own thread
  // while the original and its work ahead run on others takes each node once, whoever claims it
  // first, and both reach the straight run's mesh.
  void clonesOnOtherThreadsShareTheWork() {
    const Domain domain = readFile(samplePath("plate_with_holes.poly")).domain;
    const DomainTopology topology = analyseTopology(domain);
    const auto size = makeSizeField(domain, topology, SizeOptions{});
    const PartitionOptions partition{300, 1.0};
    DivideAndConquer straight(domain, topology, size, {}, partition, 1);
    while (!straight.done()) straight.step();
    QVERIFY(!straight.failed());
    for (int round = 0; round < 3; ++round) {
      DivideAndConquer original(domain, topology, size, {}, partition, 2);
      std::unique_ptr<Operation> copy = original.clone();
      std::thread other([&copy] {
        while (!copy->done()) copy->step();
      });
      while (!original.done()) original.step();
      other.join();
      QVERIFY(!original.failed());
      QCOMPARE(original.mesh().triangles, straight.mesh().triangles);
      QCOMPARE(copy->mesh().triangles, straight.mesh().triangles);
      QCOMPARE(copy->mesh().neighbours, straight.mesh().neighbours);
    }
  }

  // A clone taken before any node was computed computes them for itself, and the original then
  // uses what it computed: a timeline scrubbing back and forth reaches the straight run's mesh.
  void timelineScrubsThroughClones() {
    const Domain domain = squareMinusCircle(0.02);
    const DomainTopology topology = analyseTopology(domain);
    const auto size = makeSizeField(domain, topology, SizeOptions{});
    auto make = [&] {
      return std::make_unique<DivideAndConquer>(domain, topology, size, FrontOptions{},
                                                PartitionOptions{200, 1.0}, 1);
    };
    std::unique_ptr<DivideAndConquer> straight = make();
    std::vector<TriMesh> meshes{straight->mesh()};
    while (!straight->done()) {
      straight->step();
      meshes.push_back(straight->mesh());
    }
    const auto n = static_cast<std::int64_t>(meshes.size()) - 1;
    QVERIFY(n >= 20);
    StepTimeline timeline(make, TimelineOptions{1, 8});
    timeline.seek(n);
    QCOMPARE(timeline.position(), n);
    QVERIFY(timeline.snapshotCount() <= 9);
    for (std::int64_t k : {n / 2, std::int64_t{3}, n - 1, std::int64_t{0}, n / 3, n}) {
      timeline.seek(k);
      QCOMPARE(timeline.position(), k);
      const TriMesh& mesh = timeline.operation().mesh();
      QCOMPARE(mesh.points, meshes[static_cast<size_t>(k)].points);
      QCOMPARE(mesh.triangles, meshes[static_cast<size_t>(k)].triangles);
      QCOMPARE(mesh.tags, meshes[static_cast<size_t>(k)].tags);
      QCOMPARE(mesh.neighbours, meshes[static_cast<size_t>(k)].neighbours);
    }
  }

  void cancelStopsBetweenSteps() {
    const Domain domain = squareMinusCircle(0.01);
    CancelToken cancel;
    int calls = 0;
    const MeshResult result = meshDomain(domain, dcOptions(500), cancel, [&](double) {
      if (++calls == 3) cancel.cancel();
    });
    QCOMPARE(result.status, MeshResult::Status::Cancelled);
  }
};

QTEST_APPLESS_MAIN(TestDivideAndConquer)
#include "test_divide_and_conquer.moc"
