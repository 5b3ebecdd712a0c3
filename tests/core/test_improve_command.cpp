#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <QTextStream>
#include <algorithm>

#include "core/improve/improve_report.h"
#include "core/io/file_io.h"
#include "core/quality/triangle_quality.h"
#include "support/cli_run.h"
#include "support/test_meshes.h"

using namespace fm;
using namespace fm::test;

namespace {

std::vector<Vec2> boundaryPoints(const TriMesh& mesh) {
  TriMesh copy = mesh;
  copy.buildAdjacency();
  const std::vector<bool> interior = test::interiorVertices(copy);
  std::vector<Vec2> out;
  for (int v = 0; v < copy.numPoints(); ++v)
    if (!interior[static_cast<size_t>(v)]) out.push_back(copy.point(v));
  std::sort(out.begin(), out.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  return out;
}

}  // namespace

class TestImproveCommand : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir dir_;
  QString input_;
  TriMesh original_;

  QString path(const QString& name) const { return dir_.filePath(name); }

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    original_ = test::squareWithHole(20);
    test::jitterInterior(original_, 0.45, 42);
    Project project;
    project.mesh = original_;
    input_ = path("jittered.ele");
    writeFile(input_.toStdString(), project);
  }

  void improvesAndReportsStats() {
    const QString out = path("improved.ele");
    const CliRun run = runCli({"improve", input_, "-o", out, "--cleanup", "--flips", "delaunay",
                               "--smooth", "smart", "--iterations", "5", "--stats"});
    QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    const QJsonObject stats = QJsonDocument::fromJson(run.out.toUtf8()).object();
    QVERIFY(!stats.isEmpty());
    const QJsonObject before = stats["before"].toObject(), after = stats["after"].toObject();
    QCOMPARE(before["triangles"].toInt(), original_.numTriangles());
    QVERIFY(after["min_radius_ratio"].toDouble() >= before["min_radius_ratio"].toDouble());
    QVERIFY(after["mean_radius_ratio"].toDouble() > before["mean_radius_ratio"].toDouble());
    QVERIFY(after["below_threshold"].toInt() < before["below_threshold"].toInt());
    QCOMPARE(after["inverted"].toInt(), 0);
    QVERIFY(stats["flips"].toInt() > 0);
    QVERIFY(stats["moves"].toInt() > 0);
    QCOMPARE(stats["sweeps"].toInt() % 5, 0);  // 5 per round of smoothing and flips
    QVERIFY(stats["seconds"].toObject().contains("improve"));

    const Project read = readFile(out.toStdString());
    QVERIFY(read.mesh.has_value());
    QCOMPARE(read.mesh->numTriangles(), stats["triangles"].toInt());
    QCOMPARE(read.mesh->numPoints(), stats["vertices"].toInt());
    TriMesh mesh = *read.mesh;
    mesh.buildAdjacency();
    const TopologyReport topology = verifyTopology(mesh, test::domainOf(original_));
    QVERIFY2(topology.ok(), topology.summary().c_str());
    QVERIFY2(test::meshProblem(mesh).empty(), test::meshProblem(mesh).c_str());
    QVERIFY(boundaryPoints(mesh) == boundaryPoints(original_));
  }

  void reportsEachStageAndTheThreshold() {
    const CliRun run =
        runCli({"improve", input_, "-o", path("staged.ele"), "--flips", "delaunay", "--smooth",
                "optimize", "--iterations", "2", "--threshold", "0.8", "--stats"});
    QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    const QJsonObject stats = QJsonDocument::fromJson(run.out.toUtf8()).object();
    // Rounds of smoothing then flips, each stage from where the previous one left the mesh,
    // and the run ends at least as good as the first smoothing, in the worst and the mean.
    const QJsonArray stages = stats["stages"].toArray();
    QVERIFY(stages.size() >= 2 && stages.size() % 2 == 0);
    QCOMPARE(stages[0].toObject()["before"].toObject(), stats["before"].toObject());
    int moves = 0, flips = 0;
    for (int i = 0; i < stages.size(); ++i) {
      const QJsonObject stage = stages[i].toObject();
      QCOMPARE(stage["name"].toString(),
               QString(i % 2 == 0 ? "optimize smoothing" : "delaunay flips"));
      if (i > 0) QCOMPARE(stage["before"].toObject(), stages[i - 1].toObject()["after"].toObject());
      if (i % 2 == 0) {
        QCOMPARE(stage["sweeps"].toInt(), 2);
        QCOMPARE(stage["flips"].toInt(), 0);
      } else {
        QCOMPARE(stage["moves"].toInt(), 0);
      }
      moves += stage["moves"].toInt();
      flips += stage["flips"].toInt();
    }
    QCOMPARE(stats["moves"].toInt(), moves);
    QCOMPARE(stats["flips"].toInt(), flips);
    const QJsonObject first = stages[0].toObject()["after"].toObject();
    const QJsonObject after = stats["after"].toObject();
    for (const char* key : {"min_radius_ratio", "mean_radius_ratio"})
      QVERIFY(after[key].toDouble() >= first[key].toDouble());

    // The count below the threshold is the input's own, counted here.
    const QJsonObject before = stats["before"].toObject();
    QCOMPARE(before["threshold"].toDouble(), 0.8);
    int below = 0;
    for (int t = 0; t < original_.numTriangles(); ++t) {
      const Triangle& tri = original_.triangle(t);
      below += radiusRatio(original_.point(tri[0]), original_.point(tri[1]),
                           original_.point(tri[2])) < 0.8;
    }
    QCOMPARE(before["below_threshold"].toInt(), below);
  }

  // Flips and smoothing together alternate until a round gains nothing, so the pair ends at
  // least as good as the better of the two alone (in the worst and the mean radius ratio): on
  // the jittered mesh, flips first and one smoothing after used to end far below the smoothing
  // alone.
  void flipsAndSmoothingEndAtLeastAsGoodAsEitherAlone_data() {
    QTest::addColumn<QString>("flips");
    QTest::addColumn<QString>("smooth");
    QTest::newRow("delaunay + optimize") << "delaunay"
                                         << "optimize";
    QTest::newRow("delaunay + smart") << "delaunay"
                                      << "smart";
    QTest::newRow("maxmin + optimize") << "maxmin"
                                       << "optimize";
  }

  void flipsAndSmoothingEndAtLeastAsGoodAsEitherAlone() {
    QFETCH(QString, flips);
    QFETCH(QString, smooth);
    auto quality = [&](const QStringList& options) {
      const CliRun run =
          runCli(QStringList{"improve", input_, "-o", path("alone.ele"), "--stats"} + options);
      if (run.exitCode != 0) qWarning("%s", qPrintable(run.err));
      return QJsonDocument::fromJson(run.out.toUtf8()).object()["after"].toObject();
    };
    const QJsonObject flipped = quality({"--flips", flips});
    const QJsonObject smoothed = quality({"--smooth", smooth});
    const QJsonObject both = quality({"--flips", flips, "--smooth", smooth});
    QVERIFY(!both.isEmpty());
    for (const char* key : {"min_radius_ratio", "mean_radius_ratio"}) {
      const double alone = std::max(flipped[key].toDouble(), smoothed[key].toDouble());
      QVERIFY2(
          both[key].toDouble() >= alone - 1e-12,
          qPrintable(
              QString("%1: %2 together, %3 alone").arg(key).arg(both[key].toDouble()).arg(alone)));
    }
    QCOMPARE(both["inverted"].toInt(), 0);
  }

  void printsATableWithoutStats() {
    const CliRun run = runCli({"improve", input_, "-o", path("table.ele"), "--smooth", "smart"});
    QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    const QStringList lines = run.out.split('\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 5);
    QVERIFY(lines[0].contains(QString::number(original_.numTriangles()) + " triangles"));
    QVERIFY(lines[1].contains("min rho") && lines[1].contains("rho<0.5"));
    QVERIFY(lines[2].trimmed().startsWith("before"));
    QVERIFY(lines[3].trimmed().startsWith("after smart smoothing"));
    QVERIFY(lines[4].contains("moves"));
    const QStringList before = lines[2].split(' ', Qt::SkipEmptyParts);
    const QualitySnapshot q = measureQuality(original_);
    QCOMPARE(before[1].toDouble(), std::round(q.minRadiusRatio * 1e4) / 1e4);
    QCOMPARE(before[5].toInt(), q.belowThreshold);
  }

  void keepsTheBoundaryOfATrianglesOnlyGmshFile() {
    // No line elements: the boundary is the edges with one triangle, and it stays where it is.
    const QString msh = path("triangles_only.msh");
    QFile file(msh);
    QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Text));
    QTextStream out(&file);
    out.setRealNumberPrecision(17);
    out << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n" << original_.numPoints() << "\n";
    for (int v = 0; v < original_.numPoints(); ++v)
      out << v + 1 << " " << original_.point(v).x() << " " << original_.point(v).y() << " 0\n";
    out << "$EndNodes\n$Elements\n" << original_.numTriangles() << "\n";
    for (int t = 0; t < original_.numTriangles(); ++t) {
      const Triangle& tri = original_.triangle(t);
      out << t + 1 << " 2 2 0 1 " << tri[0] + 1 << " " << tri[1] + 1 << " " << tri[2] + 1 << "\n";
    }
    out << "$EndElements\n";
    file.close();

    const QString improved = path("from_msh.ele");
    const CliRun run = runCli({"improve", msh, "-o", improved, "--smooth", "smart", "--flips",
                               "delaunay", "--iterations", "5", "--stats"});
    QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    const QJsonObject stats = QJsonDocument::fromJson(run.out.toUtf8()).object();
    QVERIFY(stats["after"].toObject()["mean_radius_ratio"].toDouble() >
            stats["before"].toObject()["mean_radius_ratio"].toDouble() + 0.05);
    TriMesh mesh = *readFile(improved.toStdString()).mesh;
    mesh.buildAdjacency();
    QVERIFY(boundaryPoints(mesh) == boundaryPoints(original_));
    const TopologyReport topology = verifyTopology(mesh, test::domainOf(original_));
    QVERIFY2(topology.ok(), topology.summary().c_str());
  }

  void keepsTheLineElementsOfAGmshFileFixed() {
    // An interior line element (a row of the grid) is a constraint: its vertices must not move
    // and its edges must not flip, though they are interior edges with two triangles.
    TriMesh mesh = test::structuredRectangle(12, 12);
    test::jitterInterior(mesh, 0.4, 21);
    const int row = 6 * 13;  // vertex ids of the middle row: row .. row + 12
    const QString msh = path("with_lines.msh");
    QFile file(msh);
    QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Text));
    QTextStream out(&file);
    out.setRealNumberPrecision(17);
    out << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n" << mesh.numPoints() << "\n";
    for (int v = 0; v < mesh.numPoints(); ++v)
      out << v + 1 << " " << mesh.point(v).x() << " " << mesh.point(v).y() << " 0\n";
    out << "$EndNodes\n$Elements\n" << 12 + mesh.numTriangles() << "\n";
    for (int i = 0; i < 12; ++i)
      out << i + 1 << " 1 2 5 5 " << row + i + 1 << " " << row + i + 2 << "\n";
    for (int t = 0; t < mesh.numTriangles(); ++t) {
      const Triangle& tri = mesh.triangle(t);
      out << 13 + t << " 2 2 0 1 " << tri[0] + 1 << " " << tri[1] + 1 << " " << tri[2] + 1 << "\n";
    }
    out << "$EndElements\n";
    file.close();

    const QString improved = path("with_lines_out.msh");
    const CliRun run = runCli({"improve", msh, "-o", improved, "--flips", "delaunay", "--smooth",
                               "smart", "--iterations", "5", "--stats"});
    QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    const QJsonObject stats = QJsonDocument::fromJson(run.out.toUtf8()).object();
    QVERIFY(stats["moves"].toInt() > 0);
    TriMesh result = *readFile(improved.toStdString()).mesh;
    QCOMPARE(result.numPoints(), mesh.numPoints());
    for (int v = row; v <= row + 12; ++v) QCOMPARE(result.point(v), mesh.point(v));
    result.buildAdjacency();
    // Every row edge is still an edge of the mesh.
    for (int i = 0; i < 12; ++i) {
      bool found = false;
      for (const Triangle& t : result.triangles)
        for (int k = 0; k < 3; ++k)
          found |= (t[k] == row + i && t[(k + 1) % 3] == row + i + 1) ||
                   (t[k] == row + i + 1 && t[(k + 1) % 3] == row + i);
      QVERIFY2(found, qPrintable(QString("row edge %1 is gone").arg(i)));
    }
    mesh.buildAdjacency();
    const std::vector<bool> interior = test::interiorVertices(mesh);
    for (int v = 0; v < mesh.numPoints(); ++v)
      if (!interior[static_cast<size_t>(v)]) QCOMPARE(result.point(v), mesh.point(v));
    TriMesh expected = mesh;
    test::constrainMiddleRow(expected, 12, 12);
    const TopologyReport topology = verifyTopology(result, test::domainOf(expected));
    QVERIFY2(topology.ok(), topology.summary().c_str());
  }

  void everyMethodRuns_data() {
    QTest::addColumn<QStringList>("options");
    for (const char* m : {"laplace", "smart", "weighted", "optimize", "spring"})
      QTest::newRow(m) << QStringList{"--smooth", m};
    for (const char* f : {"delaunay", "maxmin", "minmax"})
      QTest::newRow(f) << QStringList{"--flips", f};
    QTest::newRow("cleanup") << QStringList{"--cleanup"};
    QTest::newRow("slide") << QStringList{"--smooth", "smart", "--boundary", "slide"};
  }
  void everyMethodRuns() {
    QFETCH(QStringList, options);
    const QString out = path("method.ele");
    const CliRun run = runCli(QStringList{"improve", input_, "-o", out, "--stats"} + options);
    QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    const QJsonObject stats = QJsonDocument::fromJson(run.out.toUtf8()).object();
    QVERIFY(stats["after"].toObject()["mean_radius_ratio"].toDouble() >
            stats["before"].toObject()["mean_radius_ratio"].toDouble());
    QCOMPARE(stats["after"].toObject()["inverted"].toInt(), 0);
  }

  void withoutOperationsRunsTheLightCleanup() {
    const CliRun run = runCli({"improve", input_, "-o", path("light.ele"), "--stats"});
    QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    const QJsonObject stats = QJsonDocument::fromJson(run.out.toUtf8()).object();
    QCOMPARE(stats["sweeps"].toInt(), 3);
    QVERIFY(stats["flips"].toInt() > 0);
    QCOMPARE(stats["collapses"].toInt(), 0);
  }

  void badInputIsExitOneWithTheFile() {
    const CliRun missing = runCli({"improve", path("nowhere.ele"), "-o", path("x.ele")});
    QCOMPARE(missing.exitCode, 1);
    QVERIFY(missing.err.contains("nowhere"));

    QFile garbage(path("garbage.ele"));
    QVERIFY(garbage.open(QIODevice::WriteOnly));
    garbage.write("3 3 0\n1 1 2\n");
    garbage.close();
    QFile node(path("garbage.node"));
    QVERIFY(node.open(QIODevice::WriteOnly));
    node.write("3 2 0 0\n1 0 0\n2 1 0\n");
    node.close();
    const CliRun broken = runCli({"improve", path("garbage.ele"), "-o", path("x.ele")});
    QCOMPARE(broken.exitCode, 1);
    QVERIFY(broken.err.contains("garbage"));

    QFile poly(path("domain.poly"));
    QVERIFY(poly.open(QIODevice::WriteOnly));
    poly.write("3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n3 0\n1 1 2\n2 2 3\n3 3 1\n0\n");
    poly.close();
    const CliRun domain = runCli({"improve", path("domain.poly"), "-o", path("x.ele")});
    QCOMPARE(domain.exitCode, 1);
    QVERIFY(domain.err.contains("no triangles"));
  }

  void usageErrorsAreExitTwo_data() {
    QTest::addColumn<QStringList>("args");
    QTest::newRow("no output") << QStringList{"improve", "in.ele"};
    QTest::newRow("bad method") << QStringList{"improve", "in.ele", "-o", "o.ele", "--smooth", "x"};
    QTest::newRow("bad flips") << QStringList{"improve", "in.ele",  "-o",
                                              "o.ele",   "--flips", "valence"};
    QTest::newRow("bad iterations")
        << QStringList{"improve", "in.ele", "-o", "o.ele", "--iterations", "-2"};
    QTest::newRow("bad threshold")
        << QStringList{"improve", "in.ele", "-o", "o.ele", "--threshold", "1.5"};
    QTest::newRow("bad boundary") << QStringList{"improve", "in.ele",     "-o",
                                                 "o.ele",   "--boundary", "free"};
  }
  void usageErrorsAreExitTwo() {
    QFETCH(QStringList, args);
    const CliRun run = runCli(args);
    QCOMPARE(run.exitCode, 2);
    QVERIFY(!run.err.isEmpty());
  }
};

QTEST_APPLESS_MAIN(TestImproveCommand)
#include "test_improve_command.moc"
