#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <cstdlib>

#include "core/io/file_io.h"
#include "support/cli_run.h"
#include "support/test_meshes.h"
#include "test_io_support.h"

using namespace fm;
using namespace fm::test;

namespace {

QString sample(const char* name) {
  return QString(FRONTMESH_SAMPLES) + "/" + name;
}

QString data(const char* name) {
  return QString(FRONTMESH_TEST_DATA) + "/" + name;
}

}  // namespace

class TestIoConvert : public QObject {
  Q_OBJECT

 private slots:
  // The writers format large files in chunks on several threads; the bytes must not depend on
  // the thread count. 200 x 160 squares: 64000 triangles, 32361 points (chunks of 32768 items
  // split the triangles and, through the coordinates' lines, the nodes).
  void writesTheSameBytesOnAnyNumberOfThreads_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<int>("version");
    QTest::addColumn<bool>("binary");
    QTest::newRow("msh 4.1") << "out.msh" << int(MshVersion::V41) << false;
    QTest::newRow("msh 4.1 binary") << "out.msh" << int(MshVersion::V41) << true;
    QTest::newRow("msh 2.2") << "out.msh" << int(MshVersion::V22) << false;
    QTest::newRow("ele") << "out.ele" << int(MshVersion::V41) << false;
    QTest::newRow("vtu") << "out.vtu" << int(MshVersion::V41) << false;
    QTest::newRow("fmproj") << "out.fmproj" << int(MshVersion::V41) << false;
  }

  void writesTheSameBytesOnAnyNumberOfThreads() {
    QFETCH(QString, name);
    QFETCH(int, version);
    QFETCH(bool, binary);
    TriMesh mesh = structuredRectangle(200, 160, 2.0, 1.6);
    jitterInterior(mesh, 0.2, 7);  // coordinates of every length
    for (int t = 0; t < mesh.numTriangles(); ++t) mesh.tags[static_cast<size_t>(t)] = 1 + t % 3;
    const Project project{domainOf(mesh), mesh, MeshOptions{}};
    QTemporaryDir dir;
    std::string first;
    for (int threads : {1, 2, 3, 0}) {
      const std::string path = dir.filePath(QString::number(threads) + "_" + name).toStdString();
      WriteOptions options;
      options.mshVersion = MshVersion(version);
      options.mshBinary = binary;
      options.threads = threads;
      writeFile(path, project, options);
      const std::string bytes = readText(path);
      QVERIFY(bytes.size() > 500000);
      if (first.empty())
        first = bytes;
      else
        QVERIFY2(bytes == first, qPrintable(QString("%1 threads differ").arg(threads)));
    }
    // And it reads back as the mesh written.
    if (!name.endsWith(".vtu")) {
      const Project read = readFile(dir.filePath("1_" + name).toStdString());
      QVERIFY(read.mesh);
      QCOMPARE(read.mesh->numTriangles(), mesh.numTriangles());
      QCOMPARE(read.mesh->points, mesh.points);
    }
  }

  void samplePolyToMshLoadsInGmsh_data() {
    QTest::addColumn<QString>("version");
    QTest::newRow("4.1") << "4.1";
    QTest::newRow("2.2") << "2.2";
  }

  void samplePolyToMshLoadsInGmsh() {
    QFETCH(QString, version);
    QTemporaryDir dir;
    const QString out = dir.filePath("out.msh");
    const CliRun run =
        runCli({"convert", sample("square_circle_hole.poly"), out, "--msh-version", version});
    QCOMPARE(run.exitCode, 0);
    QVERIFY2(run.err.isEmpty(), qPrintable(run.err));
    QVERIFY(run.out.contains("-> " + out));
    QVERIFY(
        readText(out.toStdString()).rfind("$MeshFormat\n" + version.toStdString() + " 0 8\n", 0) ==
        0);
    const Domain original = readFile(sample("square_circle_hole.poly").toStdString()).domain;
    const Domain converted = readFile(out.toStdString()).domain;
    QCOMPARE(converted.vertices.size(), original.vertices.size());
    QCOMPARE(converted.segments.size(), original.segments.size());
    // gmsh loads it and saves the same segments.
    const QString reloaded = dir.filePath("reloaded.msh");
    const std::string command = "gmsh " + out.toStdString() + " -0 -o " + reloaded.toStdString() +
                                " -format msh22 > /dev/null 2>&1";
    QCOMPARE(std::system(command.c_str()), 0);
    QCOMPARE(readFile(reloaded.toStdString()).domain.segments.size(), original.segments.size());
  }

  void meshThroughEveryFormat() {
    QTemporaryDir dir;
    const Project start = readFile(data("gmsh/square_hole_41.msh").toStdString());
    // Writing d.node writes the pair d.node + d.ele; the mesh is read back from d.ele.
    const QStringList steps = {data("gmsh/square_hole_41.msh"),
                               "a.ele",
                               "a.ele",
                               "b.fmproj",
                               "b.fmproj",
                               "c.msh",
                               "c.msh",
                               "d.node",
                               "d.ele",
                               "e.msh"};
    for (qsizetype i = 0; i < steps.size(); i += 2) {
      const QString in = i == 0 ? steps[i] : dir.filePath(steps[i]);
      const CliRun run = runCli({"convert", in, dir.filePath(steps[i + 1])});
      QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    }
    const Project end = readFile(dir.filePath("e.msh").toStdString());
    QVERIFY(end.mesh);
    QCOMPARE(end.mesh->points, start.mesh->points);
    QCOMPARE(end.mesh->triangles, start.mesh->triangles);
    QCOMPARE(end.mesh->tags, start.mesh->tags);
    QCOMPARE(end.mesh->segments.size(), start.mesh->segments.size());
    QCOMPARE(end.domain.holes.size(), size_t(1));
  }

  void writesAnSvgFigure() {
    QTemporaryDir dir;
    const QString out = dir.filePath("figure.svg");
    const CliRun run =
        runCli({"convert", data("gmsh/square_hole_22.msh"), out, "--colour-by", "min-angle"});
    QCOMPARE(run.exitCode, 0);
    const std::string svg = readText(out.toStdString());
    QVERIFY(svg.rfind("<?xml", 0) == 0);
    QVERIFY(svg.find("viewBox=") != std::string::npos);
    size_t polygons = 0;
    for (size_t at = 0; (at = svg.find("<polygon", at)) != std::string::npos; ++at) ++polygons;
    QCOMPARE(polygons, size_t(48));
  }

  void badInputExitsOneWithTheLine() {
    QTemporaryDir dir;
    const QString bad = dir.filePath("bad.poly");
    writeText(bad.toStdString(), "3 2 0 0\n1 0 0\n2 1 0\n3 0 x\n3 0\n");
    const CliRun run = runCli({"convert", bad, dir.filePath("out.msh")});
    QCOMPARE(run.exitCode, 1);
    QVERIFY2(run.err.contains(bad + ":4: y 'x' is not a number"), qPrintable(run.err));
    QVERIFY(!QFile::exists(dir.filePath("out.msh")));
  }

  void missingInputExitsOne() {
    const CliRun run = runCli({"convert", "/nonexistent/in.poly", "/tmp/out.msh"});
    QCOMPARE(run.exitCode, 1);
    QVERIFY(run.err.contains("/nonexistent/in.poly: cannot open"));
  }

  void domainToEleExitsOne() {
    QTemporaryDir dir;
    const CliRun run = runCli({"convert", sample("e_shape.poly"), dir.filePath("e.ele")});
    QCOMPARE(run.exitCode, 1);
    QVERIFY(run.err.contains("holds a domain and no mesh"));
  }

  void usageErrorsExitTwo_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("message");
    QTest::newRow("one argument") << QStringList{"convert", "a.poly"} << "needs IN OUT";
    QTest::newRow("three arguments")
        << QStringList{"convert", "a.poly", "b.msh", "c.msh"} << "unexpected argument 'c.msh'";
    QTest::newRow("unknown output")
        << QStringList{"convert", "a.poly", "b.stl"} << "the output must be one of";
    QTest::newRow("unknown input")
        << QStringList{"convert", "a.stl", "b.msh"} << "the input must be one of";
    QTest::newRow("msh version") << QStringList{"convert", "a.poly", "b.msh", "--msh-version", "3"}
                                 << "--msh-version must be 2.2 or 4.1";
    QTest::newRow("colour metric")
        << QStringList{"convert", "a.msh", "b.svg", "--colour-by", "x"} << "--colour-by must be";
    QTest::newRow("unknown option")
        << QStringList{"convert", "a.poly", "b.msh", "--fast"} << "unknown option '--fast'";
  }

  void usageErrorsExitTwo() {
    QFETCH(QStringList, args);
    QFETCH(QString, message);
    const CliRun run = runCli(args);
    QCOMPARE(run.exitCode, 2);
    QVERIFY2(run.err.contains(message), qPrintable(run.err));
    QVERIFY(run.err.contains("usage: frontmesh-cli convert IN OUT"));
  }

  void help() {
    const CliRun run = runCli({"convert", "--help"});
    QCOMPARE(run.exitCode, 0);
    QVERIFY(run.out.contains("--msh-version"));
  }
};

QTEST_APPLESS_MAIN(TestIoConvert)
#include "test_io_convert.moc"
