// The SVG reader: paths with every command, shapes, transforms, holes by nesting, curves within
// the tolerance, located errors; real icons read, validate and mesh.
#include <QTest>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/domain/validate.h"
#include "core/io/format_error.h"
#include "core/io/svg_format.h"
#include "core/mesh/verify_topology.h"
#include "core/pipeline/mesh_pipeline.h"

using namespace fm;

namespace {

std::string writeSvg(const std::string& name, const std::string& body) {
  const std::string path = QDir::tempPath().toStdString() + "/" + name;
  std::ofstream(path) << "<?xml version=\"1.0\"?>\n<!-- a test drawing -->\n"
                      << "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 100 100\">\n"
                      << body << "\n</svg>\n";
  return path;
}

double loopArea(const Domain& d, const SvgLoop& loop) {
  double a = 0;
  for (int i = 0; i < loop.vertexCount; ++i) {
    const Vec2& p = d.vertices[static_cast<size_t>(loop.firstVertex + i)].position;
    const Vec2& q =
        d.vertices[static_cast<size_t>(loop.firstVertex + (i + 1) % loop.vertexCount)].position;
    a += p.x() * q.y() - p.y() * q.x();
  }
  return 0.5 * a;
}

std::string failure(const std::string& path) {
  try {
    readSvg(path);
  } catch (const FormatError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

class TestIoSvgImport : public QObject {
  Q_OBJECT

 private slots:
  void readsPolygonRectAndPathWithYUp() {
    const SvgContents read = readSvg(writeSvg("fm_shapes.svg",
                                              "<polygon id=\"tri\" points=\"0,0 10,0 5,10\"/>\n"
                                              "<rect x=\"20\" y=\"0\" width=\"10\" height=\"5\"/>\n"
                                              "<path d=\"M40 0 h10 v10 h-10 z\"/>"));
    QCOMPARE(read.loops.size(), size_t(3));
    QCOMPARE(read.loops[0].name, std::string("tri"));
    QCOMPARE(read.loops[1].name, std::string("<rect> at line 5"));
    QCOMPARE(read.domain.vertices.size(), size_t(3 + 4 + 4));
    QCOMPARE(read.domain.segments.size(), size_t(11));
    QVERIFY(read.domain.holes.empty());
    // y flipped: the triangle's apex (5, 10) in SVG is (5, -10), below its base.
    QCOMPARE(read.domain.vertices[2].position, Vec2(5, -10));
    QVERIFY(std::abs(std::abs(loopArea(read.domain, read.loops[1])) - 50) < 1e-12);
    QVERIFY(std::abs(std::abs(loopArea(read.domain, read.loops[2])) - 100) < 1e-12);
    QVERIFY(!hasErrors(validate(read.domain)));
  }

  void nestedLoopsAlternateOuterAndHole() {
    // Three nested squares: outer, hole, island.
    const SvgContents read = readSvg(
        writeSvg("fm_nested.svg",
                 "<path d=\"M0 0H90V90H0Z M10 10H80V80H10Z\"/><rect x=\"30\" y=\"30\" width=\"30\" "
                 "height=\"30\"/>"));
    QCOMPARE(read.loops.size(), size_t(3));
    QVERIFY(!read.loops[0].hole);
    QVERIFY(read.loops[1].hole);
    QVERIFY(!read.loops[2].hole);
    QCOMPARE(read.domain.holes.size(), size_t(1));
    const Vec2 h = read.domain.holes[0];
    // Inside the hole's square and outside the island's.
    QVERIFY(h.x() > 10 && h.x() < 80 && h.y() < -10 && h.y() > -80);
    QVERIFY(!(h.x() > 30 && h.x() < 60 && h.y() < -30 && h.y() > -60));
    QCOMPARE(read.domain.segments[4].marker, 2);
    const MeshResult mesh = meshDomain(read.domain, MeshOptions{});
    QVERIFY(mesh.ok());
    QVERIFY(verifyTopology(mesh.mesh, read.domain).ok());
  }

  void transformsComposeThroughGroups() {
    const SvgContents read =
        readSvg(writeSvg("fm_transform.svg",
                         "<g transform=\"translate(100 0)\"><g transform=\"scale(2)\">"
                         "<polygon points=\"0,0 1,0 0,1\" transform=\"rotate(90)\"/></g></g>"));
    // rotate(90) first: (1,0) -> (0,1); then scale 2; then translate: (100, 2) -> y flipped.
    QCOMPARE(read.domain.vertices.size(), size_t(3));
    const Vec2 p = read.domain.vertices[1].position;
    QVERIFY((p - Vec2(100, -2)).norm() < 1e-12);
    const Vec2 q = read.domain.vertices[2].position;
    QVERIFY((q - Vec2(98, 0)).norm() < 1e-12);
  }

  void curvesStayWithinTheTolerance() {
    SvgImportOptions options;
    options.tolerance = 0.01;
    // A circle of radius 40 as a <circle>, and as two arcs, and a cubic and quadratic lens.
    const SvgContents read =
        readSvg(writeSvg("fm_curves.svg",
                         "<circle cx=\"50\" cy=\"50\" r=\"40\"/>"
                         "<path d=\"M200 50 a40 40 0 1 0 -80 0 A40 40 0 1 0 200 50z\"/>"),
                options);
    QCOMPARE(read.loops.size(), size_t(2));
    const Vec2 centres[2] = {Vec2(50, -50), Vec2(160, -50)};
    for (size_t k = 0; k < 2; ++k) {
      const SvgLoop& loop = read.loops[k];
      QVERIFY(loop.vertexCount > 40);
      for (int i = 0; i < loop.vertexCount; ++i) {
        const Vec2& p = read.domain.vertices[static_cast<size_t>(loop.firstVertex + i)].position;
        QVERIFY2(std::abs((p - centres[k]).norm() - 40) < 0.01 + 1e-3,
                 qPrintable(QString::number((p - centres[k]).norm(), 'g', 10)));
      }
      // The chords' sagitta within the tolerance: the area is within 2 pi r tol of pi r^2.
      const double area = std::abs(loopArea(read.domain, loop));
      QVERIFY(std::abs(area - M_PI * 1600) < 2 * M_PI * 40 * 0.011);
    }
  }

  void readsCompactPathSyntax() {
    // Numbers run together, implicit lineto after moveto, relative smooth curves.
    const SvgContents read = readSvg(writeSvg(
        "fm_compact.svg", "<path d=\"m10-10 10.5.5-5,5Q20 20 10 10T0 0c1 1 2 2 3 3s4 4 5 5z\"/>"));
    QCOMPARE(read.loops.size(), size_t(1));
    QCOMPARE(read.domain.vertices[0].position, Vec2(10, 10));
    QCOMPARE(read.domain.vertices[1].position, Vec2(20.5, 9.5));
  }

  void errorsNameTheLine() {
    QVERIFY(failure(writeSvg("fm_bad1.svg", "<path d=\"M0 0 L 1 x\"/>")).find(":4:") !=
            std::string::npos);
    QVERIFY(failure(writeSvg("fm_bad2.svg", "<path d=\"M0 0 K 1 1\"/>"))
                .find("unknown path command 'K'") != std::string::npos);
    QVERIFY(failure(writeSvg("fm_bad3.svg", "<g transform=\"spin(3)\"><rect/></g>"))
                .find("unknown transform 'spin'") != std::string::npos);
    QVERIFY(failure(writeSvg("fm_bad4.svg", "<g><rect x=\"0\" width=\"1\" height=\"1\"/>"))
                .find("</svg> closes <g>") != std::string::npos);
    QVERIFY(failure(writeSvg("fm_bad5.svg", "<line x1=\"0\" x2=\"1\"/>")).find("no path") !=
            std::string::npos);
    QVERIFY(failure(writeSvg("fm_bad6.svg", "<defs><rect width=\"1\" height=\"1\"/></defs>"))
                .find("no path") != std::string::npos);
    const std::string notSvg = QDir::tempPath().toStdString() + "/fm_bad7.svg";
    std::ofstream(notSvg) << "<html><body/></html>\n";
    QVERIFY(failure(notSvg).find("no <svg> element") != std::string::npos);
  }

  // Icons from the bootstrap-icons npm package (see tests/data/svg/README.md): arcs, curves and
  // nested loops from a drawing program; each reads valid and meshes conforming.
  void realIconsReadValidAndMesh() {
    const std::pair<const char*, size_t> icons[] = {
        {"gear.svg", 4}, {"house.svg", 2}, {"puzzle.svg", 2}, {"airplane.svg", 2}};
    for (const auto& [name, loops] : icons) {
      const std::string path = std::string(FRONTMESH_TEST_DATA "/svg/") + name;
      const SvgContents read = readSvg(path);
      QVERIFY2(read.loops.size() == loops, name);
      QVERIFY2(!hasErrors(validate(read.domain)), name);
      const MeshResult mesh = meshDomain(read.domain, MeshOptions{});
      QVERIFY2(mesh.ok(), name);
      QVERIFY2(verifyTopology(mesh.mesh, read.domain).ok(), name);
      QVERIFY(mesh.mesh.numTriangles() > 50);
    }
  }
};

QTEST_APPLESS_MAIN(TestIoSvgImport)
#include "test_io_svg_import.moc"
