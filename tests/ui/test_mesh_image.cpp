// A mesh whose triangles are smaller than a pixel or two on screen is drawn as an image: on for a
// dense mesh, off once zoomed in. The image covers the mesh without holes and keeps the domain's
// hole clear, a single very bad triangle far smaller than a pixel shows in it in its own colour
// (it covers no pixel centre, and the worst triangle of a pixel wins), and the frame shows the
// image's colours where they lie.
#include <vtkImageData.h>

#include <QTest>
#include <cmath>
#include <memory>

#include "support/test_meshes.h"
#include "ui/layers/mesh_layer.h"
#include "ui/view/vtk_view.h"

using namespace fm;
using namespace fm::ui;
using fm::test::squareWithHole;

namespace {

constexpr int kCells = 160;    // the unit square's cells a side: 51,200 triangles less the hole
constexpr double kHole = 0.2;  // the half-width of the centred square hole
constexpr int kViewPixels = 240;

// Splits triangle t by a point just inside the midpoint of its longest edge: the triangle along
// that edge is a sliver, returned; the two others are as good as t's halves.
int splitNearLongestEdge(TriMesh& mesh, int t) {
  const Triangle tri = mesh.triangle(t);
  int k = 0;
  double longest = -1;
  for (int i = 0; i < 3; ++i) {
    const double length = (mesh.point(tri[(i + 1) % 3]) - mesh.point(tri[(i + 2) % 3])).norm();
    if (length > longest) {
      longest = length;
      k = i;
    }
  }
  const int r = tri[k], p = tri[(k + 1) % 3], q = tri[(k + 2) % 3];
  const Vec2 middle = (mesh.point(p) + mesh.point(q)) / 2.0;
  const int m = mesh.addPoint(middle + 1e-3 * (mesh.point(r) - middle));
  mesh.triangles[static_cast<size_t>(t)] = {r, p, m};
  mesh.addTriangle(r, m, q);
  return mesh.addTriangle(p, q, m);
}

// The triangle whose centroid is nearest `at`.
int triangleNear(const TriMesh& mesh, const Vec2& at) {
  int best = -1;
  double nearest = 1e300;
  for (int t = 0; t < mesh.numTriangles(); ++t) {
    const Triangle& tri = mesh.triangle(t);
    const Vec2 c = (mesh.point(tri[0]) + mesh.point(tri[1]) + mesh.point(tri[2])) / 3.0;
    if ((c - at).norm() < nearest) {
      nearest = (c - at).norm();
      best = t;
    }
  }
  return best;
}

struct Texel {
  int i = 0, j = 0;
  QRgb rgba = 0;  // qRgba
};

// The image's texels, row 0 at the bottom.
std::vector<Texel> texels(vtkImageData* image) {
  int dims[3];
  image->GetDimensions(dims);
  const auto* p = static_cast<const unsigned char*>(image->GetScalarPointer());
  std::vector<Texel> all;
  for (int j = 0; j < dims[1]; ++j)
    for (int i = 0; i < dims[0]; ++i, p += 4) all.push_back({i, j, qRgba(p[0], p[1], p[2], p[3])});
  return all;
}

// The world centre of texel (i, j).
Vec2 texelCentre(vtkImageData* image, int i, int j) {
  double origin[3], spacing[3];
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  return {origin[0] + (i + 0.5) * spacing[0], origin[1] + (j + 0.5) * spacing[1]};
}

}  // namespace

class TestMeshImage : public QObject {
  Q_OBJECT

  std::unique_ptr<VtkView> view_;
  MeshLayer* layer_ = nullptr;

  // The frame as drawn now (it draws the image first).
  QImage frame() { return view_->grabFramebuffer(); }
  void showWhole() {
    view_->setView(Vec2(0.5, 0.5), 1.25 / kViewPixels);
    frame();
  }

