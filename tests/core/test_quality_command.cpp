#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>

#include "support/cli_run.h"
#include "test_io_support.h"

using namespace fm::test;

namespace {

// Three triangles: an equilateral one (rho 1), a right isoceles one (rho 2(sqrt2 - 1) = 0.828),
// and a 30-60-90 one (rho sqrt3 - 1 = 0.732), apart from each other.
QString knownMesh(const QTemporaryDir& dir) {
  const std::string base = dir.filePath("known").toStdString();
  writeText(base + ".node",
            "9 2 0 0\n"
            "1 0 0\n2 1 0\n3 0.5 0.86602540378443865\n"
            "4 10 0\n5 11 0\n6 10 1\n"
            "7 20 0\n8 21.732050807568877 0\n9 20 1\n");
  writeText(base + ".ele", "3 3 0\n1 1 2 3\n2 4 5 6\n3 7 8 9\n");
  return QString::fromStdString(base + ".ele");
}

}  // namespace

class TestQualityCommand : public QObject {
  Q_OBJECT

 private slots:
  void textSummaryAndHistogram() {
    QTemporaryDir dir;
    const QString mesh = knownMesh(dir);
    const CliRun run = runCli({"quality", mesh});
    QCOMPARE(run.exitCode, 0);
    const QStringList lines = run.out.split('\n');
    QCOMPARE(lines[0], mesh + ": 3 triangles, radius-ratio (higher is better)");
    QCOMPARE(lines[1], QString("  min 0.7321   mean 0.8535   max 1"));
    QCOMPARE(lines[3], QString("  below 0.5: 0 (0.0%)"));
    // Ten bins of 0.1; the 30-60-90 and the right isoceles are in [0.7, 0.8) and [0.8, 0.9).
    QCOMPARE(lines[4], QString("  [0, 0.1)   0"));
    QCOMPARE(lines[11], QString("  [0.7, 0.8) 1 ########################################"));
    QCOMPARE(lines[12], QString("  [0.8, 0.9) 1 ########################################"));
    QCOMPARE(lines[13], QString("  [0.9, 1]   1 ########################################"));
  }

  void jsonOutput() {
    QTemporaryDir dir;
    const CliRun run = runCli({"quality", knownMesh(dir), "--metric", "min-angle", "--bins", "3",
                               "--json", "--threshold", "40"});
    QCOMPARE(run.exitCode, 0);
    QJsonParseError error;
    const QJsonObject json = QJsonDocument::fromJson(run.out.toUtf8(), &error).object();
    QCOMPARE(error.error, QJsonParseError::NoError);
    QCOMPARE(json["metric"].toString(), QString("min-angle"));
    QCOMPARE(json["triangles"].toInt(), 3);
    const QJsonObject summary = json["summary"].toObject();
    QVERIFY(std::abs(summary["min"].toDouble() - 30) < 1e-9);
    QVERIFY(std::abs(summary["max"].toDouble() - 60) < 1e-9);
    QVERIFY(std::abs(summary["mean"].toDouble() - 45) < 1e-9);
    QVERIFY(std::abs(summary["p50"].toDouble() - 45) < 1e-9);
    QCOMPARE(summary["worse_than_threshold"].toInt(), 1);  // only the 30-degree one
    const QJsonObject histogram = json["histogram"].toObject();
    QCOMPARE(histogram["lo"].toDouble(), 0.0);
    QCOMPARE(histogram["hi"].toDouble(), 60.0);
    const QJsonArray bins = histogram["bins"].toArray();
    QCOMPARE(bins.size(), 3);
    QCOMPARE(bins[1].toObject()["from"].toDouble(), 20.0);
    QCOMPARE(bins[1].toObject()["count"].toInt(), 1);  // 30
    QCOMPARE(bins[2].toObject()["count"].toInt(), 2);  // 45 and 60
  }

  void sizeRatioNeedsATarget() {
    QTemporaryDir dir;
    const QString mesh = knownMesh(dir);
    const CliRun without = runCli({"quality", mesh, "--metric", "size-ratio"});
    QCOMPARE(without.exitCode, 2);
    QVERIFY(without.err.contains("needs --target"));
    const CliRun with =
        runCli({"quality", mesh, "--metric", "size-ratio", "--target", "1", "--json"});
    QCOMPARE(with.exitCode, 0);
    const QJsonObject summary =
        QJsonDocument::fromJson(with.out.toUtf8()).object()["summary"].toObject();
    QVERIFY(std::abs(summary["min"].toDouble() - 1) < 1e-12);  // the unit equilateral
  }

  void degenerateAspectIsNullInJson() {
    QTemporaryDir dir;
    const std::string base = dir.filePath("flat").toStdString();
    writeText(base + ".node", "6 2\n1 0 0\n2 1 0\n3 1 1\n4 5 0\n5 6 0\n6 7 0\n");
    writeText(base + ".ele", "2\n1 1 2 3\n2 4 5 6\n");  // the second is flat
    const CliRun run =
        runCli({"quality", QString::fromStdString(base + ".ele"), "--metric", "aspect", "--json"});
    QCOMPARE(run.exitCode, 0);
    const QJsonObject json = QJsonDocument::fromJson(run.out.toUtf8()).object();
    QVERIFY(json["summary"].toObject()["max"].isNull());
    QCOMPARE(json["histogram"].toObject()["above_range"].toInt(), 1);
    const CliRun text =
        runCli({"quality", QString::fromStdString(base + ".ele"), "--metric", "aspect"});
    QVERIFY(text.out.contains("max inf"));
  }

  void badInputExitsOne() {
    QTemporaryDir dir;
    const std::string base = dir.filePath("cut").toStdString();
    writeText(base + ".node", "3 2\n1 0 0\n2 1 0\n3 0 1\n");
    writeText(base + ".ele", "2\n1 1 2 3\n");
    const CliRun cut = runCli({"quality", QString::fromStdString(base + ".ele")});
    QCOMPARE(cut.exitCode, 1);
    QVERIFY2(cut.err.contains(QString::fromStdString(base) + ".ele:2: unexpected end of file"),
             qPrintable(cut.err));
    const CliRun domain = runCli({"quality", QString(FRONTMESH_SAMPLES) + "/e_shape.poly"});
    QCOMPARE(domain.exitCode, 1);
    QVERIFY(domain.err.contains("holds no triangles"));
  }

  void usageErrorsExitTwo_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("message");
    QTest::newRow("no file") << QStringList{"quality"} << "needs MESH";
    QTest::newRow("metric") << QStringList{"quality", "m.msh", "--metric", "gamma"}
                            << "--metric must be";
    QTest::newRow("bins zero") << QStringList{"quality", "m.msh", "--bins", "0"}
                               << "--bins must be";
    QTest::newRow("bins text") << QStringList{"quality", "m.msh", "--bins", "ten"}
                               << "expects an integer";
    QTest::newRow("target without size-ratio")
        << QStringList{"quality", "m.msh", "--target", "1"} << "size-ratio only";
  }

  void usageErrorsExitTwo() {
    QFETCH(QStringList, args);
    QFETCH(QString, message);
    const CliRun run = runCli(args);
    QCOMPARE(run.exitCode, 2);
    QVERIFY2(run.err.contains(message), qPrintable(run.err));
  }
};

QTEST_APPLESS_MAIN(TestQualityCommand)
#include "test_quality_command.moc"
