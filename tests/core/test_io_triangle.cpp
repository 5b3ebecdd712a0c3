#include <QTest>
#include <filesystem>

#include "core/io/file_io.h"
#include "core/io/mesh_assembly.h"
#include "core/io/triangle_format.h"
#include "test_io_support.h"

using namespace fm;
using namespace fm::test;

namespace {

bool sameDomain(const Domain& a, const Domain& b) {
  if (a.vertices.size() != b.vertices.size() || a.segments.size() != b.segments.size() ||
      a.holes != b.holes || a.regions.size() != b.regions.size())
    return false;
  for (size_t i = 0; i < a.vertices.size(); ++i)
    if (a.vertices[i].position != b.vertices[i].position ||
        a.vertices[i].targetSize != b.vertices[i].targetSize ||
        a.vertices[i].marker != b.vertices[i].marker)
      return false;
  for (size_t i = 0; i < a.segments.size(); ++i)
    if (a.segments[i].a != b.segments[i].a || a.segments[i].b != b.segments[i].b ||
        a.segments[i].marker != b.segments[i].marker)
      return false;
  for (size_t i = 0; i < a.regions.size(); ++i)
    if (a.regions[i].point != b.regions[i].point ||
        a.regions[i].attribute != b.regions[i].attribute ||
        a.regions[i].maxArea != b.regions[i].maxArea)
      return false;
  return true;
}

// An annulus between the squares [0,3]^2 and [1,2]^2: 8 points, 8 triangles.
TriMesh squareAnnulus() {
  TriMesh mesh;
  for (Vec2 p : {Vec2(0, 0), Vec2(3, 0), Vec2(3, 3), Vec2(0, 3), Vec2(1, 1), Vec2(2, 1), Vec2(2, 2),
                 Vec2(1, 2)})
    mesh.addPoint(p);
  for (int i = 0; i < 4; ++i) {
    const int o0 = i, o1 = (i + 1) % 4, i0 = 4 + i, i1 = 4 + (i + 1) % 4;
    mesh.addTriangle(o0, o1, i1, i);
    mesh.addTriangle(o0, i1, i0, i);
  }
  return mesh;
}

}  // namespace

class TestIoTriangle : public QObject {
  Q_OBJECT

 private slots:
  void readsOneBasedPolyWithEverything() {
    const Domain d = readPoly(dataPath("triangle/square_hole.poly"));
    QCOMPARE(d.vertices.size(), size_t(8));
    QCOMPARE(d.vertices[2].position, Vec2(1, 1));
    QCOMPARE(d.vertices[2].targetSize, 0.1);
    QCOMPARE(d.vertices[4].targetSize, 0.0);
    QCOMPARE(d.vertices[0].marker, 1);
    QCOMPARE(d.vertices[7].marker, 2);
    QCOMPARE(d.segments.size(), size_t(8));
    QCOMPARE(d.segments[0].a, 0);  // 1-based in the file
    QCOMPARE(d.segments[0].b, 1);
    QCOMPARE(d.segments[7].a, 7);
    QCOMPARE(d.segments[7].b, 4);
    QCOMPARE(d.segments[5].marker, 2);
    QCOMPARE(d.holes.size(), size_t(1));
    QCOMPARE(d.holes[0], Vec2(0.5, 0.5));
    QCOMPARE(d.regions.size(), size_t(1));
    QCOMPARE(d.regions[0].point, Vec2(0.1, 0.1));
    QCOMPARE(d.regions[0].attribute, 7.0);
    QCOMPARE(d.regions[0].maxArea, 0.01);
  }

  void readsZeroBasedPolyWithShortHeaders() {
    const Domain d = readPoly(dataPath("triangle/zero_based.poly"));
    QCOMPARE(d.idBase, 0);
    QCOMPARE(readPoly(dataPath("triangle/square_hole.poly")).idBase, 1);
    QCOMPARE(d.vertices.size(), size_t(3));
    QCOMPARE(d.vertices[1].position, Vec2(2, 0));
    QCOMPARE(d.vertices[1].marker, 0);
    QCOMPARE(d.segments.size(), size_t(3));
    QCOMPARE(d.segments[2].a, 2);
    QCOMPARE(d.segments[2].b, 0);
    QCOMPARE(d.segments[2].marker, 0);
    QVERIFY(d.holes.empty());
    QCOMPARE(d.regions.size(), size_t(1));
    QCOMPARE(d.regions[0].attribute, 3.0);
    QCOMPARE(d.regions[0].maxArea, -1.0);  // left out: no constraint
  }

