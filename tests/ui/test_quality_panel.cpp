// The Quality dock: histogram counts, bar clicks on the real chart view, the worst list, and our
// radius ratio against VTK's own (vtkMeshQuality) as an independent check.
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkMeshQuality.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTest>
#include <random>
#include <set>

#include "core/mesh/verify_topology.h"
#include "core/quality/quality_stats.h"
#include "core/quality/triangle_quality.h"
#include "ui/document/document.h"
#include "ui/document/mesh_job.h"
#include "ui/layers/mesh_layer.h"
#include "ui/main_window.h"
#include "ui/panels/mesher_panel.h"
#include "ui/panels/quality_panel.h"
#include "ui/style/quality_colours.h"
#include "ui/view/vtk_view.h"

using namespace fm;
using namespace fm::ui;

Q_DECLARE_METATYPE(fm::Metric)

namespace {

// A jittered grid: 2 * n * n triangles of varied shape, every one counter-clockwise.
std::shared_ptr<TriMesh> jitteredGrid(int n, unsigned seed) {
  auto mesh = std::make_shared<TriMesh>();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const bool inner = i > 0 && i < n && j > 0 && j < n;
      mesh->addPoint(Vec2(i + (inner ? jitter(rng) : 0.0), j + (inner ? jitter(rng) : 0.0)) / n);
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      mesh->addTriangle(a, b, d);
      mesh->addTriangle(a, d, c);
    }
  mesh->buildAdjacency();
  return mesh;
}

}  // namespace

class TestQualityPanel : public QObject {
  Q_OBJECT

  MainWindow* window_ = nullptr;
  std::shared_ptr<TriMesh> mesh_;

  QualityPanel& panel() { return window_->qualityPanel(); }

