#include <QTest>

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
};

QTEST_APPLESS_MAIN(TestTriMesh)
#include "test_trimesh.moc"