 private slots:
  void initTestCase() {
    view_ = std::make_unique<VtkView>();
    view_->resize(kViewPixels, kViewPixels);
    view_->show();
    QVERIFY(QTest::qWaitForWindowExposed(view_.get()));
    // The frame's pixels are the image's, not smoothed.
    view_->setAntialiasing(false);
    layer_ = new MeshLayer(view_.get());
    view_->addLayer(layer_);
  }

  void cleanupTestCase() {
    view_->removeLayer(layer_);
    delete layer_;
    view_.reset();
  }

  void denseMeshIsAnImageWithoutHoles() {
    layer_->setMesh(std::make_shared<const TriMesh>(squareWithHole(kCells, kHole)));
    showWhole();
    QVERIFY(layer_->drawsImage());
    vtkImageData* image = layer_->drawnImage();
    int dims[3];
    image->GetDimensions(dims);
    // The unit square at 192 pixels a side, give or take its border pixels.
    const double side = kViewPixels / 1.25;
    QVERIFY2(std::abs(dims[0] - side) <= 2 && std::abs(dims[1] - side) <= 2,
             qPrintable(QString("%1x%2").arg(dims[0]).arg(dims[1])));
    const double pixel = 1.25 / kViewPixels;
    int inMesh = 0, inHole = 0;
    for (const Texel& t : texels(image)) {
      const Vec2 c = texelCentre(image, t.i, t.j);
      const double fromMiddle = std::max(std::abs(c.x() - 0.5), std::abs(c.y() - 0.5));
      const bool inside = fromMiddle < 0.5 - pixel && fromMiddle > kHole + pixel;
      const bool hole = fromMiddle < kHole - pixel;
      if (inside) {
        ++inMesh;
        QVERIFY2(qAlpha(t.rgba) == 255,
                 qPrintable(QString("a hole at texel %1,%2").arg(t.i).arg(t.j)));
      }
      if (hole) {
        ++inHole;
        QVERIFY2(qAlpha(t.rgba) == 0,
                 qPrintable(QString("texel %1,%2 in the domain's hole").arg(t.i).arg(t.j)));
      }
    }
    QVERIFY(inMesh > 20000 && inHole > 2000);
  }

  void zoomedInTheTrianglesAreDrawn() {
    layer_->setMesh(std::make_shared<const TriMesh>(squareWithHole(kCells, kHole)));
    showWhole();
    QVERIFY(layer_->drawsImage());
    // Cells of 10 pixels.
    view_->setView(Vec2(0.1, 0.1), 1.0 / (10 * kCells));
    frame();
    QVERIFY(!layer_->drawsImage());
    showWhole();
    QVERIFY(layer_->drawsImage());
  }

  void aBadTriangleSmallerThanAPixelShows() {
    TriMesh mesh = squareWithHole(kCells, kHole);
    const int sliver = splitNearLongestEdge(mesh, triangleNear(mesh, Vec2(0.15, 0.2)));
    layer_->setMesh(std::make_shared<const TriMesh>(mesh));
    showWhole();
    QVERIFY(layer_->drawsImage());
    const QRgb bad = layer_->triangleColour(sliver).rgb();
    QVERIFY(bad != layer_->triangleColour(0).rgb());
    std::vector<Texel> shown;
    for (const Texel& t : texels(layer_->drawnImage()))
      if (t.rgba == bad) shown.push_back(t);
    QCOMPARE(shown.size(), size_t(1));
    // The frame shows that texel where it lies.
    const Vec2 at = texelCentre(layer_->drawnImage(), shown[0].i, shown[0].j);
    const QPointF pixel = view_->toWidget(at);
    const QImage image = frame();
    QCOMPARE(QColor(image.pixel(static_cast<int>(pixel.x()), static_cast<int>(pixel.y()))).rgb(),
             bad);

    // Without the sliver, its colour is nowhere.
    layer_->setMesh(std::make_shared<const TriMesh>(squareWithHole(kCells, kHole)));
    frame();
    for (const Texel& t : texels(layer_->drawnImage())) QVERIFY(t.rgba != bad);
  }
};

QTEST_MAIN(TestMeshImage)
#include "test_mesh_image.moc"
