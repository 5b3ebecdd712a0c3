#include <QTest>
#include <algorithm>
#include <random>
#include <tuple>

#include "core/mesh/edge_key.h"
#include "core/mesh/half_edge_buckets.h"
#include "core/mesh/tri_mesh.h"

using namespace fm;

class TestTriMesh : public QObject {
  Q_OBJECT

 private slots:
  void adjacencyOfTwoTriangles() {
    TriMesh mesh;
    for (Vec2 p : {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)}) mesh.addPoint(p);
    mesh.addTriangle(0, 1, 2);
    mesh.addTriangle(0, 2, 3);
    mesh.segments = {{0, 1, 1}, {1, 2, 1}, {2, 3, 1}, {3, 0, 1}};
    mesh.buildAdjacency();
    // Edge 1 of triangle 0 joins corners 2 and 0 (vertices 2, 0): shared with triangle 1.
    QCOMPARE(mesh.neighbours[0][1], 1);
    QCOMPARE(mesh.neighbours[1][2], 0);
    QCOMPARE(mesh.neighbours[0][0], -1);
    QVERIFY(mesh.isConstrained(0, 0));
    QVERIFY(mesh.isConstrained(0, 2));
    QVERIFY(!mesh.isConstrained(0, 1));
    QVERIFY(!mesh.isConstrained(1, 2));
    QCOMPARE(mesh.area(), 1.0);
  }

  // The buckets list the half-edges as sorting them by (undirected key, half-edge) does, on
  // random triangle soups with repeated, non-manifold and out-of-range edges, and with
  // high-valence vertices (the buckets sorted rather than insertion-sorted).
  void halfEdgeBucketsMatchASort() {
    std::mt19937 random(7);
    for (int round = 0; round < 40; ++round) {
      const int numPoints = 3 + round * 5;
      std::uniform_int_distribution<int> vertex(round % 4 == 0 ? -1 : 0,
                                                numPoints - (round % 3 == 0 ? 0 : 1));
      std::uniform_int_distribution<int> hub(0, 2);
      std::vector<Triangle> triangles;
      for (int t = 0; t < 4 * numPoints; ++t) {
        Triangle tri{round % 5 == 0 ? hub(random) : vertex(random), vertex(random), vertex(random)};
        if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) continue;
        triangles.push_back(tri);
      }
      std::vector<bool> keep(triangles.size());
      for (size_t t = 0; t < keep.size(); ++t) keep[t] = t % 7 != 3;
      const HalfEdgeBuckets buckets(triangles, numPoints, &keep);

      std::vector<std::pair<std::uint64_t, int>> sorted;
      for (size_t t = 0; t < triangles.size(); ++t) {
        const Triangle& tri = triangles[t];
        if (!keep[t] ||
            std::any_of(tri.begin(), tri.end(), [&](int v) { return v < 0 || v >= numPoints; }))
          continue;
        for (int i = 0; i < 3; ++i)
          sorted.push_back(
              {undirectedEdgeKey(tri[(i + 1) % 3], tri[(i + 2) % 3]), 3 * static_cast<int>(t) + i});
      }
      std::sort(sorted.begin(), sorted.end());

      size_t next = 0;
      buckets.forEachEdge([&](std::span<const int> edge) {
        QVERIFY(!edge.empty());
        const std::uint64_t key = sorted[next].first;
        const auto found = buckets.edge(buckets.to(edge[0]), buckets.from(edge[0]));
        QVERIFY(std::equal(edge.begin(), edge.end(), found.begin(), found.end()));
        for (int h : edge) {
          QVERIFY(next < sorted.size());
          QCOMPARE(sorted[next].first, key);
          QCOMPARE(h, sorted[next].second);
          QCOMPARE(undirectedEdgeKey(buckets.from(h), buckets.to(h)), key);
          ++next;
        }
        QVERIFY(next == sorted.size() || sorted[next].first != key);
      });
      QCOMPARE(next, sorted.size());
      QVERIFY(buckets.edge(0, 0).empty());
      QVERIFY(buckets.edge(-1, 0).empty());
      QVERIFY(buckets.edge(0, numPoints).empty());
    }
  }
};

QTEST_APPLESS_MAIN(TestTriMesh)
#include "test_trimesh.moc"
