#include <QTest>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <numbers>

#include "core/io/file_io.h"
#include "core/io/gmsh_format.h"
#include "test_io_support.h"

using namespace fm;
using namespace fm::test;

namespace {

// The mesh read back is the one written: points, triangles, tags and segments.
void compareMeshes(const TriMesh& got, const TriMesh& want) {
  QCOMPARE(got.points, want.points);
  QCOMPARE(got.triangles, want.triangles);
  QCOMPARE(got.tags, want.tags);
  QCOMPARE(got.segments.size(), want.segments.size());
  for (size_t i = 0; i < want.segments.size(); ++i) {
    QCOMPARE(got.segments[i].a, want.segments[i].a);
    QCOMPARE(got.segments[i].b, want.segments[i].b);
    QCOMPARE(got.segments[i].marker, want.segments[i].marker);
  }
}

// Runs gmsh quietly; true when it exits with 0.
bool runGmsh(const std::string& arguments) {
  const std::string command = "gmsh " + arguments + " > /dev/null 2>&1";
  return std::system(command.c_str()) == 0;
}

std::map<int, int> histogram(const std::vector<int>& values) {
  std::map<int, int> counts;
  for (int v : values) ++counts[v];
  return counts;
}

std::vector<int> markersOf(const std::vector<Segment>& segments) {
  std::vector<int> markers;
  for (const Segment& s : segments) markers.push_back(s.marker);
  return markers;
}

// A 4 x 3 grid of unit squares, split into 24 triangles tagged by column (1..4), with the outer
// boundary as segments marked 7 (bottom and top) and 8 (sides), and one interior constraint.
TriMesh taggedGrid(bool zeroTags = false) {
  TriMesh mesh;
  const int nx = 4, ny = 3;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) mesh.addPoint(Vec2(i * 0.5, j * 0.5));
  auto id = [&](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int tag = zeroTags ? 0 : i + 1;
      mesh.addTriangle(id(i, j), id(i + 1, j), id(i + 1, j + 1), tag);
      mesh.addTriangle(id(i, j), id(i + 1, j + 1), id(i, j + 1), tag);
    }
  for (int i = 0; i < nx; ++i) {
    mesh.segments.push_back({id(i, 0), id(i + 1, 0), 7});
    mesh.segments.push_back({id(i + 1, ny), id(i, ny), 7});
  }
  for (int j = 0; j < ny; ++j) {
    mesh.segments.push_back({id(nx, j), id(nx, j + 1), 8});
    mesh.segments.push_back({id(0, j + 1), id(0, j), 8});
  }
  for (int j = 0; j < ny; ++j) mesh.segments.push_back({id(2, j), id(2, j + 1), 9});
  mesh.buildAdjacency();
  return mesh;
}

}  // namespace

class TestIoGmsh : public QObject {
  Q_OBJECT

 private slots:
  void readsHandWrittenFiles_data() {
    QTest::addColumn<QString>("file");
    QTest::newRow("2.2") << "tiny_22.msh";
    QTest::newRow("4.1") << "tiny_41.msh";
  }

