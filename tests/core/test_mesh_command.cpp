#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>
#include <cmath>
#include <csignal>
#include <fstream>
#include <set>

#include "core/io/file_io.h"
#include "core/mesh/verify_topology.h"
#include "core/pipeline/make_mesher.h"
#include "core/pipeline/mesh_pipeline.h"
#include "support/cli_run.h"

using namespace fm;
using namespace fm::test;

namespace {

QString writePoly(const QString& name, const std::string& text) {
  const QString path = QDir::tempPath() + "/" + name;
  std::ofstream(path.toStdString()) << text;
  return path;
}

const char* kSquareWithHole =
    "8 2 0 1\n1 0 0 1\n2 1 0 1\n3 1 1 1\n4 0 1 1\n5 0.4 0.4 2\n6 0.6 0.4 2\n7 0.6 0.6 2\n"
    "8 0.4 0.6 2\n8 1\n1 1 2 1\n2 2 3 1\n3 3 4 1\n4 4 1 1\n5 5 6 2\n6 6 7 2\n7 7 8 2\n8 8 5 2\n"
    "1\n1 0.5 0.5\n";

}  // namespace

class TestMeshCommand : public QObject {
  Q_OBJECT

 private slots:
  void meshesWithStatsAndTrace() {
    const QString in = writePoly("fm_cli_square.poly", kSquareWithHole);
    const QString out = QDir::tempPath() + "/fm_cli_square_mesh.ele";
    const QString trace = QDir::tempPath() + "/fm_cli_square.jsonl";
    const CliRun r = runCli({"mesh", in, "-o", out, "--size", "0.05", "--stats", "--trace", trace});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    const QJsonDocument stats = QJsonDocument::fromJson(r.out.toUtf8());
    QVERIFY2(stats.isObject(), qPrintable(r.out));
    const QJsonObject o = stats.object();
    for (const char* key : {"triangles", "vertices", "seconds", "quality", "steps"})
      QVERIFY2(o.contains(key), key);
    for (const char* phase : {"read", "validate", "sizing", "mesh", "cleanup", "write"})
      QVERIFY2(o["seconds"].toObject().contains(phase), phase);
    QVERIFY(o["triangles"].toInt() > 300);
    QVERIFY(o["quality"].toObject()["radius_ratio"].toObject()["min"].toDouble() > 0);
    const Project mesh = readFile(out.toStdString());
    QVERIFY(mesh.mesh);
    QCOMPARE(mesh.mesh->numTriangles(), o["triangles"].toInt());
    QFile traceFile(trace);
    QVERIFY(traceFile.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = traceFile.readAll().trimmed().split('\n');
    QCOMPARE(lines.size(), o["triangles"].toInt() + 1);  // the header, then one line per step
  }

  // Segments longer than the size are split by default (20 pieces for the outer sides, 4 for the
  // hole's at 0.05), counted by --stats; --keep-boundary keeps them whole.
  void statsCountTheSplitSegments() {
    const QString in = writePoly("fm_cli_split.poly", kSquareWithHole);
    const QString out = QDir::tempPath() + "/fm_cli_split.msh";
    CliRun r = runCli({"mesh", in, "-o", out, "--size", "0.05", "--stats"});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
    QCOMPARE(o["keep_boundary"].toBool(), false);
    QCOMPARE(o["split_segments"].toInt(), 8);
    QCOMPARE(o["added_boundary_vertices"].toInt(), 4 * 19 + 4 * 3);
    const Project split = readFile(out.toStdString());
    QVERIFY(split.mesh);
    QCOMPARE(verifyTopology(*split.mesh, readFile(in.toStdString()).domain).ok(), true);
    r = runCli({"mesh", in, "-o", out, "--size", "0.05", "--stats", "--keep-boundary"});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    o = QJsonDocument::fromJson(r.out.toUtf8()).object();
    QCOMPARE(o["keep_boundary"].toBool(), true);
    QCOMPARE(o["split_segments"].toInt(), 0);
    QCOMPARE(o["added_boundary_vertices"].toInt(), 0);
  }

  void statsReportTheCleanup() {
    // A sample with a resampled boundary: the light cleanup has a sensible mesh to work on.
    const QString in = FRONTMESH_SAMPLES "/square_circle_hole.poly";
    const QString out = QDir::tempPath() + "/fm_cli_square3_mesh.ele";
    const CliRun r = runCli({"mesh", in, "-o", out, "--stats"});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
    const QJsonObject cleanup = o["cleanup_report"].toObject();
    const QJsonObject before = cleanup["before"].toObject(), after = cleanup["after"].toObject();
    QCOMPARE(before["triangles"].toInt(), o["triangles"].toInt());
    QCOMPARE(after["min_radius_ratio"].toDouble(),
             o["quality"].toObject()["radius_ratio"].toObject()["min"].toDouble());
    QVERIFY(after["mean_radius_ratio"].toDouble() > before["mean_radius_ratio"].toDouble());
    QCOMPARE(cleanup["stages"].toArray().size(), 3);
    QVERIFY(cleanup["moves"].toInt() > 0);

    const CliRun raw = runCli({"mesh", in, "-o", out, "--stats", "--no-cleanup"});
    QVERIFY2(raw.exitCode == 0, qPrintable(raw.err));
    const QJsonObject rawStats = QJsonDocument::fromJson(raw.out.toUtf8()).object();
    QVERIFY(!rawStats.contains("cleanup_report"));
    // The cleanup started from the raw mesh.
    QCOMPARE(before["min_radius_ratio"].toDouble(),
             rawStats["quality"].toObject()["radius_ratio"].toObject()["min"].toDouble());
  }

  void divideAndConquerWritesPartitionTags() {
    const QString in = writePoly("fm_cli_dc.poly", kSquareWithHole);
    QByteArray files[2];
    for (int threads : {1, 2}) {
      const QString out = QDir::tempPath() + QString("/fm_cli_dc_%1.msh").arg(threads);
      const CliRun r =
          runCli({"mesh", in, "-o", out, "--size", "0.01", "--algorithm", "dc", "--leaf-size",
                  "800", "--empty-zone", "1.5", "--threads", QString::number(threads), "--stats"});
      QVERIFY2(r.exitCode == 0, qPrintable(r.err));
      const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
      QCOMPARE(o["algorithm"].toString(), QString("dc"));
      const QJsonObject partition = o["partition"].toObject();
      QCOMPARE(partition["leaf_triangles"].toDouble(), 800.0);
      QCOMPARE(partition["empty_zone"].toDouble(), 1.5);
      QCOMPARE(partition["threads"].toInt(), threads);
      const int nodes = partition["nodes"].toInt();
      QVERIFY(nodes >= 15);
      QCOMPARE(partition["leaves"].toInt(), (nodes + 1) / 2);
      const int leafTriangles = partition["leaf_zones"].toObject()["triangles"].toInt();
      const int mergeTriangles = partition["merge_zones"].toObject()["triangles"].toInt();
      QVERIFY(leafTriangles > 0 && mergeTriangles > 0);
      QCOMPARE(leafTriangles + mergeTriangles, o["triangles"].toInt());

      // The .msh element tags are the partition nodes that made the triangles.
      const Project mesh = readFile(out.toStdString());
      QVERIFY(mesh.mesh);
      QCOMPARE(mesh.mesh->numTriangles(), o["triangles"].toInt());
      MeshOptions options;
      options.algorithm = Algorithm::DivideAndConquer;
      options.size.automatic = false;
      options.size.h = 0.01;
      options.partition = {800, 1.5};
      const MeshResult direct = meshDomain(readFile(in.toStdString()).domain, options);
      QVERIFY(direct.ok());
      QCOMPARE(mesh.mesh->tags, direct.mesh.tags);
      const std::set<int> tags(mesh.mesh->tags.begin(), mesh.mesh->tags.end());
      QVERIFY(*tags.begin() >= 1 && *tags.rbegin() <= nodes);
      QVERIFY(static_cast<int>(tags.size()) > nodes / 2);
      QFile file(out);
      QVERIFY(file.open(QIODevice::ReadOnly));
      files[threads - 1] = file.readAll();
    }
    QCOMPARE(files[0], files[1]);  // the same mesh for any thread count
  }

  void divideAndConquerOptionsAreChecked() {
    const QString in = writePoly("fm_cli_dc2.poly", kSquareWithHole);
    const QString out = QDir::tempPath() + "/fm_cli_dc2.msh";
    QCOMPARE(runCli({"mesh", in, "-o", out, "--algorithm", "dc", "--leaf-size", "0"}).exitCode, 2);
    QCOMPARE(runCli({"mesh", in, "-o", out, "--algorithm", "dc", "--empty-zone", "-1"}).exitCode,
             2);
    QCOMPARE(runCli({"mesh", in, "-o", out, "--algorithm", "dc", "--threads", "x"}).exitCode, 2);
    QCOMPARE(runCli({"mesh", in, "-o", out, "--leaf-size", "100"}).exitCode, 2);  // af: no leaves
    QCOMPARE(runCli({"mesh", in, "-o", out, "--threads", "2"}).exitCode, 0);      // af writes on 2
    QCOMPARE(runCli({"mesh", in, "-o", out + ".ele", "--binary"}).exitCode, 2);   // .msh only
    QCOMPARE(
        runCli({"mesh", in, "-o", out, "--algorithm", "dc", "--trace", out + ".jsonl"}).exitCode,
        2);
  }

  void invalidDomainExitsOneWithTheIssues() {
    // Two crossing segments inside a square, named as the file numbers them (from 1), as `check`
    // names them.
    const QString in = writePoly("fm_cli_bad.poly",
                                 "6 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n5 0 0.5\n6 1 0.2\n6 0\n"
                                 "1 1 2\n2 2 3\n3 3 4\n4 4 1\n5 1 3\n6 2 4\n0\n");
    const CliRun r = runCli({"mesh", in, "-o", QDir::tempPath() + "/fm_cli_bad_mesh.ele"});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("error: segments 5 and 6 cross at (0.5, 0.5)"), qPrintable(r.err));
  }

