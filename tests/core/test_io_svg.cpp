#include <QTest>
#include <QXmlStreamReader>
#include <cmath>

#include "core/io/file_io.h"
#include "core/io/svg_export.h"
#include "test_io_support.h"

using namespace fm;
using namespace fm::test;

namespace {

// An equilateral triangle on the left, a sliver on the right; x from 0 to 4, y from 0 to 0.87.
TriMesh twoTriangles() {
  TriMesh mesh;
  mesh.addPoint(Vec2(0, 0));
  mesh.addPoint(Vec2(1, 0));
  mesh.addPoint(Vec2(0.5, std::sqrt(3.0) / 2));
  mesh.addPoint(Vec2(3, 0));
  mesh.addPoint(Vec2(4, 0));
  mesh.addPoint(Vec2(3.5, 0.01));
  mesh.addTriangle(0, 1, 2);
  mesh.addTriangle(3, 4, 5);
  mesh.segments = {{0, 1, 1}};
  return mesh;
}

struct Parsed {
  bool wellFormed = false;
  QString rootName;
  QStringList viewBox;
  QList<QStringList> polygons;  // the points of each polygon
  QStringList fills;
  int circles = 0;
  int holes = 0;
  int regions = 0;
};

Parsed parse(const std::string& svg) {
  Parsed p;
  QXmlStreamReader xml(QByteArray::fromStdString(svg));
  while (!xml.atEnd()) {
    if (xml.readNext() != QXmlStreamReader::StartElement) continue;
    const auto attributes = xml.attributes();
    if (p.rootName.isEmpty()) {
      p.rootName = xml.name().toString();
      p.viewBox = attributes.value("viewBox").toString().split(' ');
    }
    if (xml.name() == QLatin1String("polygon")) {
      p.polygons.append(attributes.value("points").toString().split(' '));
      p.fills.append(attributes.value("fill").toString());
    }
    if (xml.name() == QLatin1String("circle")) ++p.circles;
    if (attributes.value("class") == QLatin1String("hole")) ++p.holes;
    if (attributes.value("class") == QLatin1String("region")) ++p.regions;
  }
  p.wellFormed = !xml.hasError();
  return p;
}

QPointF pointOf(const QString& text) {
  const QStringList xy = text.split(',');
  return {xy[0].toDouble(), xy[1].toDouble()};
}

}  // namespace

class TestIoSvg : public QObject {
  Q_OBJECT

 private slots:
  void meshColouredByQuality() {
    const TriMesh mesh = twoTriangles();
    SvgOptions options;
    options.colourBy = Metric::RadiusRatio;
    options.width = 400;
    options.margin = 10;
    const Parsed svg = parse(svgDocument(nullptr, &mesh, options));
    QVERIFY(svg.wellFormed);
    QCOMPARE(svg.rootName, QString("svg"));
    QCOMPARE(svg.viewBox.size(), 4);
    QCOMPARE(svg.viewBox[2].toDouble(), 420.0);  // 4 model units at 100 px, plus margins
    QCOMPARE(svg.polygons.size(), 2);
    // y is up: the apex of the equilateral triangle is above (smaller y than) its base.
    const QPointF base = pointOf(svg.polygons[0][0]), apex = pointOf(svg.polygons[0][2]);
    QCOMPARE(base.x(), 10.0);
    QVERIFY(std::abs(base.y() - (10 + std::sqrt(3.0) / 2 * 100)) < 0.01);  // 2 decimals
    QCOMPARE(apex.y(), 10.0);
    QCOMPARE(svg.fills[0], QString("#19994f"));      // green: radius ratio 1
    QCOMPARE(svg.fills[1].left(3), QString("#d6"));  // red: a sliver
  }

  void colourPositions() {
    QCOMPARE(qualityColourPosition(Metric::RadiusRatio, 1.0), 1.0);
    QCOMPARE(qualityColourPosition(Metric::RadiusRatio, -0.5), 0.0);
    QCOMPARE(qualityColourPosition(Metric::MinAngle, 30.0), 0.5);
    QCOMPARE(qualityColourPosition(Metric::MaxAngle, 60.0), 1.0);
    QCOMPARE(qualityColourPosition(Metric::MaxAngle, 180.0), 0.0);
    QCOMPARE(qualityColourPosition(Metric::AspectRatio, 2.0 / std::sqrt(3.0)), 1.0);
    QCOMPARE(qualityColourPosition(Metric::AspectRatio, 10.0), 0.0);
    QCOMPARE(qualityColourPosition(Metric::SizeRatio, 1.0), 1.0);
    QCOMPARE(qualityColourPosition(Metric::SizeRatio, 2.0), 0.0);
    QCOMPARE(qualityColourPosition(Metric::SizeRatio, 0.5), 0.0);
    QVERIFY(std::isnan(qualityColourPosition(Metric::SizeRatio, std::nan(""))));
  }

  void domainWithHolesAndRegions() {
    Domain d;
    d.addLoop({Vec2(0, 0), Vec2(2, 0), Vec2(2, 1), Vec2(0, 1)});
    d.holes.push_back(Vec2(0.5, 0.5));
    d.regions.push_back({Vec2(1.5, 0.5), 1, -1});
    const Parsed svg = parse(svgDocument(&d, nullptr));
    QVERIFY(svg.wellFormed);
    QCOMPARE(svg.circles, 4);
    QCOMPARE(svg.holes, 1);
    QCOMPARE(svg.regions, 1);
    QVERIFY(svg.polygons.isEmpty());
    QCOMPARE(svg.viewBox[2].toDouble(), 840.0);
    QCOMPARE(svg.viewBox[3].toDouble(), 440.0);
  }

  void writesThroughWriteFile() {
    QTemporaryDir dir;
    const std::string path = dir.filePath("figure.svg").toStdString();
    Project p;
    p.mesh = twoTriangles();
    p.domain.addLoop({Vec2(0, 0), Vec2(4, 0), Vec2(4, 1)});
    WriteOptions options;
    options.svg.colourBy = Metric::MinAngle;
    writeFile(path, p, options);
    const Parsed svg = parse(readText(path));
    QVERIFY(svg.wellFormed);
    QCOMPARE(svg.polygons.size(), 2);
    QCOMPARE(svg.circles, 3);
  }

  void refusesAnEmptyFigure() {
    QTemporaryDir dir;
    const std::string path = dir.filePath("empty.svg").toStdString();
    QVERIFY_THROWS_EXCEPTION(FormatError, writeFile(path, Project{}));
    QVERIFY(!QFile::exists(QString::fromStdString(path)));
  }
};

QTEST_APPLESS_MAIN(TestIoSvg)
#include "test_io_svg.moc"