  void readsPolyWithVerticesInNodeFile() {
    const Domain d = readFile(dataPath("triangle/split.poly")).domain;
    QCOMPARE(d.vertices.size(), size_t(4));
    QCOMPARE(d.vertices[1].position, Vec2(2, 0));
    QCOMPARE(d.vertices[1].targetSize, 0.5);  // attribute 1; attribute 2 is dropped
    QCOMPARE(d.vertices[3].marker, 4);
    QCOMPARE(d.segments.size(), size_t(4));
    QCOMPARE(d.segments[3].a, 3);
    QCOMPARE(d.segments[3].b, 0);
    QCOMPARE(d.segments[3].marker, 6);
  }

  void polyRoundTrips() {
    QTemporaryDir dir;
    for (const char* name : {"square_hole.poly", "zero_based.poly", "split.poly"}) {
      const Domain original = readFile(dataPath(std::string("triangle/") + name)).domain;
      const std::string path = dir.filePath("copy.poly").toStdString();
      writeFile(path, {original, std::nullopt, {}});
      const Domain read = readFile(path).domain;
      QVERIFY2(sameDomain(read, original), name);
      QCOMPARE(read.idBase, original.idBase);  // numbered as the original file was
    }
  }

  void polyRoundTripsExactDoubles() {
    Domain d;
    d.addLoop({Vec2(0.1, 1.0 / 3.0), Vec2(1e-300, -2.5e300), Vec2(std::nextafter(1.0, 2.0), 7)}, 3);
    d.vertices[1].targetSize = 0.1 + 0.2;
    d.holes.push_back(Vec2(-0.0, 5e-324));
    d.regions.push_back({Vec2(0.3, 0.7), -2.5, 1.0 / 7.0});
    QTemporaryDir dir;
    const std::string path = dir.filePath("exact.poly").toStdString();
    writePoly(path, d);
    QVERIFY(sameDomain(readPoly(path), d));
  }

  void readsNodeAsVertices() {
    const Domain d = readFile(dataPath("triangle/strip.node")).domain;
    QCOMPARE(d.vertices.size(), size_t(4));
    QVERIFY(d.segments.empty());
    QCOMPARE(d.vertices[2].position, Vec2(2, 1));
    QCOMPARE(d.vertices[2].marker, 1);
  }

  void readsEleWithTagsAndBoundary() {
    const Project p = readFile(dataPath("triangle/strip.ele"));
    QVERIFY(p.mesh);
    const TriMesh& m = *p.mesh;
    QCOMPARE(m.numPoints(), 4);
    QCOMPARE(m.numTriangles(), 2);
    QCOMPARE(m.tags, (std::vector<int>{4, 5}));
    QCOMPARE(m.triangles[1], (Triangle{0, 2, 3}));
    QCOMPARE(m.segments.size(), size_t(4));  // the boundary edges
    QVERIFY(m.hasAdjacency());
    QCOMPARE(m.area(), 2.0);
    QCOMPARE(p.domain.vertices.size(), size_t(4));
    QCOMPARE(p.domain.segments.size(), size_t(4));
    QVERIFY(p.domain.holes.empty());
  }

  void meshReaderTurnsClockwiseAndDropsUnusedPoints() {
    QTemporaryDir dir;
    const std::string base = dir.filePath("cw").toStdString();
    writeText(base + ".node", "5 2\n1 0 0\n2 9 9\n3 1 0\n4 1 1\n5 0 1\n");
    writeText(base + ".ele", "2\n1 1 4 3\n2 1 5 4\n");  // both clockwise; node 2 unused
    const TriangleMesh read = readTriangleMesh(base + ".ele");
    QCOMPARE(read.mesh.numPoints(), 4);
    QCOMPARE(read.mesh.area(), 1.0);
    for (const Triangle& t : read.mesh.triangles)
      QVERIFY(cross(read.mesh.point(t[0]), read.mesh.point(t[1]), read.mesh.point(t[2])) > 0);
  }