  void usageErrorsExitTwo() {
    const QString in = writePoly("fm_cli_square2.poly", kSquareWithHole);
    QCOMPARE(runCli({"mesh", in}).exitCode, 2);
    QCOMPARE(runCli({"mesh", in, "-o", "x.ele", "--size", "-1"}).exitCode, 2);
    QCOMPARE(runCli({"mesh", in, "-o", "x.ele", "--algorithm", "magic"}).exitCode, 2);
  }

  // A size that would make more triangles than the limit is refused before meshing, unless
  // forced; the estimate is the pipeline's (uniform size: the area over sqrt(3)/4 h^2).
  void oversizedRunsNeedForce() {
    const QString in = writePoly("fm_cli_limit.poly", kSquareWithHole);
    const QString out = QDir::tempPath() + "/fm_cli_limit_mesh.ele";
    QFile::remove(out);
    CliRun r = runCli({"mesh", in, "-o", out, "--size", "1e-5"});  // ~2e10 triangles
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("--force"), qPrintable(r.err));
    QVERIFY(!QFile::exists(out));
    r = runCli({"mesh", in, "-o", out, "--size", "0.05", "--max-triangles", "100"});
    QCOMPARE(r.exitCode, 1);
    QVERIFY(!QFile::exists(out));
    r = runCli({"mesh", in, "-o", out, "--size", "0.05", "--max-triangles", "100", "--force"});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    QVERIFY(readFile(out.toStdString()).mesh->numTriangles() > 100);

