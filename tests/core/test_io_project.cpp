#include <QTest>

#include "core/io/file_io.h"
#include "core/io/project_format.h"
#include "test_io_support.h"

using namespace fm;
using namespace fm::test;

namespace {

Project sampleProject() {
  Project p;
  p.domain.addLoop({Vec2(0, 0), Vec2(3, 0), Vec2(3, 3), Vec2(0, 3)}, 1);
  p.domain.addLoop({Vec2(1, 1), Vec2(1, 2), Vec2(2, 2), Vec2(2, 1)}, 2);
  p.domain.vertices[0].targetSize = 0.1;
  p.domain.vertices[5].targetSize = 1.0 / 3.0;
  p.domain.holes.push_back(Vec2(1.5, 1.5));
  p.domain.regions.push_back({Vec2(0.5, 0.5), 4.0, 0.125});
  p.domain.regions.push_back({Vec2(2.5, 2.5), -1.5, -1.0});
  p.options.algorithm = Algorithm::DivideAndConquer;
  p.options.size.automatic = false;
  p.options.size.h = 0.2;
  p.options.size.sources.push_back({Vec2(0.25, 2.75), 0.05, 0.5});
  p.options.cleanup = false;
  p.options.threads = 3;
  p.options.front.maxBallDoublings = 3;
  p.options.front.existingNodeBonus = 1.5;
  p.options.partition.leafTriangles = 5000;
  p.options.partition.emptyZone = 0.5;
  p.options.delaunay.minAngle = 28.5;
  p.options.delaunay.maxArea = 0.25;
  p.options.delaunay.steinerBudget = 12345;
  TriMesh mesh;
  for (Vec2 q : {Vec2(0, 0), Vec2(3, 0), Vec2(3, 3), Vec2(0, 3), Vec2(1, 1), Vec2(2, 1), Vec2(2, 2),
                 Vec2(1, 2)})
    mesh.addPoint(q);
  for (int i = 0; i < 4; ++i) {
    const int o0 = i, o1 = (i + 1) % 4, i0 = 4 + i, i1 = 4 + (i + 1) % 4;
    mesh.addTriangle(o0, o1, i1, i);
    mesh.addTriangle(o0, i1, i0, 10 + i);
  }
  for (int i = 0; i < 4; ++i) mesh.segments.push_back({i, (i + 1) % 4, 1});
  for (int i = 0; i < 4; ++i) mesh.segments.push_back({4 + (i + 1) % 4, 4 + i, 2});
  mesh.buildAdjacency();
  p.mesh = mesh;
  return p;
}

void compareProjects(const Project& a, const Project& b) {
  QCOMPARE(a.domain.vertices.size(), b.domain.vertices.size());
  for (size_t i = 0; i < a.domain.vertices.size(); ++i) {
    QCOMPARE(a.domain.vertices[i].position, b.domain.vertices[i].position);
    QCOMPARE(a.domain.vertices[i].targetSize, b.domain.vertices[i].targetSize);
    QCOMPARE(a.domain.vertices[i].marker, b.domain.vertices[i].marker);
  }
  QCOMPARE(a.domain.segments.size(), b.domain.segments.size());
  for (size_t i = 0; i < a.domain.segments.size(); ++i) {
    QCOMPARE(a.domain.segments[i].a, b.domain.segments[i].a);
    QCOMPARE(a.domain.segments[i].b, b.domain.segments[i].b);
    QCOMPARE(a.domain.segments[i].marker, b.domain.segments[i].marker);
  }
  QCOMPARE(a.domain.holes, b.domain.holes);
  QCOMPARE(a.domain.regions.size(), b.domain.regions.size());
  for (size_t i = 0; i < a.domain.regions.size(); ++i) {
    QCOMPARE(a.domain.regions[i].point, b.domain.regions[i].point);
    QCOMPARE(a.domain.regions[i].attribute, b.domain.regions[i].attribute);
    QCOMPARE(a.domain.regions[i].maxArea, b.domain.regions[i].maxArea);
  }
  QCOMPARE(meshOptionsToJson(a.options).dump(), meshOptionsToJson(b.options).dump());
  QCOMPARE(bool(a.mesh), bool(b.mesh));
  if (a.mesh) {
    QCOMPARE(a.mesh->points, b.mesh->points);
    QCOMPARE(a.mesh->triangles, b.mesh->triangles);
    QCOMPARE(a.mesh->tags, b.mesh->tags);
    QCOMPARE(a.mesh->segments.size(), b.mesh->segments.size());
    for (size_t i = 0; i < a.mesh->segments.size(); ++i) {
      QCOMPARE(a.mesh->segments[i].a, b.mesh->segments[i].a);
      QCOMPARE(a.mesh->segments[i].b, b.mesh->segments[i].b);
      QCOMPARE(a.mesh->segments[i].marker, b.mesh->segments[i].marker);
    }
  }
}

const char* kMinimal = "{\"format\": \"frontmesh-project\", \"version\": 1}\n";

}  // namespace