  void meshRoundTripsWithSegmentsHolesAndTags() {
    TriMesh mesh = squareAnnulus();
    mesh.segments = {{0, 1, 3}, {1, 2, 3}, {2, 3, 3}, {3, 0, 3}, {4, 5, 8}};
    QTemporaryDir dir;
    const std::string path = dir.filePath("annulus.ele").toStdString();
    writeTriangleMesh(path, mesh, {Vec2(1.5, 1.5)}, {{Vec2(0.5, 0.5), 2, 0.25}});
    QVERIFY(std::filesystem::exists(dir.filePath("annulus.node").toStdString()));
    QVERIFY(std::filesystem::exists(dir.filePath("annulus.poly").toStdString()));
    const TriangleMesh read = readTriangleMesh(path);
    QCOMPARE(read.mesh.points, mesh.points);
    QCOMPARE(read.mesh.triangles, mesh.triangles);
    QCOMPARE(read.mesh.tags, mesh.tags);
    // The five written segments, then the three inner boundary edges the file did not list.
    QCOMPARE(read.mesh.segments.size(), size_t(8));
    for (size_t i = 0; i < 5; ++i) {
      QCOMPARE(read.mesh.segments[i].a, mesh.segments[i].a);
      QCOMPARE(read.mesh.segments[i].b, mesh.segments[i].b);
      QCOMPARE(read.mesh.segments[i].marker, mesh.segments[i].marker);
    }
    QCOMPARE(read.holes, (std::vector<Vec2>{Vec2(1.5, 1.5)}));
    QCOMPARE(read.regions.size(), size_t(1));
    QCOMPARE(read.regions[0].maxArea, 0.25);
  }

  void refusesToReplaceADomainPoly() {
    QTemporaryDir dir;
    const std::string poly = dir.filePath("box.poly").toStdString();
    std::filesystem::copy_file(dataPath("triangle/square_hole.poly"), poly);
    TriMesh mesh = squareAnnulus();
    mesh.segments = {{0, 1, 1}};
    try {
      writeTriangleMesh(dir.filePath("box.ele").toStdString(), mesh);
      QFAIL("wrote over a domain file");
    } catch (const FormatError& e) {
      QCOMPARE(e.file(), poly);
    }
    QCOMPARE(readText(poly), readText(dataPath("triangle/square_hole.poly")));
    QVERIFY(!std::filesystem::exists(dir.filePath("box.ele").toStdString()));
  }

  void boundaryDomainPutsAHoleInsideTheHole() {
    TriMesh mesh = squareAnnulus();
    mesh.buildAdjacency();
    ElementLists lists;
    lists.points = mesh.points;
    lists.triangles = mesh.triangles;
    lists.triangleTags = mesh.tags;
    lists.triangleLines.assign(mesh.triangles.size(), 1);
    const TriMesh assembled = assembleMesh(lists, "annulus");
    QCOMPARE(assembled.segments.size(), size_t(8));
    const Domain d = boundaryDomain(assembled);
    QCOMPARE(d.vertices.size(), size_t(8));
    QCOMPARE(d.segments.size(), size_t(8));
    QCOMPARE(d.holes.size(), size_t(1));
    const Vec2 h = d.holes[0];
    QVERIFY2(h.x() > 1 && h.x() < 2 && h.y() > 1 && h.y() < 2, "hole point not in the hole");
  }

