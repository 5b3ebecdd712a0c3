// The GeoJSON reader: polygons and multipolygons with holes, projected about the centroid, loops
// named from the properties; the real outlines read as their .poly, mesh and conform.
#include <QTest>
#include <filesystem>
#include <fstream>

#include "core/domain/repair.h"
#include "core/domain/validate.h"
#include "core/io/file_io.h"
#include "core/io/geojson_format.h"
#include "core/mesh/verify_topology.h"
#include "core/pipeline/mesh_pipeline.h"
#include "support/cli_run.h"

using namespace fm;

namespace {

QString writeText(const QString& name, const std::string& text) {
  const QString path = QDir::tempPath() + "/" + name;
  std::ofstream(path.toStdString()) << text;
  return path;
}

// A 2 x 2 degree square about (10, 50) with a 1 x 1 degree hole, and a triangle island.
const char* kCollection = R"({"type": "FeatureCollection", "features": [
  {"type": "Feature", "properties": {"name": "Square"}, "geometry": {"type": "Polygon",
   "coordinates": [[[9, 49], [11, 49], [11, 51], [9, 51], [9, 49]],
                   [[9.5, 49.5], [9.5, 50.5], [10.5, 50.5], [10.5, 49.5], [9.5, 49.5]]]}},
  {"type": "Feature", "properties": {"NAME": "Islands"}, "geometry": {"type": "MultiPolygon",
   "coordinates": [[[[12, 49], [13, 49], [12.5, 50], [12, 49]]]]}},
  {"type": "Feature", "properties": {}, "geometry": {"type": "LineString",
   "coordinates": [[0, 0], [1, 1]]}}]})";

QStringList realGeoJson() {
  QStringList files;
  for (const auto& entry : std::filesystem::directory_iterator(FRONTMESH_TEST_DATA "/real"))
    if (entry.path().extension() == ".geojson")
      files << QString::fromStdString(entry.path().string());
  files.sort();
  return files;
}

}  // namespace

class TestIoGeoJson : public QObject {
  Q_OBJECT

 private slots:
  void readsPolygonsWithHolesAndNames() {
    const GeoJsonContents read =
        readGeoJson(writeText("fm_geo.geojson", kCollection).toStdString());
    const Domain& d = read.domain;
    QCOMPARE(d.vertices.size(), size_t(4 + 4 + 3));
    QCOMPARE(d.segments.size(), size_t(11));
    QCOMPARE(d.holes.size(), size_t(1));
    QCOMPARE(read.loops.size(), size_t(3));
    QCOMPARE(read.loops[0].name, std::string("Square"));
    QCOMPARE(read.loops[1].name, std::string("Square (hole)"));
    QVERIFY(read.loops[1].hole);
    QCOMPARE(read.loops[2].name, std::string("Islands"));
    QCOMPARE(read.loops[2].feature, 1);
    QCOMPARE(read.loops[2].firstVertex, 8);
    QCOMPARE(d.vertices[0].marker, 1);
    QCOMPARE(d.vertices[4].marker, 2);
    // The centroid of the 11 vertices is the origin; x is scaled by cos(lat0).
    QCOMPARE(read.originLat, 548.0 / 11);
    QCOMPARE(read.originLon, 117.5 / 11);
    const double km = 6371.0 * M_PI / 180.0;
    QVERIFY(std::abs((d.point(1) - d.point(0)).x() -
                     2 * km * std::cos(read.originLat * M_PI / 180)) < 1e-9);
    QVERIFY(std::abs((d.point(2) - d.point(1)).y() - 2 * km) < 1e-9);
    // The hole point lies inside the hole.
    const Vec2 hole = d.holes[0];
    QVERIFY(hole.x() > d.point(4).x() && hole.x() < d.point(7).x());
    QVERIFY(hole.y() > d.point(4).y() && hole.y() < d.point(5).y());
    QVERIFY(!hasErrors(validate(d)));
  }

