// The editor's command line, run as a user would: frontmesh FILE --mesh --export / --screenshot.
#include <vtkCell.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <QImage>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include "core/io/file_io.h"
#include "core/quality/triangle_quality.h"
#include "support/cli_run.h"

class TestCommandLine : public QObject {
  Q_OBJECT

  QTemporaryDir home_;

  struct Run {
    int exitCode = -1;
    QString out, err;
  };

  // withDisplay false: as from a terminal with no X or Wayland session.
  Run frontmesh(const QStringList& arguments, bool withDisplay = true) {
    QProcess process;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    // Saved options and layouts of whoever runs the tests stay out of it.
    env.insert("XDG_CONFIG_HOME", home_.path());
    if (!withDisplay)
      for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"}) env.remove(name);
    process.setProcessEnvironment(env);
    process.start(QCoreApplication::applicationDirPath() + "/../app/frontmesh", arguments);
    if (!process.waitForFinished(120000)) return {};
    return {process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1,
            QString::fromLocal8Bit(process.readAllStandardOutput()),
            QString::fromLocal8Bit(process.readAllStandardError())};
  }

 private slots:
  void meshAndExportVtu() {
    QTemporaryDir dir;
    const QString out = dir.filePath("square.vtu");
    const Run run =
        frontmesh({FRONTMESH_SAMPLES "/square_circle_hole.poly", "--mesh", "--export", out});
    QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    // VTK's own reader loads what we wrote.
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName(out.toLocal8Bit().constData());
    reader->Update();
    vtkUnstructuredGrid* grid = reader->GetOutput();
    QVERIFY(grid->GetNumberOfCells() > 100);
    QVERIFY(grid->GetNumberOfPoints() > 50);
    vtkDataArray* rho = grid->GetCellData()->GetArray("radius_ratio");
    QVERIFY(rho);
    QCOMPARE(rho->GetNumberOfTuples(), grid->GetNumberOfCells());
    for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c) {
      QCOMPARE(grid->GetCellType(c), VTK_TRIANGLE);
      QVERIFY(rho->GetTuple1(c) > 0.0 && rho->GetTuple1(c) <= 1.0 + 1e-12);
    }
    QVERIFY(grid->GetCellData()->GetArray("min_angle"));
    QVERIFY(grid->GetCellData()->GetArray("tag"));
  }

  // The core's .vtu writer, through frontmesh-cli convert: VTK's reader gets the same points,
  // triangles, tags and radius ratios as the .msh it came from.
  void cliConvertsMshToVtu() {
    QTemporaryDir dir;
    const QString msh = dir.filePath("plate.msh"), vtu = dir.filePath("plate.vtu");
    fm::test::CliRun run = fm::test::runCli({"mesh", FRONTMESH_SAMPLES "/plate_with_holes.poly",
                                             "-o", msh, "--algorithm", "dc", "--leaf-size", "400"});
    QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    run = fm::test::runCli({"convert", msh, vtu});
    QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    const fm::Project project = fm::readFile(msh.toStdString());
    QVERIFY(project.mesh);
    const fm::TriMesh& mesh = *project.mesh;

    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName(vtu.toLocal8Bit().constData());
    reader->Update();
    QCOMPARE(reader->GetErrorCode(), 0ul);
    vtkUnstructuredGrid* grid = reader->GetOutput();
    QCOMPARE(grid->GetNumberOfPoints(), vtkIdType(mesh.numPoints()));
    QCOMPARE(grid->GetNumberOfCells(), vtkIdType(mesh.numTriangles()));
    vtkDataArray* rho = grid->GetCellData()->GetArray("radius_ratio");
    vtkDataArray* tag = grid->GetCellData()->GetArray("tag");
    QVERIFY(rho && tag);
    for (int t = 0; t < mesh.numTriangles(); ++t) {
      const fm::Triangle& tri = mesh.triangle(t);
      vtkCell* cell = grid->GetCell(t);
      QCOMPARE(cell->GetCellType(), VTK_TRIANGLE);
      for (int c = 0; c < 3; ++c) QCOMPARE(cell->GetPointId(c), vtkIdType(tri[size_t(c)]));
      QCOMPARE(rho->GetTuple1(t),
               fm::radiusRatio(mesh.point(tri[0]), mesh.point(tri[1]), mesh.point(tri[2])));
      QCOMPARE(int(tag->GetTuple1(t)), mesh.tags[size_t(t)]);
    }
    double p[3];
    grid->GetPoint(7, p);
    QCOMPARE(p[0], mesh.point(7).x());
    QCOMPARE(p[1], mesh.point(7).y());
  }

  void screenshotHasTheAskedSize() {
    QTemporaryDir dir;
    const QString png = dir.filePath("shot.png");
    const Run run = frontmesh(
        {FRONTMESH_SAMPLES "/e_shape.poly", "--mesh", "--screenshot", png, "--size", "1000x640"});
    QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    const QImage image(png);
    QVERIFY(!image.isNull());
    QCOMPARE(image.size(), QSize(1000, 640));
  }

  // The compare view alone is the image, at the asked size.
  void compareScreenshot() {
    QTemporaryDir dir;
    const QString png = dir.filePath("compare.png");
    const Run run = frontmesh({FRONTMESH_SAMPLES "/e_shape.poly", "--compare", "af,ruppert@25",
                               "--screenshot", png, "--size", "900x560"});
    QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    QCOMPARE(QImage(png).size(), QSize(900, 560));
  }

  // A side that cannot mesh: its error on stderr, exit 1, and the image still written.
  void compareFailureExitsWithTheError() {
    QTemporaryDir dir;
    const QString png = dir.filePath("compare.png");
    const Run run =
        frontmesh({FRONTMESH_TEST_DATA "/bowtie.poly", "--compare", "af,cdt", "--screenshot", png});
    QCOMPARE(run.exitCode, 1);
    QVERIFY2(run.err.contains("--compare: Advancing front: Cannot mesh") &&
                 run.err.contains("--compare: Constrained Delaunay: Cannot mesh") &&
                 run.err.contains("segments 1 and 3 cross at (0.5, 0.5)"),
             qPrintable(run.err));
    QVERIFY(!QImage(png).isNull());
  }

  void helpAndVersionNeedNoDisplay() {
    const Run help = frontmesh({"--help"}, false);
    QVERIFY2(help.exitCode == 0, qPrintable(help.err));
    QVERIFY(help.out.contains("--screenshot"));
    const Run version = frontmesh({"--version"}, false);
    QCOMPARE(version.exitCode, 0);
    QVERIFY(version.out.contains("FrontMesh"));
  }

  void noDisplayIsAnErrorNotACrash() {
    const Run run = frontmesh({FRONTMESH_SAMPLES "/e_shape.poly"}, false);
    QCOMPARE(run.exitCode, 1);
    QVERIFY2(run.err.contains("no display") && run.err.contains("xvfb-run"), qPrintable(run.err));
  }

  void anInvalidDomainSaysWhatAndWhere() {
    QTemporaryDir dir;
    const Run run = frontmesh(
        {FRONTMESH_TEST_DATA "/bowtie.poly", "--mesh", "--export", dir.filePath("out.msh")});
    QCOMPARE(run.exitCode, 1);
    QVERIFY2(run.err.contains("a problem to fix") &&
                 run.err.contains("segments 1 and 3 cross at (0.5, 0.5)"),
             qPrintable(run.err));
    QVERIFY(!QFileInfo::exists(dir.filePath("out.msh")));
  }

  // --projection opens a GeoJSON outline in UTM without asking: the core's coordinates.
  void geoJsonProjectionFromTheCommandLine() {
    QTemporaryDir dir;
    const QString file = FRONTMESH_TEST_DATA "/real/italy_110m.geojson";
    const QString out = dir.filePath("italy.poly");
    const Run run = frontmesh({file, "--projection", "utm:33N", "--export", out});
    QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    fm::ReadOptions utm33;
    utm33.geojson.projection = fm::GeoProjection::Utm;
    utm33.geojson.utmZone = fm::UtmZone{33, false};
    const fm::Domain expected = fm::readFile(file.toStdString(), utm33).domain;
    const fm::Domain written = fm::readFile(out.toStdString()).domain;
    QCOMPARE(written.vertices.size(), expected.vertices.size());
    for (size_t v = 0; v < expected.vertices.size(); ++v)
      QCOMPARE(written.vertices[v].position, expected.vertices[v].position);
  }

  void failuresExitWithAMessage_data() {
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<int>("exitCode");
    QTest::addColumn<QString>("message");
    QTest::newRow("missing file") << QStringList{"/nonexistent/x.poly", "--screenshot",
                                                 "/tmp/x.png"}
                                  << 1 << "no such file";
    QTest::newRow("no mesh to export")
        << QStringList{FRONTMESH_SAMPLES "/e_shape.poly", "--export", "/tmp/fm_nothing.vtu"} << 1
        << "mesh the domain first";
    QTest::newRow("bad size") << QStringList{"--size", "big", "--screenshot", "/tmp/x.png"} << 2
                              << "--size takes WxH";
    QTest::newRow("mesh without file")
        << QStringList{"--mesh", "--screenshot", "/tmp/x.png"} << 2 << "--mesh needs a FILE";
    QTest::newRow("two files") << QStringList{"a.poly", "b.poly"} << 2 << "only one FILE";
    QTest::newRow("compare: unknown mesher")
        << QStringList{FRONTMESH_SAMPLES "/e_shape.poly", "--compare", "af,delaunay",
                       "--screenshot", "/tmp/x.png"}
        << 2 << "'delaunay' is not a mesher to compare; the choices are af, af-min-angle";
    QTest::newRow("compare: one mesher")
        << QStringList{FRONTMESH_SAMPLES "/e_shape.poly", "--compare", "af"} << 2
        << "--compare takes two meshers";
    QTest::newRow("compare: angle where none is taken")
        << QStringList{FRONTMESH_SAMPLES "/e_shape.poly", "--compare", "af@20,ruppert"} << 2
        << "only ruppert and af-min-angle take @DEGREES";
    QTest::newRow("compare: angle out of range")
        << QStringList{FRONTMESH_SAMPLES "/e_shape.poly", "--compare", "af,ruppert@40"} << 2
        << "the minimum angle must be a number of degrees";
    QTest::newRow("bad projection")
        << QStringList{FRONTMESH_TEST_DATA "/real/italy_110m.geojson", "--projection", "utm:61N",
                       "--export", "/tmp/fm_x.poly"}
        << 2 << "--projection: utm:ZONE needs a zone 1 to 60";
    QTest::newRow("compare with mesh")
        << QStringList{FRONTMESH_SAMPLES "/e_shape.poly", "--compare", "af,cdt", "--mesh"} << 2
        << "--compare and --mesh cannot be combined";
  }
  void failuresExitWithAMessage() {
    QFETCH(QStringList, arguments);
    QFETCH(int, exitCode);
    QFETCH(QString, message);
    const Run run = frontmesh(arguments);
    QCOMPARE(run.exitCode, exitCode);
    QVERIFY2(run.err.contains(message), qPrintable(run.err));
  }
};

QTEST_GUILESS_MAIN(TestCommandLine)
#include "test_command_line.moc"