  void boundaryDomainSeparatesHolesTouchingAtAVertex() {
    // A 4 x 2 rectangle with two triangular holes that share the vertex (2, 1).
    TriMesh mesh;
    for (Vec2 p : {Vec2(0, 0), Vec2(2, 0), Vec2(4, 0), Vec2(4, 2), Vec2(2, 2), Vec2(0, 2),
                   Vec2(2, 1), Vec2(1, 0.5), Vec2(1, 1.5), Vec2(3, 0.5), Vec2(3, 1.5)})
      mesh.addPoint(p);
    // Left hole: 6-7-8 (points (2,1), (1,0.5), (1,1.5)); right hole: 6-9-10.
    const std::vector<Triangle> tris = {{0, 1, 7}, {1, 6, 7},  {0, 7, 8},  {0, 8, 5},
                                        {5, 8, 4}, {8, 6, 4},  {1, 9, 6},  {1, 2, 9},
                                        {2, 3, 9}, {9, 3, 10}, {10, 3, 4}, {6, 10, 4}};
    for (const Triangle& t : tris) mesh.addTriangle(t[0], t[1], t[2]);
    ElementLists lists;
    lists.points = mesh.points;
    lists.triangles = mesh.triangles;
    lists.triangleTags = mesh.tags;
    lists.triangleLines.assign(mesh.triangles.size(), 1);
    const TriMesh assembled = assembleMesh(lists, "pinched");
    QCOMPARE(assembled.area(), 8.0 - 2 * 0.5);
    const Domain d = boundaryDomain(assembled);
    QCOMPARE(d.holes.size(), size_t(2));
    int left = 0, right = 0;
    for (const Vec2& h : d.holes) {
      // Inside triangle (2,1), (1,0.5), (1,1.5) or its mirror image.
      const double dx = std::abs(h.x() - 2);
      QVERIFY(dx > 0 && dx < 1 && std::abs(h.y() - 1) < 0.5 * dx);
      (h.x() < 2 ? left : right)++;
    }
    QCOMPARE(left, 1);
    QCOMPARE(right, 1);
  }

  void rejectsBadFiles_data() {
    QTest::addColumn<QString>("file");  // written as bad.poly / bad.node / bad.ele
    QTest::addColumn<QString>("text");
    QTest::addColumn<int>("line");
    QTest::addColumn<QString>("problem");
    const char* tail = "0 0\n0\n";
    QTest::newRow("empty") << "bad.poly"
                           << "" << 1 << "unexpected end of file";
    QTest::newRow("comments only") << "bad.poly"
                                   << "# nothing\n\n# here\n"
                                   << 3 << "unexpected end of file";
    QTest::newRow("dimension 3") << "bad.poly" << QString("1 3 0 0\n1 0 0\n") + tail << 1
                                 << "dimension must be 2";
    QTest::newRow("negative count")
        << "bad.poly" << QString("-1 2 0 0\n") + tail << 1 << "out of range";
    QTest::newRow("marker flag 2")
        << "bad.poly" << QString("1 2 0 2\n1 0 0 1 1\n") + tail << 1 << "marker flag";
    QTest::newRow("first vertex 2")
        << "bad.poly" << QString("1 2 0 0\n2 0 0\n") + tail << 2 << "numbered 2";
    QTest::newRow("vertex out of sequence")
        << "bad.poly" << QString("2 2 0 0\n1 0 0\n3 1 0\n") + tail << 3 << "out of sequence";
    QTest::newRow("too few fields")
        << "bad.poly" << QString("1 2 0 0\n1 0\n") + tail << 2 << "expected 3 fields, found 2";
    QTest::newRow("too many fields")
        << "bad.poly" << QString("1 2 0 0\n1 0 0 5\n") + tail << 2 << "expected 3 fields, found 4";
    QTest::newRow("nan coordinate")
        << "bad.poly" << QString("1 2 0 0\n1 nan 0\n") + tail << 2 << "not finite";
    QTest::newRow("huge coordinate")
        << "bad.poly" << QString("1 2 0 0\n1 1e400 0\n") + tail << 2 << "out of the range";
    QTest::newRow("negative size")
        << "bad.poly" << QString("1 2 1 0\n1 0 0 -1\n") + tail << 2 << "target size";
    QTest::newRow("garbage") << "bad.poly" << QString("1 2 0 0\n1 0 0x\n") + tail << 2
                             << "not a number";
    QTest::newRow("segment index 0 in 1-based") << "bad.poly"
                                                << "2 2 0 0\n1 0 0\n2 1 0\n1 0\n1 0 2\n0\n"
                                                << 5 << "out of range [1, 2]";
    QTest::newRow("segment index past end") << "bad.poly"
                                            << "2 2 0 0\n0 0 0\n1 1 0\n1 0\n0 0 2\n0\n"
                                            << 5 << "out of range [0, 1]";
    QTest::newRow("segment without marker") << "bad.poly"
                                            << "2 2 0 0\n0 0 0\n1 1 0\n1 1\n0 0 1\n0\n"
                                            << 5 << "expected 4 fields";
    QTest::newRow("missing holes") << "bad.poly"
                                   << "2 2 0 0\n0 0 0\n1 1 0\n1 0\n0 0 1\n"
                                   << 5 << "expected the hole section header";
    QTest::newRow("missing hole line") << "bad.poly"
                                       << "2 2 0 0\n0 0 0\n1 1 0\n1 0\n0 0 1\n2\n0 0.5 0.5\n"
                                       << 7 << "expected hole 2 of 2";
    QTest::newRow("short region") << "bad.poly"
                                  << "1 2\n0 0 0\n0\n0\n1\n0 1 1\n"
                                  << 6 << "expected 4 to 5 fields";
    QTest::newRow("trailing junk") << "bad.poly"
                                   << "1 2\n0 0 0\n0\n0\n0\nmore\n"
                                   << 6 << "unexpected text after the region section";
    QTest::newRow("empty vertices, no node") << "bad.poly"
                                             << "0 2 0 0\n0 0\n0\n"
                                             << 1 << "no bad.node";
    QTest::newRow("node trailing junk") << "bad.node"
                                        << "1 2\n0 0 0\n0 1 1\n"
                                        << 3 << "unexpected text after the last vertex";
    QTest::newRow("binary") << "bad.poly"
                            << QString::fromLatin1(
                                   "\x7f"
                                   "ELF\x02\x01\x01\n",
                                   8)
                            << 1 << "is not an integer";
  }

