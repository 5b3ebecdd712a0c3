#include <QDir>
#include <QTest>
#include <algorithm>
#include <cmath>

#include "core/domain/domain_topology.h"
#include "core/domain/validate.h"
#include "core/io/file_io.h"

using namespace fm;

namespace {

std::string samplePath(const char* name) {
  return std::string(FRONTMESH_SAMPLES) + "/" + name;
}

QString describe(const std::vector<DomainIssue>& issues, int base) {
  QStringList lines;
  for (const DomainIssue& i : issues) lines << QString::fromStdString(i.message(base));
  return lines.join("\n");
}

}  // namespace

class TestSamples : public QObject {
  Q_OBJECT

 private slots:
  void everySampleReadsAndValidates() {
    const QStringList names = QDir(FRONTMESH_SAMPLES).entryList({"*.poly"}, QDir::Files);
    QVERIFY(names.size() >= 11);
    for (const QString& name : names) {
      const Project project = readFile(samplePath(qPrintable(name)));
      const std::vector<DomainIssue> issues = validate(project.domain);
      // The "garbage in" samples are valid but warned about: their defects bound the quality.
      QVERIFY2(name.startsWith("gigo_") ? !issues.empty() && !hasErrors(issues) : issues.empty(),
               qPrintable(name + ":\n" + describe(issues, project.domain.idBase)));
      QCOMPARE(project.domain.idBase, 1);
      QVERIFY2(analyseTopology(project.domain).meshedArea > 0, qPrintable(name));
    }
  }

  void pinnedSamples_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<int>("vertices");
    QTest::addColumn<int>("segments");
    QTest::addColumn<int>("holes");
    QTest::addColumn<double>("meshedArea");
    // The hole is a 63-gon inscribed in the circle of radius 0.25.
    const double circleHole = 1 - 0.5 * 63 * 0.0625 * std::sin(2 * M_PI / 63);
    QTest::newRow("square_circle_hole")
        << "square_circle_hole.poly" << 223 << 223 << 1 << circleHole;
    QTest::newRow("ogive_target") << "ogive_target.poly" << 326 << 326 << 1 << -1.0;
    QTest::newRow("naca0012") << "naca0012.poly" << 242 << 242 << 1 << -1.0;
    QTest::newRow("e_shape") << "e_shape.poly" << 292 << 292 << 0 << 10.5;
    QTest::newRow("plate_with_holes") << "plate_with_holes.poly" << 489 << 489 << 17 << -1.0;
    QTest::newRow("map_outline") << "map_outline.poly" << 194 << 194 << 0 << -1.0;
    QTest::newRow("interior_constraint") << "interior_constraint.poly" << 178 << 177 << 0 << 2.0;
    QTest::newRow("narrow_slit") << "narrow_slit.poly" << 217 << 217 << 0 << 1 - 0.7 * 0.004;
    QTest::newRow("gigo_nearby_nodes") << "gigo_nearby_nodes.poly" << 208 << 208 << 1 << 0.92;
    QTest::newRow("gigo_tiny_edge") << "gigo_tiny_edge.poly" << 161 << 161 << 0 << 1.0;
    QTest::newRow("gigo_tiny_angle") << "gigo_tiny_angle.poly" << 242 << 242 << 0 << 1.01;
  }
  void pinnedSamples() {
    QFETCH(QString, name);
    QFETCH(int, vertices);
    QFETCH(int, segments);
    QFETCH(int, holes);
    QFETCH(double, meshedArea);
    const Domain domain = readFile(samplePath(qPrintable(name))).domain;
    QCOMPARE(static_cast<int>(domain.vertices.size()), vertices);
    QCOMPARE(static_cast<int>(domain.segments.size()), segments);
    QCOMPARE(static_cast<int>(domain.holes.size()), holes);
    if (meshedArea > 0) QVERIFY(std::abs(analyseTopology(domain).meshedArea - meshedArea) < 1e-9);
  }

  void nacaIsGraded() {
    // The far field's edges are about 100 times the airfoil's mean edge.
    const Domain domain = readFile(samplePath("naca0012.poly")).domain;
    double farSum = 0, airfoilSum = 0, shortest = 1e300;
    int far = 0, airfoil = 0;
    for (const Segment& s : domain.segments) {
      const double length = (domain.point(s.b) - domain.point(s.a)).norm();
      if (s.marker == 1) {
        farSum += length;
        ++far;
      } else {
        airfoilSum += length;
        ++airfoil;
        shortest = std::min(shortest, length);
      }
    }
    const double ratio = (farSum / far) / (airfoilSum / airfoil);
    QVERIFY2(ratio > 80 && ratio < 120, qPrintable(QString::number(ratio)));
    QVERIFY(shortest < 1e-3);
  }

  void gigoCasesAreWhatTheySay() {
    auto shortestEdge = [](const Domain& d) {
      double shortest = 1e300;
      for (const Segment& s : d.segments)
        shortest = std::min(shortest, (d.point(s.b) - d.point(s.a)).norm());
      return shortest;
    };
    QVERIFY(std::abs(shortestEdge(readFile(samplePath("gigo_tiny_edge.poly")).domain) - 1e-4) <
            1e-12);
    // Two nodes of different loops 0.002 apart.
    const Domain nearby = readFile(samplePath("gigo_nearby_nodes.poly")).domain;
    int closePairs = 0;
    for (const DomainVertex& u : nearby.vertices)
      for (const DomainVertex& v : nearby.vertices)
        if (&u < &v && (u.position - v.position).norm() < 0.01) ++closePairs;
    QCOMPARE(closePairs, 1);
    // The needle's tip angle, between the two segments at (-1, 0.5).
    const Domain needle = readFile(samplePath("gigo_tiny_angle.poly")).domain;
    std::vector<Vec2> directions;
    for (const Segment& s : needle.segments) {
      if (needle.point(s.a) == Vec2(-1, 0.5))
        directions.push_back(needle.point(s.b) - Vec2(-1, 0.5));
      if (needle.point(s.b) == Vec2(-1, 0.5))
        directions.push_back(needle.point(s.a) - Vec2(-1, 0.5));
    }
    QCOMPARE(directions.size(), size_t(2));
    const double angle = std::acos(directions[0].normalized().dot(directions[1].normalized()));
    QVERIFY(std::abs(angle * 180 / M_PI - 1.146) < 0.01);
  }
};

QTEST_APPLESS_MAIN(TestSamples)
#include "test_samples.moc"