    Domain d;
    d.addLoop({Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)});
    MeshOptions options;
    options.size.automatic = false;
    options.size.h = 0.01;
    const double expected = planMesh(d, options).expectedTriangles;
    QVERIFY2(std::abs(expected - 1.0 / (std::sqrt(3.0) / 4 * 1e-4)) < 1e-6 * expected,
             qPrintable(QString::number(expected)));
    options.maxTriangles = 0.5 * expected;
    const MeshResult refused = meshDomain(d, options);
    QCOMPARE(refused.status, MeshResult::Status::Failed);
    QCOMPARE(refused.error->kind, OperationError::Kind::TooLarge);
    QCOMPARE(refused.mesh.numTriangles(), 0);
  }

  // SIGINT stops a long run at its next check: the command exits with 130 soon after, writing
  // nothing.
  void interruptCancelsTheRun() {
    const QString in = writePoly("fm_cli_interrupt.poly", kSquareWithHole);
    const QString out = QDir::tempPath() + "/fm_cli_interrupt_mesh.ele";
    QFile::remove(out);
    QProcess process;
    process.start(FRONTMESH_CLI, {"mesh", in, "-o", out, "--size", "0.0007"});  // ~4M triangles
    QVERIFY(process.waitForStarted());
    QThread::msleep(1500);  // reading, validating and sizing take milliseconds: it is meshing
    QCOMPARE(process.state(), QProcess::Running);
    QElapsedTimer clock;
    clock.start();
    ::kill(static_cast<pid_t>(process.processId()), SIGINT);
    QVERIFY(process.waitForFinished(10000));
    const qint64 ms = clock.elapsed();
    qInfo("SIGINT to exit: %lld ms", static_cast<long long>(ms));
    QCOMPARE(process.exitStatus(), QProcess::NormalExit);
    QCOMPARE(process.exitCode(), 130);
    QVERIFY(!QFile::exists(out));
    QVERIFY2(ms < 1000, qPrintable(QString("%1 ms").arg(ms)));  // 100 ms when the machine is idle
  }

  void badFrontOptionsAreRefused() {
    Domain d;
    d.addLoop({Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)});
    MeshOptions options;
    options.front.ballRadius = 0.1;  // below the proximity radii
    const MeshResult result = meshDomain(d, options);
    QCOMPARE(result.status, MeshResult::Status::Failed);
    QCOMPARE(result.error->kind, OperationError::Kind::InvalidOptions);
    QCOMPARE(planMesh(d, options).optionProblems.at(0).option, std::string("front"));
  }

  void pipelineRefusesAnInvalidDomain() {
    Domain d;
    d.addLoop({Vec2(0, 0), Vec2(1, 0), Vec2(0, 1), Vec2(1, 1)});  // a bow tie
    const MeshResult result = meshDomain(d, MeshOptions{});
    QCOMPARE(result.status, MeshResult::Status::InvalidDomain);
    QVERIFY(!result.issues.empty());
  }
};

QTEST_APPLESS_MAIN(TestMeshCommand)
#include "test_mesh_command.moc"
