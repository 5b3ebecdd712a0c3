// View > Compare: two meshers side by side on the document's domain, their figures from the
// core's quality measures, linked cameras, a failure shown in its side, the document untouched.
#include <QComboBox>
#include <QImage>
#include <QLabel>
#include <QLocale>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <numeric>

#include "core/mesh/verify_topology.h"
#include "core/quality/quality_stats.h"
#include "support/editor_window.h"
#include "support/image_compare.h"
#include "ui/compare/compare_side.h"
#include "ui/compare/compare_table.h"
#include "ui/compare/compare_window.h"
#include "ui/document/document.h"
#include "ui/panels/overlaid_histogram.h"
#include "ui/view/vtk_view.h"

using fm::ui::CompareChoice;
using fm::ui::CompareTable;

class TestCompareView : public QObject, fm::test::EditorWindow {
  Q_OBJECT

  fm::ui::CompareWindow* compare_ = nullptr;

  // The figures of a mesh straight from the per-triangle measures.
  static fm::ui::CompareStats expectedStats(const fm::TriMesh& mesh, double milliseconds) {
    const std::vector<double> rho = fm::qualityValues(mesh, fm::Metric::RadiusRatio);
    const std::vector<double> small = fm::qualityValues(mesh, fm::Metric::MinAngle);
    const std::vector<double> large = fm::qualityValues(mesh, fm::Metric::MaxAngle);
    fm::ui::CompareStats s;
    s.triangles = mesh.numTriangles();
    s.points = mesh.numPoints();
    s.milliseconds = milliseconds;
    s.minRho = *std::min_element(rho.begin(), rho.end());
    s.meanRho = std::accumulate(rho.begin(), rho.end(), 0.0) / static_cast<double>(rho.size());
    s.minAngle = *std::min_element(small.begin(), small.end());
    s.maxAngle = *std::max_element(large.begin(), large.end());
    s.poorRho =
        static_cast<int>(std::count_if(rho.begin(), rho.end(), [](double v) { return v < 0.5; }));
    s.smallAngle = static_cast<int>(
        std::count_if(small.begin(), small.end(), [](double v) { return v < 30.0; }));
    return s;
  }

 private slots:
  void initTestCase() {
    QVERIFY(showEditorWindow());
    QVERIFY(window_->openFile(FRONTMESH_SAMPLES "/square_circle_hole.poly"));
  }

  void cleanupTestCase() { closeEditorWindow(); }

  // The menu item opens the window and meshes both sides (the advancing front and Ruppert by
  // default); the document gains no mesh and no undo step.
  void menuOpensAndMeshes() {
    const int undoSteps = window_->document().undoStack()->count();
    const size_t vertices = window_->document().domain().vertices.size();
    trigger("actionCompare");
    compare_ = window_->findChild<fm::ui::CompareWindow*>();
    QVERIFY(compare_);
    QVERIFY(compare_->isVisible());
    QTRY_VERIFY_WITH_TIMEOUT(!compare_->isMeshing(), 20000);
    QVERIFY2(compare_->side(0).mesh(), qPrintable(compare_->side(0).error()));
    QVERIFY2(compare_->side(1).mesh(), qPrintable(compare_->side(1).error()));
    QVERIFY(compare_->side(0).options().choice == CompareChoice::AdvancingFront);
    QVERIFY(compare_->side(1).options().choice == CompareChoice::Ruppert);
    QVERIFY(!window_->document().hasMesh());
    QCOMPARE(window_->document().undoStack()->count(), undoSteps);
    QCOMPARE(window_->document().domain().vertices.size(), vertices);
    // The menu item again raises the same window.
    trigger("actionCompare");
    QCOMPARE(window_->findChildren<fm::ui::CompareWindow*>().size(), 1);
  }

  // Each side's mesh is a conforming triangulation of the domain it meshed, and the table shows
  // its figures as the per-triangle measures give them; Ruppert at 30 degrees has no angle below.
  void tableMatchesCoreQuality() {
    for (int i = 0; i < 2; ++i) {
      const fm::ui::CompareSide& side = compare_->side(i);
      QVERIFY(side.mesh() && side.meshedDomain() && side.stats());
      const fm::TopologyReport report = fm::verifyTopology(*side.mesh(), *side.meshedDomain());
      QVERIFY2(report.ok(), report.summary().c_str());
      const fm::ui::CompareStats expected = expectedStats(*side.mesh(), side.stats()->milliseconds);
      QVERIFY(side.stats()->milliseconds > 0.0);
      for (int row = 0; row < CompareTable::RowCount; ++row)
        QCOMPARE(compare_->table().item(row, i)->text(),
                 CompareTable::cellText(static_cast<CompareTable::Row>(row), expected));
      QCOMPARE(compare_->table().horizontalHeaderItem(i)->text(), side.label());
      // The histogram holds every triangle once.
      const fm::QualityHistogram& h =
          compare_->histogram().series()[static_cast<size_t>(i)].histogram;
      QCOMPARE(std::accumulate(h.counts.begin(), h.counts.end(), 0), expected.triangles);
      QCOMPARE(compare_->histogram().series()[static_cast<size_t>(i)].label, side.label());
    }
    QCOMPARE(compare_->side(1).stats()->smallAngle, 0);
    QVERIFY(compare_->side(1).stats()->minAngle >= 30.0);
  }