class TestIoProject : public QObject {
  Q_OBJECT

 private slots:
  void roundTripsEverything() {
    const Project original = sampleProject();
    QTemporaryDir dir;
    const std::string path = dir.filePath("p.fmproj").toStdString();
    writeFile(path, original);
    compareProjects(readFile(path), original);
  }

  void roundTripsTheHybridChoices() {
    Project original;
    original.domain.addLoop({Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)}, 1);
    original.options.algorithm = Algorithm::Hybrid;
    HybridOptions& h = original.options.hybrid;
    h.areaFactor = 3.25;
    h.insertionsPerRound = 3;
    h.sweepsPerRound = 5;
    h.tolerance = 0.005;
    h.relaxedAfter = 7;
    h.relaxation = 0.5;
    h.maxRounds = 40;
    QTemporaryDir dir;
    const std::string path = dir.filePath("hybrid.fmproj").toStdString();
    writeProject(path, original);
    Project read = readProject(path);
    QCOMPARE(read.options.algorithm, Algorithm::Hybrid);
    QCOMPARE(read.options.hybrid.areaFactor, 3.25);
    QCOMPARE(read.options.hybrid.insertionsPerRound, 3);
    QCOMPARE(read.options.hybrid.sweepsPerRound, 5);
    QCOMPARE(read.options.hybrid.tolerance, 0.005);
    QCOMPARE(read.options.hybrid.relaxedAfter, 7);
    QCOMPARE(read.options.hybrid.relaxation, 0.5);
    QCOMPARE(read.options.hybrid.maxRounds, 40);
    QVERIFY(!read.options.size.hybrid);
    // The front sized by the hybrid's field.
    original.options.algorithm = Algorithm::AdvancingFront;
    original.options.size.automatic = true;
    original.options.size.hybrid = true;
    writeProject(path, original);
    read = readProject(path);
    QCOMPARE(read.options.algorithm, Algorithm::AdvancingFront);
    QVERIFY(read.options.size.automatic);
    QVERIFY(read.options.size.hybrid);
    QCOMPARE(read.options.hybrid.sweepsPerRound, 5);
  }

  void roundTripsWithoutMesh() {
    Project original = sampleProject();
    original.mesh.reset();
    QTemporaryDir dir;
    const std::string path = dir.filePath("p.fmproj").toStdString();
    writeProject(path, original);
    const Project read = readProject(path);
    QVERIFY(!read.mesh);
    compareProjects(read, original);
  }

  void emptyProjectRoundTrips() {
    QTemporaryDir dir;
    const std::string path = dir.filePath("empty.fmproj").toStdString();
    writeProject(path, Project{});
    const Project read = readProject(path);
    QVERIFY(read.domain.empty());
    QVERIFY(!read.mesh);
  }

  void missingFieldsTakeTheDefaults() {
    QTemporaryDir dir;
    const std::string path = dir.filePath("old.fmproj").toStdString();
    writeText(path,
              "{\"format\": \"frontmesh-project\", \"version\": 1,\n"
              " \"domain\": {\"vertices\": [{\"x\": 1, \"y\": 2}], \"segments\": []},\n"
              " \"options\": {\"threads\": 2, \"size\": {\"h\": 0.5}},\n"
              " \"some future field\": [1, 2, 3]}\n");
    const Project read = readProject(path);
    QCOMPARE(read.domain.vertices.size(), size_t(1));
    QCOMPARE(read.domain.vertices[0].targetSize, DomainVertex{}.targetSize);
    QCOMPARE(read.domain.vertices[0].marker, DomainVertex{}.marker);
    MeshOptions expected;
    expected.threads = 2;
    expected.size.h = 0.5;
    QCOMPARE(meshOptionsToJson(read.options).dump(), meshOptionsToJson(expected).dump());
    writeText(path, kMinimal);
    QCOMPARE(meshOptionsToJson(readProject(path).options).dump(),
             meshOptionsToJson(MeshOptions{}).dump());
  }

  void optionsWriteEveryField() {
    const nlohmann::ordered_json json = meshOptionsToJson(MeshOptions{});
    for (const char* key :
         {"algorithm", "size", "front", "partition", "delaunay", "hybrid", "cleanup", "threads"})
      QVERIFY2(json.contains(key), key);
    for (const char* key : {"automatic", "hybrid", "h", "sources"})
      QVERIFY2(json["size"].contains(key), key);
  }

  void meshWithoutDomainGetsItsBoundary() {
    QTemporaryDir dir;
    const std::string path = dir.filePath("m.fmproj").toStdString();
    writeText(path,
              "{\"format\": \"frontmesh-project\", \"version\": 1, \"mesh\": {\n"
              "\"points\": [[0, 0], [1, 0], [0, 1]], \"triangles\": [[0, 2, 1]]}}\n");
    const Project read = readProject(path);
    QVERIFY(read.mesh);
    QCOMPARE(read.mesh->triangles[0], (Triangle{0, 1, 2}));  // made counter-clockwise
    QCOMPARE(read.mesh->tags, std::vector<int>{0});
    QCOMPARE(read.domain.segments.size(), size_t(3));
  }

  void rejectsBadFiles_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<int>("line");
    QTest::addColumn<QString>("problem");
    const QString head = "{\"format\": \"frontmesh-project\", \"version\": 1,\n";
    QTest::newRow("empty") << "" << 1 << "invalid JSON";
    QTest::newRow("not json") << "hello\n" << 1 << "invalid JSON";
    QTest::newRow("array") << "[1, 2]\n" << 1 << "expected a JSON object";
    QTest::newRow("other json") << "{\"a\": 1}\n" << 1 << "not a FrontMesh project";
    QTest::newRow("no version") << "{\"format\": \"frontmesh-project\"}\n" << 1 << "format version";
    QTest::newRow("newer") << "{\"format\": \"frontmesh-project\",\n\"version\": 2}\n"
                           << 2 << "newer FrontMesh (format version 2)";
    QTest::newRow("trailing junk") << QString(kMinimal) + "x\n" << 2 << "invalid JSON";
    QTest::newRow("syntax error on line 3")
        << head + "\"domain\": {\n\"vertices\": [{\"x\": 1,, \"y\": 2}]}}\n"
        << 3 << "invalid JSON";
    QTest::newRow("huge number")
        << head + "\"domain\": {\n\"vertices\": [{\"x\": 1e999, \"y\": 2}]}}\n"
        << 3 << "1e999 is out of the range";
    QTest::newRow("huge integer")
        << head + "\"domain\": {\n\"vertices\": [{\"x\": \"1e999\", \"y\": " + QString(400, '9') +
               "}]}}\n"
        << 3 << "is out of the range";
    QTest::newRow("vertex without y")
        << head + "\"domain\": {\"vertices\": [\n{\"x\": 1},\n{\"x\": 1, \"y\": 2}]}}\n"
        << 3 << "/domain/vertices/0: \"y\" is missing";
    QTest::newRow("string coordinate")
        << head + "\"domain\": {\"vertices\": [\n{\"x\": 1, \"y\": \"2\"}]}}\n"
        << 3 << "/domain/vertices/0/y: expected a number, found string";
    QTest::newRow("negative size")
        << head + "\"domain\": {\"vertices\": [\n{\"x\": 1, \"y\": 2, \"size\": -1}]}}\n"
        << 3 << "cannot be negative";
    QTest::newRow("segment out of range")
        << head +
               "\"domain\": {\"vertices\": [{\"x\": 1, \"y\": 2}, {\"x\": 2, \"y\": 2}],\n"
               "\"segments\": [\n{\"a\": 0, \"b\": 1},\n{\"a\": 0, \"b\": 2}]}}\n"
        << 5 << "/domain/segments/1/b: vertex 2 does not exist (there are 2)";
    QTest::newRow("fractional marker")
        << head + "\"domain\": {\"vertices\": [\n{\"x\": 1, \"y\": 2, \"marker\": 1.5}]}}\n"
        << 3 << "expected an integer, found number";
    QTest::newRow("hole of three") << head + "\"domain\": {\"holes\": [\n[1, 2, 3]]}}\n"
                                   << 3 << "/domain/holes/0: expected 2 entries, found 3";
    QTest::newRow("unknown algorithm") << head + "\"options\": {\n\"algorithm\": \"magic\"}}\n"
                                       << 3 << "unknown algorithm 'magic'";
    QTest::newRow("threads as string") << head + "\"options\": {\"threads\":\n\"4\"}}\n"
                                       << 3 << "/options/threads: expected an integer";
    QTest::newRow("leaf size zero")
        << head + "\"options\": {\"partition\":\n{\"leaf_triangles\": 0}}}\n"
        << 3 << "/options/partition: leaf_triangles must be at least 1";
    QTest::newRow("negative threads") << head + "\"options\": {\"threads\":\n-2}}\n"
                                      << 3 << "/options/threads: the thread count must be";
    QTest::newRow("hybrid area factor zero")
        << head + "\"options\": {\"hybrid\":\n{\"area_factor\": 0}}}\n"
        << 3 << "/options/hybrid: area_factor must be a positive number";
    QTest::newRow("hybrid rounds as string")
        << head + "\"options\": {\"hybrid\": {\"max_rounds\":\n\"9\"}}}\n"
        << 3 << "/options/hybrid/max_rounds: expected an integer";
    QTest::newRow("options not an object") << head + "\"options\":\n[]}\n"
                                           << 3 << "/options: expected an object";
    QTest::newRow("mesh corner out of range")
        << head +
               "\"mesh\": {\"points\": [[0, 0], [1, 0], [0, 1]],\n\"triangles\": [\n[0, 1, 3]]}}\n"
        << 4 << "/mesh/triangles/0/2: point 3 does not exist";
    QTest::newRow("mesh overlap")
        << head +
               "\"mesh\": {\"points\": [[0, 0], [1, 0], [0, 1], [1, 1]],\n\"triangles\": [\n"
               "[0, 1, 2],\n[0, 1, 3]]}}\n"
        << 5 << "/mesh/triangles/1: triangle overlaps another";
    QTest::newRow("mesh tags count")
        << head +
               "\"mesh\": {\"points\": [[0, 0], [1, 0], [0, 1]], \"triangles\": [[0, 1, 2]],\n"
               "\"tags\": [1, 2]}}\n"
        << 3 << "one tag per triangle";
    QTest::newRow("mesh segment off the mesh")
        << head +
               "\"mesh\": {\"points\": [[0, 0], [1, 0], [0, 1], [1, 1]],\n"
               "\"triangles\": [[0, 1, 2]],\n\"segments\": [\n[2, 3, 1]]}}\n"
        << 5 << "/mesh/segments/0: segment is not an edge";
    QTest::newRow("mesh without points") << head + "\"mesh\": {\"triangles\": []}}\n"
                                         << 2 << "/mesh: \"points\" is missing";
  }

  void rejectsBadFiles() {
    QFETCH(QString, text);
    QFETCH(int, line);
    QFETCH(QString, problem);
    QTemporaryDir dir;
    const std::string path = dir.filePath("bad.fmproj").toStdString();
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

  void rejectsEveryTruncationAndCorruption() {
    QTemporaryDir dir;
    const std::string good = dir.filePath("good.fmproj").toStdString();
    writeProject(good, sampleProject());
    const std::string text = readText(good);
    std::vector<Damaged> cases = corruptions(text, false);
    const std::vector<Damaged> cuts = truncations(text, false);
    cases.insert(cases.end(), cuts.begin(), cuts.end());
    QVERIFY(cases.size() > 400);
    const std::string target = dir.filePath("damaged.fmproj").toStdString();
    const std::string failure = firstMisread(cases, target, [&] { readFile(target); });
    QVERIFY2(failure.empty(), failure.c_str());
  }

  void refusesToWriteNonFiniteValues() {
    Project p = sampleProject();
    p.mesh->points[3].x() = std::numeric_limits<double>::quiet_NaN();
    QTemporaryDir dir;
    const std::string path = dir.filePath("nan.fmproj").toStdString();
    QVERIFY_THROWS_EXCEPTION(FormatError, writeProject(path, p));
    QVERIFY(!QFile::exists(QString::fromStdString(path)));
  }
};

QTEST_APPLESS_MAIN(TestIoProject)
#include "test_io_project.moc"