  // The middle of the pixel columns of the chart view that fall in a bin (its bar), found with
  // the chart's own axis layout.
  QPoint barPosition(int bin) {
    VtkView& view = panel().chartView();
    std::vector<int> columns;
    for (int x = 0; x < view.width(); ++x)
      if (panel().binAt(QPoint(x, view.height() / 2)) == bin) columns.push_back(x);
    if (columns.empty()) return {-1, -1};
    return {columns[columns.size() / 2], view.height() / 2};
  }

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    window_ = new MainWindow(false);
    window_->setInteractive(false);
    window_->resize(1400, 900);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_));
    mesh_ = jitteredGrid(30, 7);
    window_->document().reset({}, mesh_, {}, {});
    // The chart lays its axes out when it first renders.
    panel().chartView().grabFramebuffer();
  }

  void cleanupTestCase() { delete window_; }

  void countsAddUpToTheTriangles_data() {
    QTest::addColumn<fm::Metric>("metric");
    QTest::addColumn<int>("bins");
    QTest::addColumn<bool>("fullRange");
    for (Metric m : {Metric::RadiusRatio, Metric::MinAngle, Metric::MaxAngle, Metric::AspectRatio})
      for (int bins : {2, 20, 37})
        for (bool full : {false, true})
          QTest::addRow("%s/%d/%s", metricName(m).data(), bins, full ? "full" : "data")
              << m << bins << full;
  }
  void countsAddUpToTheTriangles() {
    QFETCH(fm::Metric, metric);
    QFETCH(int, bins);
    QFETCH(bool, fullRange);
    panel().setMetric(metric);
    panel().setBins(bins);
    panel().setRange(fullRange ? QualityPanel::Range::Full : QualityPanel::Range::Data);
    const QualityHistogram& h = panel().histogram();
    QCOMPARE(h.bins(), bins);
    int total = 0;
    for (int b = 0; b < h.bins(); ++b) {
      QCOMPARE(static_cast<int>(panel().trianglesInBin(b).size()),
               h.counts[static_cast<size_t>(b)]);
      total += h.counts[static_cast<size_t>(b)];
    }
    // Nothing is lost: what falls outside the scale is counted apart.
    if (!fullRange) {
      QCOMPARE(h.below, 0);
      QCOMPARE(h.above, 0);
    }
    QCOMPARE(total + h.below + h.above + h.undefined, mesh_->numTriangles());
    const QualitySummary& s = panel().summary();
    QCOMPARE(s.count, mesh_->numTriangles());
    QVERIFY(s.min <= s.mean && s.mean <= s.max);
  }

  // The mesh is coloured by the dock's metric, with the values the dock computed for it.
  void theMeshIsColouredByTheDocksMetric() {
    for (Metric m : {Metric::MinAngle, Metric::AspectRatio, Metric::RadiusRatio}) {
      panel().setMetric(m);
      const MeshLayer& layer = window_->meshLayer();
      QCOMPARE(layer.metric(), m);
      vtkDataArray* drawn = layer.drawnFaces()->GetCellData()->GetScalars();
      const std::vector<double> want = qualityValues(*mesh_, m);
      QCOMPARE(drawn->GetNumberOfTuples(), static_cast<vtkIdType>(want.size()));
      for (size_t t = 0; t < want.size(); ++t)
        QCOMPARE(static_cast<float>(drawn->GetTuple1(static_cast<vtkIdType>(t))),
                 static_cast<float>(want[t]));
    }
  }

  void clickingABarHighlightsItsTriangles() {
    panel().setMetric(Metric::RadiusRatio);
    panel().setBins(10);
    panel().setRange(QualityPanel::Range::Data);
    panel().chartView().grabFramebuffer();
    const QualityHistogram& h = panel().histogram();
    int bin = 0;
    for (int b = 1; b < h.bins(); ++b)
      if (h.counts[static_cast<size_t>(b)] > h.counts[static_cast<size_t>(bin)]) bin = b;
    const QPoint p = barPosition(bin);
    QVERIFY2(p.x() >= 0, "no pixel of the chart maps to the bin");
    QTest::mouseClick(&panel().chartView(), Qt::LeftButton, {}, p);
    QCOMPARE(panel().selectedBin(), bin);
    const std::vector<int>& lit = window_->meshLayer().highlight();
    QCOMPARE(static_cast<int>(lit.size()), h.counts[static_cast<size_t>(bin)]);
    for (int t : lit) {
      const Triangle& tri = mesh_->triangle(t);
      const double rho =
          radiusRatio(mesh_->point(tri[0]), mesh_->point(tri[1]), mesh_->point(tri[2]));
      QVERIFY(rho >= h.binStart(bin) - 1e-12 && rho <= h.binStart(bin) + h.binWidth() + 1e-12);
    }
    // A second click on the same bar clears the highlight.
    QTest::mouseClick(&panel().chartView(), Qt::LeftButton, {}, p);
    QCOMPARE(panel().selectedBin(), -1);
    QVERIFY(window_->meshLayer().highlight().empty());
  }

  void worstListZoomsToTheTriangle() {
    panel().setMetric(Metric::RadiusRatio);
    const std::vector<double> rho = qualityValues(*mesh_, Metric::RadiusRatio);
    const int worst = static_cast<int>(std::min_element(rho.begin(), rho.end()) - rho.begin());
    QTableWidget& table = panel().worstTable();
    QCOMPARE(table.item(0, 0)->data(Qt::UserRole).toInt(), worst);
    for (int row = 1; row < table.rowCount(); ++row) {
      const int t = table.item(row, 0)->data(Qt::UserRole).toInt();
      QVERIFY(rho[static_cast<size_t>(t)] >= rho[static_cast<size_t>(worst)]);
    }
    const QRect cell = table.visualItemRect(table.item(0, 0));
    QTest::mouseClick(table.viewport(), Qt::LeftButton, {}, cell.center());
    QCOMPARE(window_->meshLayer().highlight(), std::vector<int>{worst});
    const BBox visible = window_->view().visibleBox();
    for (int c : mesh_->triangle(worst)) QVERIFY(visible.contains(mesh_->point(c)));
    QVERIFY(visible.size().maxCoeff() < 0.5);  // zoomed in on a mesh of size 1
  }

  void histogramScaleIsSquareRootByDefault() {
    window_->document().reset({}, mesh_, {}, {});
    QCOMPARE(panel().scale(), CountScale::SquareRoot);
    const QualityHistogram& h = panel().histogram();
    int top = 0;
    int smallest = 0;  // the smallest non-zero count
    for (int c : h.counts) {
      top = std::max(top, c);
      if (c > 0 && (smallest == 0 || c < smallest)) smallest = c;
    }
    QVERIFY(top > 20 * smallest);  // a histogram where a linear scale hides the small bins
    for (CountScale scale : {CountScale::Linear, CountScale::SquareRoot, CountScale::Log}) {
      panel().setScale(scale);
      QCOMPARE(panel().scale(), scale);
      for (int b = 0; b < h.bins(); ++b) {
        const double count = h.counts[static_cast<size_t>(b)];
        const double expected = scale == CountScale::Linear       ? count
                                : scale == CountScale::SquareRoot ? std::sqrt(count)
                                                                  : std::log10(1.0 + count);
        QCOMPARE(panel().barHeight(b), expected);
      }
    }
    // The smallest bar's share of the tallest: under 5 % linear, more under the root, more
    // again under the logarithm.
    auto share = [&](CountScale scale) { return countShare(smallest, top, scale); };
    QVERIFY(share(CountScale::Linear) < 0.05);
    QVERIFY(share(CountScale::SquareRoot) > 2 * share(CountScale::Linear));
    QVERIFY(share(CountScale::Log) > share(CountScale::SquareRoot));
    // The axis is labelled with counts at round values, up to the tallest.
    const std::vector<double> ticks = countTicks(top, CountScale::SquareRoot);
    QVERIFY(ticks.size() >= 3);
    QCOMPARE(ticks.front(), 0.0);
    QVERIFY(ticks.back() <= top && ticks.back() >= 0.5 * top);
    panel().setScale(CountScale::SquareRoot);
  }

  void aTriangleRowReplacesTheBarSelection() {
    window_->document().reset({}, mesh_, {}, {});
    panel().selectBin(panel().histogram().bins() - 1);
    QVERIFY(window_->meshLayer().highlight().size() > 1);
    QTableWidget& table = panel().worstTable();
    QTest::mouseClick(table.viewport(), Qt::LeftButton, {},
                      table.visualItemRect(table.item(0, 0)).center());
    QCOMPARE(panel().selectedBin(), -1);
    QCOMPARE(window_->meshLayer().highlight(),
             std::vector<int>{table.item(0, 0)->data(Qt::UserRole).toInt()});
  }

  void worstListZoomsInOnALongSliver() {
    // A sliver as long as the mesh is wide: the view frames it with a modest margin instead of
    // zooming out to a box several times its length (4 wide, before).
    auto mesh = jitteredGrid(10, 3);
    const int a = mesh->addPoint(Vec2(0, -0.05));
    const int b = mesh->addPoint(Vec2(1, -0.05));
    const int c = mesh->addPoint(Vec2(0.5, -0.045));
    const int sliver = mesh->addTriangle(a, b, c);
    window_->document().reset({}, mesh, {}, {});
    window_->view().fitToData();
    QTableWidget& table = panel().worstTable();
    QCOMPARE(table.item(0, 0)->data(Qt::UserRole).toInt(), sliver);
    QTest::mouseClick(table.viewport(), Qt::LeftButton, {},
                      table.visualItemRect(table.item(0, 0)).center());
    const BBox visible = window_->view().visibleBox();
    for (int v : mesh->triangle(sliver)) QVERIFY(visible.contains(mesh->point(v)));
    QVERIFY2(visible.size().x() < 2.5, qPrintable(QString::number(visible.size().x())));
  }

  void meshSampleOnTheWorkerThread() {
    QVERIFY(window_->openFile(FRONTMESH_SAMPLES "/plate_with_holes.poly"));
    QVERIFY(!window_->document().hasMesh());
    MesherPanel& mesher = window_->mesherPanel();
    QSignalSpy finished(&mesher.job(), &MeshJob::finished);
    QSignalSpy progress(&mesher.job(), &MeshJob::progressChanged);
    mesher.startMeshing();
    QVERIFY(mesher.isMeshing());
    // The window keeps handling events while the worker runs.
    QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, 60000);
    QVERIFY(progress.count() >= 2);
    QVERIFY(window_->document().hasMesh());
    const TriMesh& mesh = *window_->document().mesh();
    const TopologyReport report = verifyTopology(mesh, window_->document().domain());
    QVERIFY2(report.ok(), report.summary().c_str());
    QCOMPARE(window_->document().undoStack()->undoText(), QString("Mesh"));

    for (Metric m : kShownMetrics) {
      panel().setMetric(m);
      const QualityHistogram& h = panel().histogram();
      int total = h.below + h.above + h.undefined;
      for (int c : h.counts) total += c;
      QCOMPARE(total, mesh.numTriangles());
      QCOMPARE(panel().summary().count, mesh.numTriangles());
    }
    // The mesh layer draws exactly the document's mesh.
    QCOMPARE(window_->meshLayer().mesh(), window_->document().mesh().get());
    window_->document().undoStack()->undo();
    QVERIFY(!window_->document().hasMesh());
    QCOMPARE(panel().summary().count, 0);
  }

  void cancelStopsTheWorker() {
    QVERIFY(window_->openFile(FRONTMESH_SAMPLES "/plate_with_holes.poly"));
    MeshOptions fine = window_->document().options();
    fine.size.automatic = false;
    fine.size.h = 0.004;  // hundreds of thousands of triangles: long enough to cancel
    window_->document().setOptions(fine);
    MesherPanel& mesher = window_->mesherPanel();
    QSignalSpy finished(&mesher.job(), &MeshJob::finished);
    mesher.startMeshing();
    QTest::qWait(100);
    mesher.cancelMeshing();
    QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, 30000);
    QCOMPARE(mesher.job().result()->status, MeshResult::Status::Cancelled);
    QVERIFY(!window_->document().hasMesh());
  }

  void radiusRatioAgreesWithVtkMeshQuality() {
    // vtkMeshQuality's radius ratio is R / (2 r) = 1 / rho.
    auto mesh = jitteredGrid(12, 11);
    // Add slivers and needles, where the formulas differ most.
    const int a = mesh->addPoint(Vec2(2, 0));
    const int b = mesh->addPoint(Vec2(3, 0));
    const int c = mesh->addPoint(Vec2(2.5, 1e-3));
    const int d = mesh->addPoint(Vec2(2.0001, 0.5));
    mesh->addTriangle(a, b, c);
    mesh->addTriangle(a, b, d);
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    for (const Vec2& p : mesh->points) points->InsertNextPoint(p.x(), p.y(), 0.0);
    vtkNew<vtkCellArray> cells;
    for (const Triangle& t : mesh->triangles) {
      const vtkIdType ids[3] = {t[0], t[1], t[2]};
      cells->InsertNextCell(3, ids);
    }
    vtkNew<vtkPolyData> poly;
    poly->SetPoints(points);
    poly->SetPolys(cells);
    vtkNew<vtkMeshQuality> quality;
    quality->SetInputData(poly);
    quality->SetTriangleQualityMeasureToRadiusRatio();
    quality->Update();
    auto* values =
        vtkDoubleArray::SafeDownCast(quality->GetOutput()->GetCellData()->GetArray("Quality"));
    QVERIFY(values);
    QCOMPARE(values->GetNumberOfTuples(), static_cast<vtkIdType>(mesh->numTriangles()));
    const std::vector<double> ours = qualityValues(*mesh, Metric::RadiusRatio);
    for (int t = 0; t < mesh->numTriangles(); ++t) {
      const double vtk = 1.0 / values->GetValue(t);
      QVERIFY2(std::abs(vtk - ours[static_cast<size_t>(t)]) <= 1e-9 * std::max(1.0, vtk),
               qPrintable(QString("triangle %1: ours %2, VTK %3")
                              .arg(t)
                              .arg(ours[static_cast<size_t>(t)])
                              .arg(vtk)));
    }
  }
};

QTEST_MAIN(TestQualityPanel)
#include "test_quality_panel.moc"