  // A zoom in one view and a pan in the other: both show the same world window each time.
  void camerasAreLinked() {
    fm::ui::VtkView& left = compare_->side(0).view();
    fm::ui::VtkView& right = compare_->side(1).view();
    QCOMPARE(left.worldPerPixel(), right.worldPerPixel());
    const double before = left.worldPerPixel();
    left.zoomAbout(QPointF(left.width() / 3.0, left.height() / 3.0), 2.0);
    QVERIFY(std::abs(left.worldPerPixel() - before / 2.0) < 1e-12 * before);
    QCOMPARE(right.worldPerPixel(), left.worldPerPixel());
    QVERIFY((right.viewCenter() - left.viewCenter()).norm() < 1e-12);
    const fm::Vec2 centre = right.viewCenter();
    right.panByPixels(QPointF(40, -25));
    QVERIFY((right.viewCenter() - centre).norm() > 10 * right.worldPerPixel());
    QVERIFY((left.viewCenter() - right.viewCenter()).norm() < 1e-12);
    QCOMPARE(left.worldPerPixel(), right.worldPerPixel());
    left.fitToData();
  }

  // The view as it looks, small: two meshes coloured by quality, histograms and table below.
  void goldenImage() {
    compare_->resize(960, 600);
    QTest::qWait(50);
    compare_->side(0).view().fitToData();
    FM_VERIFY_GOLDEN("compare_view", compare_->image());
  }

  // Export PNG writes the whole view, at the window's size.
  void exportWritesTheWholeView() {
    QTemporaryDir dir;
    const QString path = dir.filePath("compare.png");
    QVERIFY(compare_->exportImage(path));
    QCOMPARE(QImage(path).size(), compare_->size());
    QVERIFY(!compare_->exportImage(dir.filePath("missing/folder/compare.png")));
  }

  // Another mesher chosen on one side: that side meshes again, the other keeps its mesh.
  void changedSideMeshesAgain() {
    const std::shared_ptr<const fm::TriMesh> kept = compare_->side(0).mesh();
    auto* choice = compare_->side(1).findChild<QComboBox*>("compareChoice");
    QVERIFY(choice);
    choice->setCurrentIndex(choice->findData("cdt"));
    QVERIFY(compare_->side(1).options().choice == CompareChoice::ConstrainedDelaunay);
    QVERIFY(compare_->isMeshing());
    QTRY_VERIFY_WITH_TIMEOUT(!compare_->isMeshing(), 20000);
    QVERIFY(compare_->side(1).mesh());
    // cdt adds no point: the mesh's points are the domain's.
    QCOMPARE(static_cast<size_t>(compare_->side(1).mesh()->numPoints()),
             window_->document().domain().vertices.size());
    QCOMPARE(compare_->side(0).mesh(), kept);
    QCOMPARE(compare_->table().horizontalHeaderItem(1)->text(),
             QStringLiteral("Constrained Delaunay"));
  }

  // A size that would make far too many triangles fails the front's side only: its error shows
  // there, the other side keeps its mesh and figures.
  void oneSideFailsTheOtherStands() {
    fm::ui::CompareSideOptions tiny{CompareChoice::AdvancingFront};
    tiny.automaticSize = false;
    tiny.h = 1e-5;
    compare_->setSides(tiny, compare_->side(1).options());
    QVERIFY(!compare_->meshAndWait());
    QVERIFY(!compare_->side(0).mesh());
    QVERIFY2(compare_->side(0).error().contains("more than the limit"),
             qPrintable(compare_->side(0).error()));
    QVERIFY(compare_->side(1).mesh());
    QCOMPARE(compare_->table().item(CompareTable::Triangles, 0)->text(), QStringLiteral("\u2014"));
    QCOMPARE(compare_->table().item(CompareTable::Triangles, 1)->text(),
             QLocale().toString(compare_->side(1).mesh()->numTriangles()));
    QCOMPARE(compare_->histogram().series().size(), size_t{1});
    QVERIFY(!window_->document().hasMesh());
    compare_->setSides({CompareChoice::AdvancingFront}, compare_->side(1).options());
    QVERIFY(compare_->meshAndWait());
  }

  // An invalid domain: each side says why, the table shows no figures, nothing crashes and the
  // document keeps its domain and has no mesh.
  void invalidDomainIsShownInEachSide() {
    QVERIFY(window_->openFile(FRONTMESH_TEST_DATA "/bowtie.poly"));
    const size_t vertices = window_->document().domain().vertices.size();
    // Until meshed again, the meshes shown are said to be of the domain before.
    auto* notice = compare_->findChild<QLabel*>("compareNotice");
    QVERIFY(notice);
    QVERIFY2(notice->text().contains("The domain has changed"), qPrintable(notice->text()));
    QVERIFY(compare_->side(0).meshLayer().mesh());
    QVERIFY(!compare_->meshAndWait());
    for (int i = 0; i < 2; ++i) {
      QVERIFY(!compare_->side(i).mesh());
      QVERIFY2(compare_->side(i).error().contains("problem"),
               qPrintable(compare_->side(i).error()));
      QCOMPARE(compare_->side(i).statusText(), compare_->side(i).error());
      QCOMPARE(compare_->table().item(CompareTable::Triangles, i)->text(),
               QStringLiteral("\u2014"));
    }
    QVERIFY(compare_->histogram().series().empty());
    QVERIFY2(notice->text().contains("bowtie.poly"), qPrintable(notice->text()));
    QVERIFY(!window_->document().hasMesh());
    QCOMPARE(window_->document().domain().vertices.size(), vertices);
  }
};

QTEST_MAIN(TestCompareView)
#include "test_compare_view.moc"