  void malformedFilesNameWhere_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("expected");
    QTest::newRow("not json") << "{\"type\": "
                              << "invalid JSON";
    QTest::newRow("no polygon") << R"({"type": "Point", "coordinates": [1, 2]})"
                                << "there is no Polygon or MultiPolygon";
    QTest::newRow("latitude")
        << R"({"type": "Polygon", "coordinates": [[[0, 0], [1, 0], [1, 100], [0, 0]]]})"
        << "/coordinates/0/2";
    QTest::newRow("position") << R"({"type": "Polygon", "coordinates": [[[0, 0], [1], [1, 1]]]})"
                              << "/coordinates/0/1";
    QTest::newRow("no features") << R"({"type": "FeatureCollection"})"
                                 << "/features";
  }
  void malformedFilesNameWhere() {
    QFETCH(QString, text);
    QFETCH(QString, expected);
    const QString path = writeText("fm_geo_bad.geojson", text.toStdString());
    try {
      readFile(path.toStdString());
      QFAIL("no error");
    } catch (const FormatError& e) {
      QVERIFY2(QString(e.what()).contains(expected), e.what());
    }
  }

  // With the script's rule (rings of 4 vertices or more), each real outline reads as the .poly
  // geojson_to_poly.py made of it, to the 1e-6 km the .poly rounds to.
  void realOutlinesReadAsTheirPoly() {
    const QStringList files = realGeoJson();
    QVERIFY(files.size() >= 12);
    for (const QString& file : files) {
      GeoJsonOptions options;
      options.minRingVertices = 4;
      const Domain read = readGeoJson(file.toStdString(), options).domain;
      QString poly = file;
      poly.replace(".geojson", ".poly");
      if (!QFile::exists(poly)) continue;  // kept as GeoJSON only
      const Domain expected = readFile(poly.toStdString()).domain;
      QVERIFY2(read.vertices.size() == expected.vertices.size(), qPrintable(file));
      for (size_t v = 0; v < read.vertices.size(); ++v) {
        QVERIFY((read.point(static_cast<int>(v)) - expected.point(static_cast<int>(v))).norm() <
                2e-6);
        QCOMPARE(read.vertices[v].marker, expected.vertices[v].marker);
      }
      QCOMPARE(read.segments.size(), expected.segments.size());
      for (size_t s = 0; s < read.segments.size(); ++s) {
        QCOMPARE(read.segments[s].a, expected.segments[s].a);
        QCOMPARE(read.segments[s].b, expected.segments[s].b);
      }
      QCOMPARE(read.holes.size(), expected.holes.size());
    }
  }

  // GeoJSON -> .poly -> mesh -> verifyTopology, for every real outline; one that is refused as
  // it comes is repaired first, in one call, as a user would.
  void realOutlinesRoundTripAndMesh() {
    int repaired = 0;
    for (const QString& file : realGeoJson()) {
      Project read = readFile(file.toStdString());
      if (hasErrors(validate(read.domain))) {
        const RepairResult fixed = repairDomain(read.domain);
        QVERIFY2(!hasErrors(fixed.remaining), qPrintable(file));
        read.domain = fixed.domain;
        ++repaired;
      }
      const std::string poly = (QDir::tempPath() + "/fm_geo_roundtrip.poly").toStdString();
      writeFile(poly, read);
      const Domain back = readFile(poly).domain;
      QCOMPARE(back.vertices.size(), read.domain.vertices.size());
      const MeshResult result = meshDomain(back, MeshOptions{});
      QVERIFY2(result.ok(), qPrintable(file));
      const TopologyReport report = verifyTopology(result.mesh, back);
      QVERIFY2(report.ok(), qPrintable(file + ": " + QString::fromStdString(report.summary())));
    }
    QCOMPARE(repaired, 1);  // greece_10m
  }

  // UTM easting and northing against PROJ 9.1 (cs2cs EPSG:4326 to EPSG:32633, zone 33N), to a
  // millimetre: on the central meridian, on the equator 3 degrees off it, at 60 N 3 degrees off,
  // at Rome, and south of the equator (negative northings in a north zone).
  void utmMatchesProj() {
    const char* ring = R"({"type": "Polygon", "coordinates": [[[15, 45], [18, 0], [13, -10],
                          [12, 60], [12.5, 41.9], [15, 45]]]})";
    GeoJsonOptions options;
    options.projection = GeoProjection::Utm;
    options.utmZone = parseUtmZone("33N");
    const GeoJsonContents read =
        readGeoJson(writeText("fm_geo_utm.geojson", ring).toStdString(), options);
    QCOMPARE(read.projection, std::string("UTM zone 33N"));
    const Vec2 expected[] = {{500000.0000, 4982950.4002},
                             {833978.5569, 0.0000},
                             {280766.8612, -1106077.1297},
                             {332705.1789, 6655205.4836},
                             {292624.8753, 4641695.8779}};
    QCOMPARE(read.domain.vertices.size(), std::size(expected));
    for (size_t i = 0; i < std::size(expected); ++i) {
      const Vec2 km = read.domain.point(static_cast<int>(i));
      QVERIFY2((1000.0 * km - expected[i]).norm() < 1e-3,
               qPrintable(QString("vertex %1: %2 %3")
                              .arg(i)
                              .arg(1000 * km.x(), 0, 'f', 4)
                              .arg(1000 * km.y(), 0, 'f', 4)));
    }
    // South zones add the false northing (cs2cs to EPSG:32733).
    options.utmZone = parseUtmZone("33S");
    const Vec2 south =
        readGeoJson(writeText("fm_geo_utm.geojson", ring).toStdString(), options).domain.point(2);
    QVERIFY((1000.0 * south - Vec2(280766.8612, 8893922.8703)).norm() < 1e-3);

    // Without a zone, the centroid's; Chile's lies in 19S.
    options.utmZone.reset();
    const GeoJsonContents chile =
        readGeoJson(FRONTMESH_TEST_DATA "/real/chile_110m.geojson", options);
    QCOMPARE(chile.projection, std::string("UTM zone 19S"));
    QVERIFY(!hasErrors(validate(chile.domain)));
  }

  void utmRefusesWhatItCannotProject() {
    QVERIFY(!parseUtmZone("61N"));
    QVERIFY(!parseUtmZone("0"));
    QVERIFY(!parseUtmZone("33X"));
    QVERIFY(!parseUtmZone(""));
    QCOMPARE(parseUtmZone("7s")->number, 7);
    QVERIFY(parseUtmZone("7s")->south);
    // 100 degrees east of zone 33's meridian.
    const char* far = R"({"type": "Polygon", "coordinates": [[[15, 0], [16, 0], [115, 1],
                         [15, 0]]]})";
    GeoJsonOptions options;
    options.projection = GeoProjection::Utm;
    options.utmZone = parseUtmZone("33N");
    try {
      readGeoJson(writeText("fm_geo_far.geojson", far).toStdString(), options);
      QFAIL("a vertex 100 degrees from the central meridian was projected");
    } catch (const FormatError& e) {
      QVERIFY2(std::string(e.what()).find("too far") != std::string::npos, e.what());
    }
    test::CliRun r =
        test::runCli({"convert", writeText("fm_geo_cli.geojson", kCollection),
                      QDir::tempPath() + "/fm_geo_utm.poly", "--projection", "mercator"});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("--projection"), qPrintable(r.err));
    r = test::runCli({"convert", writeText("fm_geo_cli.geojson", kCollection),
                      QDir::tempPath() + "/fm_geo_utm.poly", "--projection", "utm:32N"});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    // Zone 32's meridian is 9 E: the square's west side (9 E) lies near easting 500 km.
    const Domain utm = readFile((QDir::tempPath() + "/fm_geo_utm.poly").toStdString()).domain;
    QVERIFY(std::abs(utm.point(0).x() - 500.0) < 1e-9);
  }

  void projectionNames() {
    GeoJsonOptions o;
    std::string error;
    QVERIFY(parseGeoProjection("utm:19S", o, &error));
    QCOMPARE(o.projection, GeoProjection::Utm);
    QVERIFY(o.utmZone && o.utmZone->number == 19 && o.utmZone->south);
    QVERIFY(parseGeoProjection("utm", o, &error));
    QCOMPARE(o.projection, GeoProjection::Utm);
    QVERIFY(!o.utmZone);
    QVERIFY(parseGeoProjection("equirect", o, &error));
    QCOMPARE(o.projection, GeoProjection::Equirectangular);
    QVERIFY(!parseGeoProjection("utm:0N", o, &error));
    QCOMPARE(error, std::string("utm:ZONE needs a zone 1 to 60 with N or S, as utm:33N, not "
                                "'utm:0N'"));
    QVERIFY(!parseGeoProjection("mercator", o, &error));
    QCOMPARE(error,
             std::string("the projection must be equirect, utm or utm:ZONE, not 'mercator'"));
    QCOMPARE(o.projection, GeoProjection::Equirectangular);  // unchanged by a refusal
  }

  void commandLineConvertsAndMeshes() {
    const QString in = writeText("fm_geo_cli.geojson", kCollection);
    const QString poly = QDir::tempPath() + "/fm_geo_cli.poly";
    test::CliRun r = test::runCli({"convert", in, poly});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    QCOMPARE(readFile(poly.toStdString()).domain.vertices.size(), size_t(11));
    r = test::runCli({"mesh", in, "-o", QDir::tempPath() + "/fm_geo_cli.msh", "--size", "20"});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    r = test::runCli({"check", in});
    QCOMPARE(r.exitCode, 0);
  }
};

QTEST_APPLESS_MAIN(TestIoGeoJson)
#include "test_io_geojson.moc"