  void readsHandWrittenFiles() {
    QFETCH(QString, file);
    const MshContents read = readMsh(dataPath("gmsh/" + file.toStdString()));
    QCOMPARE(read.version, file.contains("22") ? MshVersion::V22 : MshVersion::V41);
    QVERIFY(read.mesh);
    const TriMesh& m = *read.mesh;
    QCOMPARE(m.points, (std::vector<Vec2>{Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)}));
    QCOMPARE(m.triangles, (std::vector<Triangle>{{0, 1, 2}, {0, 2, 3}}));
    QCOMPARE(m.tags, (std::vector<int>{9, 9}));
    QCOMPARE(m.segments.size(), size_t(4));
    QCOMPARE(markersOf(m.segments), (std::vector<int>{5, 5, 0, 5}));
    QCOMPARE(m.segments[2].a, 2);
    QCOMPARE(m.segments[2].b, 3);
    QCOMPARE(read.domain.vertices.size(), size_t(4));
    QCOMPARE(read.domain.segments.size(), size_t(4));
    QCOMPARE(read.domain.vertices[0].marker, 3);  // the point element
    QCOMPARE(read.domain.vertices[1].marker, 0);
    QVERIFY(read.domain.holes.empty());
  }

  void readsGmshMeshOutput_data() {
    QTest::addColumn<QString>("file");
    QTest::newRow("2.2") << "square_hole_22.msh";
    QTest::newRow("4.1") << "square_hole_41.msh";
  }

  // Files gmsh 4.8 wrote from square_hole.geo with -2.
  void readsGmshMeshOutput() {
    QFETCH(QString, file);
    const Project p = readFile(dataPath("gmsh/" + file.toStdString()));
    QVERIFY(p.mesh);
    const TriMesh& m = *p.mesh;
    QVERIFY(m.numTriangles() > 20);
    for (int tag : m.tags) QCOMPARE(tag, 3);
    const auto markers = histogram(markersOf(m.segments));
    QCOMPARE(markers.size(), size_t(2));
    QVERIFY(markers.at(1) >= 16);  // four sides of length 1 at lc = 0.25
    QVERIFY(markers.at(2) >= 6);   // the circle
    // The polygonal circle is inscribed: a little less area cut out than pi r^2.
    const double exact = 1 - std::numbers::pi / 16;
    QVERIFY(m.area() > exact && m.area() < exact + 0.02);
    QCOMPARE(p.domain.holes.size(), size_t(1));
    QVERIFY((p.domain.holes[0] - Vec2(0.5, 0.5)).norm() < 0.25);
    QCOMPARE(p.domain.vertices[0].marker, 4);  // Physical Point(4) = {1}, the corner (0, 0)
    QCOMPARE(p.domain.vertices[0].position, Vec2(0, 0));
  }

  void bothVersionsOfGmshOutputAgree() {
    const Project a = readFile(dataPath("gmsh/square_hole_22.msh"));
    const Project b = readFile(dataPath("gmsh/square_hole_41.msh"));
    QCOMPARE(a.mesh->points, b.mesh->points);
    QCOMPARE(a.mesh->triangles, b.mesh->triangles);
    QCOMPARE(a.mesh->segments.size(), b.mesh->segments.size());
  }

  void readsLineOnlyFileAsDomain_data() {
    QTest::addColumn<QString>("file");
    QTest::newRow("2.2") << "square_hole_boundary_22.msh";
    QTest::newRow("4.1") << "square_hole_boundary_41.msh";
  }

  void readsLineOnlyFileAsDomain() {
    QFETCH(QString, file);
    const Project p = readFile(dataPath("gmsh/" + file.toStdString()));
    QVERIFY(!p.mesh);
    const Domain& d = p.domain;
    // A closed polygon per loop: as many vertices as segments.
    QCOMPARE(d.vertices.size(), d.segments.size());
    const auto markers = histogram(markersOf(d.segments));
    QVERIFY(markers.at(1) >= 16);
    QVERIFY(markers.at(2) >= 6);
    std::vector<int> degree(d.vertices.size(), 0);
    for (const Segment& s : d.segments)
      ++degree[static_cast<size_t>(s.a)], ++degree[static_cast<size_t>(s.b)];
    for (int k : degree) QCOMPARE(k, 2);
    QCOMPARE(d.vertices[0].marker, 4);
  }

  void meshRoundTrips_data() {
    QTest::addColumn<int>("version");
    QTest::newRow("2.2") << int(MshVersion::V22);
    QTest::newRow("4.1") << int(MshVersion::V41);
  }

  void meshRoundTrips() {
    QFETCH(int, version);
    const TriMesh mesh = taggedGrid();
    QTemporaryDir dir;
    const std::string path = dir.filePath("grid.msh").toStdString();
    writeMsh(path, mesh, MshVersion(version));
    const MshContents read = readMsh(path);
    QVERIFY(read.mesh);
    compareMeshes(*read.mesh, mesh);
    if (QTest::currentTestFailed()) return;
    // The domain: the 14 boundary edges and the 3-edge constraint.
    QCOMPARE(read.domain.segments.size(), size_t(17));
    QCOMPARE(read.domain.vertices.size(), size_t(4 + 4 + 3 + 3 + 1 + 1));
  }

  void domainRoundTrips_data() { meshRoundTrips_data(); }

  void domainRoundTrips() {
    QFETCH(int, version);
    Domain d;
    d.addLoop({Vec2(0, 0), Vec2(2, 0), Vec2(2, 1), Vec2(0, 1)}, 3);
    d.addLoop({Vec2(0.5, 0.25), Vec2(0.5, 0.75), Vec2(0.75, 0.5)}, 0);
    d.vertices[2].marker = 11;
    d.addVertex(Vec2(1.5, 0.5));  // isolated: must survive as a point element
    QTemporaryDir dir;
    const std::string path = dir.filePath("domain.msh").toStdString();
    writeMsh(path, d, MshVersion(version));
    const Project read = readFile(path);
    QVERIFY(!read.mesh);
    QCOMPARE(read.domain.vertices.size(), d.vertices.size());
    for (size_t v = 0; v < d.vertices.size(); ++v) {
      QCOMPARE(read.domain.vertices[v].position, d.vertices[v].position);
      QCOMPARE(read.domain.vertices[v].marker, d.vertices[v].marker);
    }
    QCOMPARE(read.domain.segments.size(), d.segments.size());
    for (size_t i = 0; i < d.segments.size(); ++i) {
      QCOMPARE(read.domain.segments[i].a, d.segments[i].a);
      QCOMPARE(read.domain.segments[i].b, d.segments[i].b);
      QCOMPARE(read.domain.segments[i].marker, d.segments[i].marker);
    }
  }

  void binaryMeshRoundTrips() {
    const TriMesh mesh = taggedGrid();
    QTemporaryDir dir;
    const std::string path = dir.filePath("grid.msh").toStdString();
    writeMsh(path, mesh, MshWriteOptions{MshVersion::V41, true});
    QVERIFY(readText(path).rfind("$MeshFormat\n4.1 1 8\n", 0) == 0);
    const MshContents read = readMsh(path);
    QVERIFY(read.mesh);
    QCOMPARE(read.version, MshVersion::V41);
    compareMeshes(*read.mesh, mesh);
    if (QTest::currentTestFailed()) return;
    // The same model as the ASCII file.
    const std::string ascii = dir.filePath("ascii.msh").toStdString();
    writeMsh(ascii, mesh, MshVersion::V41);
    const MshContents fromAscii = readMsh(ascii);
    QCOMPARE(read.domain.vertices.size(), fromAscii.domain.vertices.size());
    QCOMPARE(read.domain.segments.size(), fromAscii.domain.segments.size());
    QCOMPARE(read.domain.holes, fromAscii.domain.holes);
  }

  void binaryDomainRoundTrips() {
    Domain d;
    d.addLoop({Vec2(0, 0), Vec2(2, 0), Vec2(2, 1), Vec2(0, 1)}, 3);
    d.addLoop({Vec2(0.5, 0.25), Vec2(0.5, 0.75), Vec2(0.75, 0.5)}, 0);
    d.vertices[2].marker = 11;
    d.addVertex(Vec2(1.5, 0.5));
    QTemporaryDir dir;
    const std::string path = dir.filePath("domain.msh").toStdString();
    writeMsh(path, d, MshWriteOptions{MshVersion::V41, true});
    const Project read = readFile(path);
    QVERIFY(!read.mesh);
    QCOMPARE(read.domain.vertices.size(), d.vertices.size());
    for (size_t v = 0; v < d.vertices.size(); ++v) {
      QCOMPARE(read.domain.vertices[v].position, d.vertices[v].position);
      QCOMPARE(read.domain.vertices[v].marker, d.vertices[v].marker);
    }
    QCOMPARE(read.domain.segments.size(), d.segments.size());
  }

  void refusesBinary22() {
    QTemporaryDir dir;
    const std::string path = dir.filePath("grid.msh").toStdString();
    QVERIFY_THROWS_EXCEPTION(FormatError,
                             writeMsh(path, taggedGrid(), MshWriteOptions{MshVersion::V22, true}));
    QVERIFY(!std::filesystem::exists(path));
  }

  // Cuts of a binary file short of its last newline (every 11th length, and the last 16) are
  // refused with a FormatError; bytes set to 0xff (every 17th) are refused or (a changed
  // coordinate, say) read as some valid mesh: never a crash, a hang or a huge allocation.
  void rejectsDamagedBinary() {
    QTemporaryDir dir;
    const std::string path = dir.filePath("grid.msh").toStdString();
    writeMsh(path, taggedGrid(), MshWriteOptions{MshVersion::V41, true});
    const std::string good = readText(path);
    const std::string target = dir.filePath("damaged.msh").toStdString();
    for (size_t keep = 0; keep + 1 < good.size(); keep += keep + 17 < good.size() ? 11 : 1) {
      writeText(target, good.substr(0, keep));
      QVERIFY_THROWS_EXCEPTION(FormatError, readMsh(target));
    }
    int refused = 0;
    for (size_t at = 0; at < good.size(); at += 17) {
      std::string bad = good;
      if (bad[at] == '\xff') continue;
      bad[at] = '\xff';
      writeText(target, bad);
      try {
        const MshContents read = readMsh(target);
        QVERIFY(read.mesh || !read.domain.vertices.empty());
      } catch (const FormatError& e) {
        QVERIFY(!e.problem().empty());
        ++refused;
      }
    }
    QVERIFY(refused > 0);
  }

  // The real gmsh reads our binary files (counts, area and groups as written), and we read its
  // binary output.
  void gmshReadsOurBinary_data() {
    QTest::addColumn<bool>("zeroTags");
    QTest::newRow("tagged") << false;
    QTest::newRow("untagged, -save_all") << true;
  }

  void gmshReadsOurBinary() {
    QFETCH(bool, zeroTags);
    const TriMesh mesh = taggedGrid(zeroTags);
    QTemporaryDir dir;
    const std::string ours = dir.filePath("ours.msh").toStdString();
    writeMsh(ours, mesh, MshWriteOptions{MshVersion::V41, true});
    for (const std::string format : {"-format msh22", "-format msh41 -bin"}) {
      const std::string theirs = dir.filePath("theirs.msh").toStdString();
      QVERIFY(runGmsh(ours + " -0 -o " + theirs + " " + format + (zeroTags ? " -save_all" : "")));
      if (format.find("-bin") != std::string::npos)
        QVERIFY(readText(theirs).rfind("$MeshFormat\n4.1 1 8\n", 0) == 0);
      const MshContents read = readMsh(theirs);
      QVERIFY(read.mesh);
      QCOMPARE(read.mesh->numPoints(), mesh.numPoints());
      QCOMPARE(read.mesh->numTriangles(), mesh.numTriangles());
      QCOMPARE(read.mesh->area(), mesh.area());
      QCOMPARE(read.mesh->segments.size(), mesh.segments.size());
      if (!zeroTags) {
        QCOMPARE(histogram(read.mesh->tags), histogram(mesh.tags));
        QCOMPARE(histogram(markersOf(read.mesh->segments)), histogram(markersOf(mesh.segments)));
      }
    }
  }

  void refusesNegativePhysicalTags() {
    TriMesh mesh = taggedGrid();
    mesh.segments[0].marker = -2;
    QTemporaryDir dir;
    const std::string path = dir.filePath("bad.msh").toStdString();
    QVERIFY_THROWS_EXCEPTION(FormatError, writeMsh(path, mesh));
    QVERIFY(!std::filesystem::exists(path));
  }

  // The real gmsh loads what we write and saves it again with the same counts.
  void gmshReloadsOurMesh_data() {
    QTest::addColumn<int>("version");
    QTest::addColumn<QString>("format");
    QTest::addColumn<bool>("zeroTags");
    QTest::newRow("2.2 -> msh22") << int(MshVersion::V22) << "msh22" << false;
    QTest::newRow("2.2 -> msh41") << int(MshVersion::V22) << "msh41" << false;
    QTest::newRow("4.1 -> msh41") << int(MshVersion::V41) << "msh41" << false;
    QTest::newRow("4.1 -> msh22") << int(MshVersion::V41) << "msh22" << false;
    QTest::newRow("4.1 untagged, -save_all") << int(MshVersion::V41) << "msh22" << true;
    QTest::newRow("2.2 untagged, -save_all") << int(MshVersion::V22) << "msh41" << true;
  }

  void gmshReloadsOurMesh() {
    QFETCH(int, version);
    QFETCH(QString, format);
    QFETCH(bool, zeroTags);
    const TriMesh mesh = taggedGrid(zeroTags);
    QTemporaryDir dir;
    const std::string ours = dir.filePath("ours.msh").toStdString();
    const std::string theirs = dir.filePath("theirs.msh").toStdString();
    writeMsh(ours, mesh, MshVersion(version));
    QVERIFY(runGmsh(ours + " -0 -o " + theirs + " -format " + format.toStdString() +
                    (zeroTags ? " -save_all" : "")));
    const MshContents read = readMsh(theirs);
    QVERIFY(read.mesh);
    QCOMPARE(read.mesh->numPoints(), mesh.numPoints());
    QCOMPARE(read.mesh->numTriangles(), mesh.numTriangles());
    QCOMPARE(read.mesh->area(), mesh.area());
    QCOMPARE(read.mesh->segments.size(), mesh.segments.size());
    if (!zeroTags) {  // -save_all drops the physical groups
      QCOMPARE(histogram(read.mesh->tags), histogram(mesh.tags));
      QCOMPARE(histogram(markersOf(read.mesh->segments)), histogram(markersOf(mesh.segments)));
    }
  }

  void gmshReloadsOurDomain_data() { meshRoundTrips_data(); }

  void gmshReloadsOurDomain() {
    QFETCH(int, version);
    Domain d;
    d.addLoop({Vec2(0, 0), Vec2(2, 0), Vec2(2, 1), Vec2(0, 1)}, 3);
    d.addLoop({Vec2(0.5, 0.25), Vec2(0.5, 0.75), Vec2(0.75, 0.5)}, 4);
    QTemporaryDir dir;
    const std::string ours = dir.filePath("ours.msh").toStdString();
    const std::string theirs = dir.filePath("theirs.msh").toStdString();
    writeMsh(ours, d, MshVersion(version));
    QVERIFY(runGmsh(ours + " -0 -o " + theirs + " -format msh22"));
    const Project read = readFile(theirs);
    QVERIFY(!read.mesh);
    QCOMPARE(read.domain.vertices.size(), d.vertices.size());
    QCOMPARE(histogram(markersOf(read.domain.segments)), histogram(markersOf(d.segments)));
  }

  // What the installed gmsh writes today reads back, in both versions.
  void readsFreshGmshOutput_data() {
    QTest::addColumn<QString>("format");
    QTest::addColumn<QString>("dimension");
    QTest::newRow("msh22 -2") << "msh22"
                              << "-2";
    QTest::newRow("msh41 -2") << "msh41"
                              << "-2";
    QTest::newRow("msh22 -1") << "msh22"
                              << "-1";
    QTest::newRow("msh41 -1") << "msh41"
                              << "-1";
  }

  void readsFreshGmshOutput() {
    QFETCH(QString, format);
    QFETCH(QString, dimension);
    QTemporaryDir dir;
    const std::string out = dir.filePath("fresh.msh").toStdString();
    QVERIFY(runGmsh(dataPath("gmsh/square_hole.geo") + " " + dimension.toStdString() + " -format " +
                    format.toStdString() + " -o " + out));
    const Project p = readFile(out);
    if (dimension == "-2") {
      QVERIFY(p.mesh);
      QVERIFY(std::abs(p.mesh->area() - (1 - std::numbers::pi / 16)) < 0.02);
      QCOMPARE(p.domain.holes.size(), size_t(1));
    } else {
      QVERIFY(!p.mesh);
      QCOMPARE(p.domain.vertices.size(), p.domain.segments.size());
    }
  }

  void skipsOtherSections() {
    QTemporaryDir dir;
    const std::string path = dir.filePath("extra.msh").toStdString();
    std::string text = readText(dataPath("gmsh/tiny_22.msh"));
    text +=
        "$NodeData\n1\n\"temperature\"\n1\n0.0\n3\n0\n1\n4\n10 1.5\n20 2.5\n30 3.5\n40 4.5\n"
        "$EndNodeData\n$Comments\nanything $at all\n$EndComments\n";
    writeText(path, text);
    QCOMPARE(readMsh(path).mesh->numTriangles(), 2);
  }

  void rejectsBadFiles_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<int>("line");
    QTest::addColumn<QString>("problem");
    const QString head = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n";
    const QString nodes = "$Nodes\n3\n1 0 0 0\n2 1 0 0\n3 0 1 0\n$EndNodes\n";
    QTest::newRow("empty") << "" << 1 << "unexpected end of file, expected $MeshFormat";
    QTest::newRow("no header") << "$Nodes\n" << 1 << "expected $MeshFormat";
    QTest::newRow("binary") << "$MeshFormat\n2.2 1 8\n" << 2 << "binary";
    QTest::newRow("version 4.0") << "$MeshFormat\n4 0 8\n" << 2 << "version '4' is not supported";
    QTest::newRow("version 3") << "$MeshFormat\n3.0 0 8\n" << 2 << "not supported";
    QTest::newRow("no end of format") << "$MeshFormat\n2.2 0 8\n$Nodes\n"
                                      << 3 << "expected $EndMeshFormat";
    QTest::newRow("no nodes") << head << 3 << "no $Nodes section";
    QTest::newRow("no elements") << head + nodes << 9 << "no $Elements section";
    QTest::newRow("elements first") << head + "$Elements\n0\n$EndElements\n"
                                    << 4 << "$Elements before $Nodes";
    QTest::newRow("junk between sections") << head + "junk\n" << 4 << "expected a section header";
    QTest::newRow("stray end") << head + "$EndNodes\n" << 4 << "unexpected '$EndNodes'";
    QTest::newRow("z") << head + "$Nodes\n1\n1 0 0 0.5\n$EndNodes\n" << 6 << "z = 0.5";
    QTest::newRow("duplicate node") << head + "$Nodes\n2\n1 0 0 0\n1 1 0 0\n$EndNodes\n"
                                    << 7 << "node 1 is defined twice";
    QTest::newRow("node count too high") << head + "$Nodes\n4\n1 0 0 0\n$EndNodes\n"
                                         << 7 << "expected node 2 of 4";
    QTest::newRow("node count too low") << head + "$Nodes\n1\n1 0 0 0\n2 1 0 0\n$EndNodes\n"
                                        << 7 << "expected $EndNodes";
    QTest::newRow("quad") << head + nodes + "$Elements\n1\n1 3 2 0 1 1 2 3 1\n$EndElements\n"
                          << 12 << "element type 3 (4-node quadrangle) is not supported";
    QTest::newRow("unknown node") << head + nodes + "$Elements\n1\n1 2 2 0 1 1 2 4\n$EndElements\n"
                                  << 12 << "node 4 is not in $Nodes";
    QTest::newRow("short element") << head + nodes + "$Elements\n1\n1 2 2 0 1 1 2\n$EndElements\n"
                                   << 12 << "expected 8 fields, found 7";
    QTest::newRow("long element") << head + nodes +
                                         "$Elements\n1\n1 2 2 0 1 1 2 3 3\n$EndElements\n"
                                  << 12 << "expected 8 fields, found 9";
    QTest::newRow("repeated node") << head + nodes + "$Elements\n1\n1 2 2 0 1 1 2 2\n$EndElements\n"
                                   << 12 << "uses the same node twice";
    QTest::newRow("duplicate element")
        << head + nodes + "$Elements\n2\n1 2 2 0 1 1 2 3\n1 1 2 0 1 1 2\n$EndElements\n"
        << 13 << "element 1 is defined twice";
    QTest::newRow("line off the mesh")
        << head +
               "$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 5 5 0\n$EndNodes\n"
               "$Elements\n2\n1 2 2 0 1 1 2 3\n2 1 2 0 1 3 4\n$EndElements\n"
        << 14 << "segment is not an edge";
    QTest::newRow("nothing") << head + nodes + "$Elements\n0\n$EndElements\n"
                             << 12 << "no points, lines or triangles";
    QTest::newRow("unterminated section") << head + "$Comments\nhello\n"
                                          << 5 << "expected $EndComments";
    QTest::newRow("unquoted name") << head + "$PhysicalNames\n1\n1 2 wall\n$EndPhysicalNames\n"
                                   << 6 << "double quotes";
    const QString head41 = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
    const QString nodes41 = "$Nodes\n1 3 1 3\n2 1 0 3\n1\n2\n3\n0 0 0\n1 0 0\n0 1 0\n$EndNodes\n";
    QTest::newRow("4.1 block count")
        << head41 + "$Nodes\n1 3 1 3\n2 1 0 2\n1\n2\n0 0 0\n1 0 0\n$EndNodes\n"
        << 5 << "announces 3 nodes, the blocks hold 2";
    QTest::newRow("4.1 block overflow") << head41 + "$Nodes\n1 1 1 3\n2 1 0 2\n"
                                        << 6 << "more nodes than the header's 1";
    QTest::newRow("4.1 tag outside range") << head41 + "$Nodes\n1 1 1 1\n2 1 0 1\n2\n"
                                           << 7 << "out of range [1, 1]";
    QTest::newRow("4.1 type in wrong dimension")
        << head41 + nodes41 + "$Elements\n1 1 1 1\n1 1 2 1\n1 1 2 3\n$EndElements\n"
        << 16 << "element type 2 in an entity of dimension 1";
    QTest::newRow("4.1 unknown entity")
        << head41 + "$Entities\n0 0 1 0\n1 0 0 0 1 1 0 0 0\n$EndEntities\n" + nodes41 +
               "$Elements\n1 1 1 1\n2 2 2 1\n1 1 2 3\n$EndElements\n"
        << 20 << "entity 2 of dimension 2 is not in $Entities";
    QTest::newRow("4.1 entity missing bounding count")
        << head41 + "$Entities\n0 0 1 0\n1 0 0 0 1 1 0 0\n$EndEntities\n"
        << 6 << "bounding entity count is missing";
    QTest::newRow("4.1 partitioned") << head41 + "$PartitionedEntities\n" << 4 << "partitioned";
    QTest::newRow("4.1 parametric fields")
        << head41 + "$Nodes\n1 1 1 1\n1 1 1 1\n1\n0 0 0\n$EndNodes\n"
        << 8 << "expected 4 fields, found 3";
  }

  void rejectsBadFiles() {
    QFETCH(QString, text);
    QFETCH(int, line);
    QFETCH(QString, problem);
    QTemporaryDir dir;
    const std::string path = dir.filePath("bad.msh").toStdString();
    writeText(path, text.toStdString());
    try {
      readFile(path);
      QFAIL("read without error");
    } catch (const FormatError& e) {
      QCOMPARE(e.file(), path);
      QVERIFY2(e.problem().find(problem.toStdString()) != std::string::npos, e.what());
      QCOMPARE(e.line(), line);
    }
  }

  void rejectsEveryTruncationAndCorruption_data() {
    QTest::addColumn<QString>("file");
    for (const char* f : {"tiny_22.msh", "tiny_41.msh", "square_hole_22.msh", "square_hole_41.msh",
                          "square_hole_boundary_22.msh", "square_hole_boundary_41.msh"})
      QTest::newRow(f) << f;
  }

  void rejectsEveryTruncationAndCorruption() {
    QFETCH(QString, file);
    QTemporaryDir dir;
    const std::string target = dir.filePath(file).toStdString();
    const std::string good = readText(dataPath("gmsh/" + file.toStdString()));
    std::vector<Damaged> cases = corruptions(good, false);
    const std::vector<Damaged> cuts = truncations(good, false);
    cases.insert(cases.end(), cuts.begin(), cuts.end());
    const std::string failure = firstMisread(cases, target, [&] { readFile(target); });
    QVERIFY2(failure.empty(), failure.c_str());
  }
};

QTEST_APPLESS_MAIN(TestIoGmsh)
#include "test_io_gmsh.moc"
