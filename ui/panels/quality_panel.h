#pragma once

#include <vtkNew.h>

#include <QWidget>
#include <vector>

#include "core/geometry/bbox.h"
#include "core/quality/quality_stats.h"
#include "core/quality/triangle_quality.h"
#include "core/refine/mesh_refiner.h"
#include "ui/panels/count_scale.h"
#include "ui/view/view_tool.h"

class QComboBox;
class QLabel;
class QPushButton;
class QSpinBox;
class QTableWidget;
class vtkChartXY;
class vtkContextActor;
class vtkDoubleArray;
class vtkLookupTable;
class vtkPlotBar;
class vtkTable;

namespace fm::ui {

class Document;
class VtkView;

// The Quality dock: a histogram of the chosen metric over the mesh's triangles (a vtkChartXY bar
// plot in its own VtkView, bars coloured like the mesh), the min / mean / max, and the worst
// triangles. Clicking a bar selects its triangles (highlightRequested); clicking a row of the
// worst list selects that triangle and asks the mesh view to zoom to it; the Select Triangles
// tool's box selects the triangles it covers. The selection, its count shown, can be refined
// (Rivara or red-green) as one undo step.
class QualityPanel : public QWidget, private ViewTool {
  Q_OBJECT

 public:
  enum class Range { Data, Full };

  explicit QualityPanel(Document& document, QWidget* parent = nullptr);
  ~QualityPanel() override;

  Metric metric() const { return metric_; }
  void setMetric(Metric metric);
  int bins() const;
  void setBins(int bins);
  Range range() const { return range_; }
  void setRange(Range range);
  int worstCount() const;
  void setWorstCount(int n);
  // The y axis: counts, their square roots (the default) or their logarithms.
  CountScale scale() const { return scale_; }
  void setScale(CountScale scale);
  // The height bin `bin`'s bar is drawn at, in the y axis's units.
  double barHeight(int bin) const;

  const QualityHistogram& histogram() const { return histogram_; }
  const QualitySummary& summary() const { return summary_; }
  const std::vector<double>& values() const { return values_; }
  int selectedBin() const { return selectedBin_; }
  VtkView& chartView() { return *chartView_; }
  QTableWidget& worstTable() { return *worstTable_; }

  // The triangles in a bin (empty for a bin that does not exist).
  const std::vector<int>& trianglesInBin(int bin) const;
  // The bin under a position of the chart view (logical pixels), or -1.
  int binAt(const QPointF& chartPos) const;

  // The selected triangles of the document's mesh (a bar's, a box's, a worst list row's).
  const std::vector<int>& selectedTriangles() const { return selection_; }
  // Selects these triangles (empty clears); `description` goes to the status line.
  void selectTriangles(std::vector<int> triangles, const QString& description);
  // The triangles whose centroids lie in the box; `additive` adds them to the selection.
  void selectTrianglesInBox(const BBox& box, bool additive);
  // The triangle containing the point (none: a click beside the mesh clears, unless additive).
  void selectTriangleAt(const Vec2& point, bool additive);
  RefineMethod refineMethod() const;
  void setRefineMethod(RefineMethod method);

 public slots:
  void selectBin(int bin);  // -1 clears
  void refresh();
  // Refines the selected triangles by the chosen method as one undo step; false (and failed())
  // when there is nothing to refine.
  bool refineSelection();

 signals:
  void metricChanged(fm::Metric metric);
  // The triangles to highlight in the mesh view (empty clears), and a line describing them.
  void highlightRequested(const std::vector<int>& triangles, const QString& description);
  void zoomToTriangleRequested(int triangle);
  void selectionChanged(int count);
  void status(const QString& text);
  void failed(const QString& title, const QString& message);

 private:
  // ViewTool on the chart view.
  void mousePress(const ViewMouseEvent& e) override;
  void mouseMove(const ViewMouseEvent& e) override;
  QCursor cursor() const override { return Qt::PointingHandCursor; }

  void recompute();
  void updateChart();
  void updateWorstList();
  void updateSummary();
  QString binDescription(int bin) const;
  void showSelection(const QString& description);

  Document& document_;
  Metric metric_ = Metric::RadiusRatio;
  Range range_ = Range::Data;
  CountScale scale_ = CountScale::SquareRoot;
  std::vector<double> values_;
  QualityHistogram histogram_;
  QualitySummary summary_;
  int selectedBin_ = -1;
  std::vector<int> selection_;  // sorted, no repeats

  QComboBox* metricBox_;
  QSpinBox* binsBox_;
  QComboBox* rangeBox_;
  QComboBox* scaleBox_;
  QLabel* summaryLabel_;
  VtkView* chartView_;
  QLabel* selectionLabel_;
  QPushButton* clearSelection_;
  QComboBox* refineMethodBox_;
  QPushButton* refineButton_;
  QSpinBox* worstBox_;
  QTableWidget* worstTable_;

  vtkNew<vtkContextActor> chartActor_;
  vtkNew<vtkChartXY> chart_;
  vtkNew<vtkTable> table_;
  vtkNew<vtkDoubleArray> binCentres_;
  vtkNew<vtkDoubleArray> counts_;  // the bars' heights: the counts in the y scale
  vtkNew<vtkDoubleArray> barColours_;
  vtkNew<vtkLookupTable> lookupTable_;
  vtkPlotBar* bars_ = nullptr;
};

}  // namespace fm::ui