  void rejectsBadFiles() {
    QFETCH(QString, file);
    QFETCH(QString, text);
    QFETCH(int, line);
    QFETCH(QString, problem);
    QTemporaryDir dir;
    const std::string path = dir.filePath(file).toStdString();
    writeText(path, text.toStdString());
    try {
      readFile(path);
      QFAIL("read without error");
    } catch (const FormatError& e) {
      QCOMPARE(e.file(), path);
      QCOMPARE(e.line(), line);
      QVERIFY2(e.problem().find(problem.toStdString()) != std::string::npos, e.what());
      QVERIFY(std::string(e.what()).rfind(path + ":" + std::to_string(line) + ": ", 0) == 0);
    }
  }

  void rejectsBadMeshes_data() {
    QTest::addColumn<QString>("ele");
    QTest::addColumn<int>("line");
    QTest::addColumn<QString>("problem");
    // strip.node has four points numbered 0..3.
    QTest::newRow("corner out of range") << "1 3 0\n0 0 1 4\n" << 2 << "out of range [0, 3]";
    QTest::newRow("repeated corner") << "1 3 0\n0 0 1 1\n" << 2 << "same node twice";
    QTest::newRow("six nodes") << "1 6 0\n0 0 1 2 3 3 3\n" << 1 << "only 3-node triangles";
    QTest::newRow("fractional tag") << "1 3 1\n0 0 1 2 0.5\n" << 2 << "not an integer";
    QTest::newRow("missing triangle") << "2 3 0\n0 0 1 2\n" << 2 << "expected triangle 2 of 2";
    QTest::newRow("overlap") << "2 3 0\n0 0 1 2\n1 0 1 3\n"
                             << 3
                             << "overlaps another: both lie on the same side of edge (0, 0)-(2, 0) "
                                "(the other is at line 2)";
    QTest::newRow("duplicate") << "2 3 0\n0 0 1 2\n1 1 2 0\n" << 3 << "overlaps";
    QTest::newRow("non-manifold") << "3 3 0\n0 0 1 2\n1 0 3 1\n2 1 0 3\n"
                                  << 4 << "more than two triangles";
  }

