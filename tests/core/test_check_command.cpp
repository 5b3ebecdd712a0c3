#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include "core/io/file_io.h"
#include "support/cli_run.h"

using namespace fm;
using namespace fm::test;

namespace {

QString writeText(const QTemporaryDir& dir, const QString& name, const QString& text) {
  const QString path = dir.filePath(name);
  QFile file(path);
  file.open(QIODevice::WriteOnly | QIODevice::Text);
  file.write(text.toUtf8());
  return path;
}

const char* kBowTie =
    "# a bow-tie: sides 1 and 3 cross\n"
    "4 2 0 0\n1 0 0\n2 1 1\n3 1 0\n4 0 1\n"
    "4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n"
    "0\n";

const char* kSquareWithStray =
    "5 2 0 0\n1 0 0\n2 2 0\n3 2 2\n4 0 2\n5 1 1\n"
    "4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n"
    "0\n";

}  // namespace

class TestCheckCommand : public QObject {
  Q_OBJECT

 private slots:
  void bowTieNamesSegmentsAndPoint() {
    QTemporaryDir dir;
    const QString path = writeText(dir, "bowtie.poly", kBowTie);
    const CliRun run = runCli({"check", path});
    QCOMPARE(run.exitCode, 1);
    QCOMPARE(run.out, path + ": error: segments 1 and 3 cross at (0.5, 0.5)\n");
    QVERIFY(run.err.contains("invalid domain: 1 error"));
  }

  void validDomainWithWarning() {
    QTemporaryDir dir;
    const QString path = writeText(dir, "square.poly", kSquareWithStray);
    const CliRun run = runCli({"check", path});
    QCOMPARE(run.exitCode, 0);
    QVERIFY2(run.out.contains(path + ": warning: vertex 5 at (1, 1) is on no segment"),
             qPrintable(run.out));
    QVERIFY(run.out.contains(path + ": ok: 5 vertices, 4 segments, 0 holes, 0 regions; meshed "
                                    "area 4; 1 warning"));
    QVERIFY(run.err.isEmpty());
  }

  void jsonOutput() {
    QTemporaryDir dir;
    const QString path = writeText(dir, "bowtie.poly", kBowTie);
    const CliRun run = runCli({"check", path, "--json"});
    QCOMPARE(run.exitCode, 1);
    const QJsonObject root = QJsonDocument::fromJson(run.out.toUtf8()).object();
    QCOMPARE(root["valid"].toBool(), false);
    QCOMPARE(root["errors"].toInt(), 1);
    QCOMPARE(root["id_base"].toInt(), 1);
    const QJsonObject issue = root["issues"].toArray()[0].toObject();
    QCOMPARE(issue["kind"].toString(), QString("crossing_segments"));
    QCOMPARE(issue["severity"].toString(), QString("error"));
    QCOMPARE(issue["segments"].toArray(), (QJsonArray{1, 3}));
    QCOMPARE(issue["point"].toArray(), (QJsonArray{0.5, 0.5}));

    const QString good = writeText(dir, "square.poly", kSquareWithStray);
    const CliRun ok = runCli({"check", good, "--json"});
    QCOMPARE(ok.exitCode, 0);
    const QJsonObject okRoot = QJsonDocument::fromJson(ok.out.toUtf8()).object();
    QCOMPARE(okRoot["valid"].toBool(), true);
    QCOMPARE(okRoot["warnings"].toInt(), 1);
    QCOMPARE(okRoot["meshed_area"].toDouble(), 4.0);
  }

  void meshFileIsVerified() {
    QTemporaryDir dir;
    Project project;
    TriMesh& mesh = project.mesh.emplace();
    for (Vec2 p : {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1), Vec2(0.5, 0.5)})
      mesh.addPoint(p);
    for (int i = 0; i < 4; ++i) mesh.addTriangle(i, (i + 1) % 4, 4);
    mesh.segments = {{0, 1, 1}, {1, 2, 1}, {2, 3, 1}, {3, 0, 1}};
    const std::string path = dir.filePath("square.ele").toStdString();
    writeFile(path, project);
    const CliRun run = runCli({"check", QString::fromStdString(path)});
    QCOMPARE(run.exitCode, 0);
    QVERIFY2(run.out.contains("mesh of 4 triangles conforms"), qPrintable(run.out + run.err));
  }

  void unreadableAndMissingFiles() {
    QTemporaryDir dir;
    const QString garbage = writeText(dir, "garbage.poly", "4 2 0 0\n1 0 0\nnot a vertex\n");
    const CliRun bad = runCli({"check", garbage});
    QCOMPARE(bad.exitCode, 1);
    QVERIFY2(bad.err.contains(garbage + ":3:"), qPrintable(bad.err));
    const CliRun missing = runCli({"check", dir.filePath("nothing.poly")});
    QCOMPARE(missing.exitCode, 1);
    QVERIFY(!missing.err.isEmpty());
    const CliRun usage = runCli({"check"});
    QCOMPARE(usage.exitCode, 2);
  }
};

QTEST_APPLESS_MAIN(TestCheckCommand)
#include "test_check_command.moc"