  void rejectsBadMeshes() {
    QFETCH(QString, ele);
    QFETCH(int, line);
    QFETCH(QString, problem);
    QTemporaryDir dir;
    std::filesystem::copy_file(dataPath("triangle/strip.node"),
                               dir.filePath("m.node").toStdString());
    const std::string path = dir.filePath("m.ele").toStdString();
    writeText(path, ele.toStdString());
    try {
      readFile(path);
      QFAIL("read without error");
    } catch (const FormatError& e) {
      QCOMPARE(e.file(), path);
      QCOMPARE(e.line(), line);
      QVERIFY2(e.problem().find(problem.toStdString()) != std::string::npos, e.what());
    }
  }

  void rejectsCompanionSegmentOffTheMesh() {
    QTemporaryDir dir;
    std::filesystem::copy_file(dataPath("triangle/strip.node"),
                               dir.filePath("m.node").toStdString());
    std::filesystem::copy_file(dataPath("triangle/strip.ele"), dir.filePath("m.ele").toStdString());
    const std::string poly = dir.filePath("m.poly").toStdString();
    writeText(poly, "0 2 0 1\n1 1\n0 1 3 2\n0\n");  // 1-3 is no edge of the two triangles
    try {
      readFile(dir.filePath("m.ele").toStdString());
      QFAIL("read without error");
    } catch (const FormatError& e) {
      QCOMPARE(e.file(), poly);
      QCOMPARE(e.line(), 3);
    }
  }

  // Every line cut and every token spoiled, in every test file: always a located FormatError.
  void rejectsEveryTruncationAndCorruption_data() {
    QTest::addColumn<QString>("files");    // the set of files to copy; the first is read
    QTest::addColumn<QString>("damaged");  // which of them is damaged
    QTest::newRow("square_hole.poly") << "square_hole.poly"
                                      << "square_hole.poly";
    QTest::newRow("zero_based.poly") << "zero_based.poly"
                                     << "zero_based.poly";
    QTest::newRow("split.poly") << "split.poly split.node"
                                << "split.poly";
    QTest::newRow("split.node via .poly") << "split.poly split.node"
                                          << "split.node";
    QTest::newRow("strip.node") << "strip.node"
                                << "strip.node";
    QTest::newRow("strip.ele") << "strip.ele strip.node"
                               << "strip.ele";
    QTest::newRow("strip.node via .ele") << "strip.ele strip.node"
                                         << "strip.node";
  }

  void rejectsEveryTruncationAndCorruption() {
    QFETCH(QString, files);
    QFETCH(QString, damaged);
    QTemporaryDir dir;
    const QStringList names = files.split(' ');
    for (const QString& name : names)
      std::filesystem::copy_file(dataPath("triangle/" + name.toStdString()),
                                 dir.filePath(name).toStdString());
    const std::string target = dir.filePath(damaged).toStdString();
    const std::string read = dir.filePath(names.front()).toStdString();
    const std::string good = readText(target);
    std::vector<Damaged> cases = corruptions(good, true);
    std::vector<Damaged> cuts = truncations(good, true);
    // The region section is optional: a .poly cut just before it is complete.
    if (damaged.endsWith(".poly")) {
      const auto lines = splitLines(good);
      std::erase_if(cuts, [&](const Damaged& d) {
        const size_t kept = splitLines(d.text).size();
        int dataLinesAfter = 0;
        for (size_t i = kept; i < lines.size(); ++i) dataLinesAfter += hasData(lines[i], true);
        return damaged != "split.poly" && dataLinesAfter == 2;  // region count and one region
      });
    }
    cases.insert(cases.end(), cuts.begin(), cuts.end());
    QVERIFY(cases.size() > 20);
    const std::string failure = firstMisread(cases, target, [&] { readFile(read); });
    QVERIFY2(failure.empty(), failure.c_str());
  }
};

QTEST_APPLESS_MAIN(TestIoTriangle)
#include "test_io_triangle.moc"
