#include "ui/panels/quality_panel.h"

#include <vtkAxis.h>
#include <vtkBrush.h>
#include <vtkChartXY.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkDoubleArray.h>
#include <vtkLookupTable.h>
#include <vtkPen.h>
#include <vtkPlotBar.h>
#include <vtkRenderer.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QTableWidget>
#include <QToolTip>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/geometry/predicates.h"
#include "core/refine/refine_marks.h"
#include "ui/document/document.h"
#include "ui/document/refine_selection.h"
#include "ui/style/colours.h"
#include "ui/style/quality_colours.h"
#include "ui/view/vtk_helpers.h"
#include "ui/view/vtk_view.h"

namespace fm::ui {

namespace {

constexpr int kDefaultBins = 20;
constexpr int kDefaultWorst = 20;

// The n worst triangles: lowest values first when higher is better, highest first otherwise;
// NaN (degenerate) first of all.
std::vector<int> worstTriangles(const std::vector<double>& values, Metric metric, int n) {
  std::vector<int> ids(values.size());
  for (size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<int>(i);
  const bool higher = higherIsBetter(metric);
  auto key = [&](int t) {
    const double v = values[static_cast<size_t>(t)];
    if (std::isnan(v)) return -std::numeric_limits<double>::infinity();
    return higher ? v : -v;
  };
  const size_t k = std::min(values.size(), static_cast<size_t>(std::max(0, n)));
  std::partial_sort(ids.begin(), ids.begin() + static_cast<std::ptrdiff_t>(k), ids.end(),
                    [&](int a, int b) { return key(a) < key(b) || (key(a) == key(b) && a < b); });
  ids.resize(k);
  return ids;
}

QString formatValue(double v, Metric metric) {
  if (std::isnan(v)) return QStringLiteral("NaN");
  const bool angle = metric == Metric::MinAngle || metric == Metric::MaxAngle;
  return QString::number(v, 'f', angle ? 2 : 4);
}

void styleAxis(vtkAxis* axis, const QString& title) {
  axis->SetTitle(title.toUtf8().constData());
  for (vtkTextProperty* t : {axis->GetTitleProperties(), axis->GetLabelProperties()}) {
    setColour(t, colours::kText);
    t->ShadowOff();
    t->SetFontSize(11);
    useUnicodeFont(t);
  }
  axis->GetTitleProperties()->BoldOn();
  useUnicodeFont(axis->GetTitleProperties());
  axis->GetPen()->SetColorF(0.55, 0.6, 0.66);
  axis->GetGridPen()->SetColorF(0.9, 0.92, 0.94);
}

}  // namespace

QualityPanel::QualityPanel(Document& document, QWidget* parent)
    : QWidget(parent), document_(document) {
  metricBox_ = new QComboBox;
  for (Metric m : kShownMetrics) metricBox_->addItem(metricLabel(m), static_cast<int>(m));
  metricBox_->setToolTip(tr("The quality measure to plot and to colour the mesh by"));
  binsBox_ = new QSpinBox;
  binsBox_->setRange(2, 200);
  binsBox_->setValue(kDefaultBins);
  binsBox_->setToolTip(tr("Number of histogram bins"));
  rangeBox_ = new QComboBox;
  rangeBox_->addItem(tr("Data"));
  rangeBox_->addItem(tr("Full"));
  rangeBox_->setToolTip(tr("Bins over the values found, or over the metric's whole scale"));
  scaleBox_ = new QComboBox;
  scaleBox_->setObjectName("histogramScaleBox");
  for (CountScale c : {CountScale::Linear, CountScale::SquareRoot, CountScale::Log})
    scaleBox_->addItem(countScaleLabel(c), static_cast<int>(c));
  scaleBox_->setCurrentIndex(scaleBox_->findData(static_cast<int>(scale_)));
  scaleBox_->setToolTip(
      tr("The bars' heights: the counts, their square roots or their logarithms (a few poor "
         "triangles stay in sight beside thousands of good ones)"));

  summaryLabel_ = new QLabel;
  summaryLabel_->setObjectName("summaryLabel");
  summaryLabel_->setWordWrap(true);
  summaryLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  chartView_ = new VtkView;
  chartView_->setObjectName("histogramView");
  chartView_->setCameraInteraction(false);
  chartView_->setMinimumHeight(190);
  chartView_->setToolTip(QString());
  chartView_->renderer()->GradientBackgroundOff();
  chartView_->renderer()->SetBackground(1, 1, 1);
  chartView_->renderer()->UseFXAAOff();
  chartView_->setTool(this);

  selectionLabel_ = new QLabel(tr("Click a bar to highlight its triangles."));
  selectionLabel_->setObjectName("triangleSelectionLabel");
  selectionLabel_->setWordWrap(true);
  clearSelection_ = new QPushButton(tr("Clear"));
  clearSelection_->setToolTip(tr("Remove the highlight (Esc in the view)"));
  clearSelection_->setEnabled(false);
  refineMethodBox_ = new QComboBox;
  refineMethodBox_->setObjectName("refineMethodBox");
  refineMethodBox_->addItem(tr("Rivara"), static_cast<int>(RefineMethod::Rivara));
  refineMethodBox_->addItem(tr("Red\u2013green"), static_cast<int>(RefineMethod::RedGreen));
  refineMethodBox_->setToolTip(
      tr("Rivara: bisect each selected triangle from its longest edge, and its neighbours until "
         "the mesh conforms. Red\u2013green: split each into four by its edges' midpoints, "
         "neighbours in two. Either keeps the smallest angle at least half the mesh's."));
  refineButton_ = new QPushButton(tr("Refine"));
  refineButton_->setObjectName("refineButton");
  refineButton_->setToolTip(tr("Refine the selected triangles (one undo step)"));
  refineButton_->setEnabled(false);

  worstBox_ = new QSpinBox;
  worstBox_->setRange(1, 1000);
  worstBox_->setValue(kDefaultWorst);
  worstBox_->setToolTip(tr("How many of the worst triangles to list"));
  worstTable_ = new QTableWidget(0, 2);
  worstTable_->setObjectName("worstTable");
  worstTable_->setHorizontalHeaderLabels({tr("Triangle"), metricLabel(metric_)});
  worstTable_->horizontalHeader()->setStretchLastSection(true);
  worstTable_->verticalHeader()->setVisible(false);
  // Compact rows, so a dock of ordinary height lists a dozen of them.
  worstTable_->verticalHeader()->setDefaultSectionSize(worstTable_->fontMetrics().height() + 4);
  worstTable_->setSelectionBehavior(QAbstractItemView::SelectRows);
  worstTable_->setSelectionMode(QAbstractItemView::SingleSelection);
  worstTable_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  worstTable_->setAlternatingRowColors(true);
  worstTable_->setToolTip(tr("Click a triangle to zoom to it"));

  // Two rows, so the dock fits the narrow column of a small window.
  auto* controls = new QHBoxLayout;
  controls->addWidget(metricBox_, 1);
  auto* binning = new QHBoxLayout;
  binning->addWidget(new QLabel(tr("Bins")));
  binning->addWidget(binsBox_);
  binning->addWidget(rangeBox_);
  binning->addWidget(scaleBox_);
  binning->addStretch(1);
  auto* selectionRow = new QHBoxLayout;
  selectionRow->addWidget(selectionLabel_, 1);
  selectionRow->addWidget(clearSelection_);
  auto* refineRow = new QHBoxLayout;
  refineRow->addWidget(new QLabel(tr("Refine by")));
  refineRow->addWidget(refineMethodBox_, 1);
  refineRow->addWidget(refineButton_);
  auto* worstRow = new QHBoxLayout;
  worstRow->addWidget(new QLabel(tr("Worst triangles")), 1);
  worstRow->addWidget(worstBox_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(controls);
  layout->addLayout(binning);
  layout->addWidget(summaryLabel_);
  layout->addWidget(chartView_, 3);
  layout->addLayout(selectionRow);
  layout->addLayout(refineRow);
  layout->addLayout(worstRow);
  layout->addWidget(worstTable_, 2);

  // The chart: one bar per bin, coloured by the bin's centre on the mesh's colour scale; the
  // selected bin's colour value is NaN, which the table maps to the highlight colour.
  binCentres_->SetName("bin");
  counts_->SetName("count");
  barColours_->SetName("colour");
  table_->AddColumn(binCentres_);
  table_->AddColumn(counts_);
  table_->AddColumn(barColours_);
  chart_->SetShowLegend(false);
  chart_->SetAutoAxes(false);
  chart_->SetHiddenAxisBorder(4);
  chart_->GetBackgroundBrush()->SetColorF(1, 1, 1, 0);
  bars_ = vtkPlotBar::SafeDownCast(chart_->AddPlot(vtkChart::BAR));
  bars_->SetLookupTable(lookupTable_);
  bars_->ScalarVisibilityOn();
  bars_->GetPen()->SetColorF(0.4, 0.45, 0.5);
  bars_->GetPen()->SetWidth(0.5);
  styleAxis(chart_->GetAxis(vtkAxis::BOTTOM), metricLabel(metric_));
  styleAxis(chart_->GetAxis(vtkAxis::LEFT), tr("Triangles"));
  chart_->GetAxis(vtkAxis::BOTTOM)->SetBehavior(vtkAxis::FIXED);
  chart_->GetAxis(vtkAxis::LEFT)->SetBehavior(vtkAxis::FIXED);
  chart_->GetAxis(vtkAxis::LEFT)->SetNotation(vtkAxis::FIXED_NOTATION);
  chart_->GetAxis(vtkAxis::LEFT)->SetPrecision(0);
  chart_->GetAxis(vtkAxis::TOP)->SetVisible(false);
  chart_->GetAxis(vtkAxis::RIGHT)->SetVisible(false);
  chartActor_->GetScene()->AddItem(chart_);
  chartView_->renderer()->AddActor(chartActor_);

  connect(metricBox_, &QComboBox::currentIndexChanged, this,
          [this] { setMetric(static_cast<Metric>(metricBox_->currentData().toInt())); });
  connect(binsBox_, &QSpinBox::valueChanged, this, [this] { refresh(); });
  connect(rangeBox_, &QComboBox::currentIndexChanged, this,
          [this](int i) { setRange(i == 0 ? Range::Data : Range::Full); });
  connect(scaleBox_, &QComboBox::currentIndexChanged, this,
          [this] { setScale(static_cast<CountScale>(scaleBox_->currentData().toInt())); });
  connect(worstBox_, &QSpinBox::valueChanged, this, [this] { updateWorstList(); });
  connect(clearSelection_, &QPushButton::clicked, this, [this] { selectBin(-1); });
  connect(refineButton_, &QPushButton::clicked, this, &QualityPanel::refineSelection);
  connect(worstTable_, &QTableWidget::cellClicked, this, [this](int row, int) {
    QTableWidgetItem* item = worstTable_->item(row, 0);
    if (!item) return;
    // One selection at a time: the triangle replaces the bar's.
    const int t = item->data(Qt::UserRole).toInt();
    selectTriangles({t}, QString());
    emit zoomToTriangleRequested(t);
  });
  connect(&document_, &Document::meshChanged, this, &QualityPanel::refresh);
  refresh();
}

QualityPanel::~QualityPanel() = default;

int QualityPanel::bins() const {
  return binsBox_->value();
}
void QualityPanel::setBins(int bins) {
  binsBox_->setValue(bins);
}
int QualityPanel::worstCount() const {
  return worstBox_->value();
}
void QualityPanel::setWorstCount(int n) {
  worstBox_->setValue(n);
}

void QualityPanel::setMetric(Metric metric) {
  if (metric != metric_) {
    metric_ = metric;
    const int index = metricBox_->findData(static_cast<int>(metric));
    if (index >= 0 && index != metricBox_->currentIndex()) metricBox_->setCurrentIndex(index);
    styleAxis(chart_->GetAxis(vtkAxis::BOTTOM), metricLabel(metric_));
    worstTable_->setHorizontalHeaderLabels({tr("Triangle"), metricLabel(metric_)});
    refresh();
    emit metricChanged(metric_);
  }
}

void QualityPanel::setRange(Range range) {
  if (range == range_) return;
  range_ = range;
  rangeBox_->setCurrentIndex(range == Range::Data ? 0 : 1);
  refresh();
}

void QualityPanel::refresh() {
  const bool hadSelection = selectedBin_ >= 0 || !selection_.empty();
  selectedBin_ = -1;
  selection_.clear();
  recompute();
  updateChart();
  updateSummary();
  updateWorstList();
  showSelection(QString());
  if (hadSelection) {
    emit highlightRequested({}, QString());
    emit selectionChanged(0);
  }
}

void QualityPanel::recompute() {
  values_.clear();
  if (document_.hasMesh()) values_ = qualityValues(*document_.mesh(), metric_);
  summary_ = summarizeQuality(values_, defaultThreshold(metric_));
  std::pair<double, double> range = metricRange(metric_);
  if (range_ == Range::Data && summary_.count > 0) {
    range = {summary_.min, summary_.max};
    // A mesh of identical triangles still gets a bin of some width.
    if (!(range.second > range.first)) {
      const double pad = std::max(1e-9, 1e-6 * std::abs(range.first));
      range = {range.first - pad, range.second + pad};
    }
  }
  histogram_ = qualityHistogram(values_, metric_, bins(), range);
}

void QualityPanel::setScale(CountScale scale) {
  const QSignalBlocker block(scaleBox_);
  scaleBox_->setCurrentIndex(scaleBox_->findData(static_cast<int>(scale)));
  if (scale == scale_) return;
  scale_ = scale;
  updateChart();
}

double QualityPanel::barHeight(int bin) const {
  return bin >= 0 && bin < counts_->GetNumberOfValues() ? counts_->GetValue(bin) : 0.0;
}

const std::vector<int>& QualityPanel::trianglesInBin(int bin) const {
  static const std::vector<int> none;
  if (bin < 0 || bin >= histogram_.bins()) return none;
  return histogram_.triangles[static_cast<size_t>(bin)];
}

void QualityPanel::updateChart() {
  const int n = histogram_.bins();
  binCentres_->SetNumberOfValues(n);
  counts_->SetNumberOfValues(n);
  barColours_->SetNumberOfValues(n);
  int maxCount = 0;
  for (int b = 0; b < n; ++b) {
    const double centre = histogram_.binStart(b) + 0.5 * histogram_.binWidth();
    binCentres_->SetValue(b, centre);
    counts_->SetValue(b, scaledCount(histogram_.counts[static_cast<size_t>(b)], scale_));
    barColours_->SetValue(b, b == selectedBin_ ? std::numeric_limits<double>::quiet_NaN() : centre);
    maxCount = std::max(maxCount, histogram_.counts[static_cast<size_t>(b)]);
  }
  table_->Modified();
  fillQualityLookupTable(lookupTable_, metric_);
  bars_->SetInputData(table_, "bin", "count");
  bars_->SelectColorArray("colour");
  bars_->SetWidth(static_cast<float>(histogram_.binWidth() * 0.92));
  bars_->Modified();
  vtkAxis* x = chart_->GetAxis(vtkAxis::BOTTOM);
  x->SetRange(histogram_.lo, histogram_.hi);
  vtkAxis* y = chart_->GetAxis(vtkAxis::LEFT);
  const double top = std::max(5, maxCount);
  y->SetRange(0, 1.08 * scaledCount(top, scale_));
  // A scaled axis is labelled with the counts at round values.
  vtkNew<vtkDoubleArray> ticks;
  vtkNew<vtkStringArray> labels;
  if (scale_ != CountScale::Linear)
    for (double count : countTicks(top, scale_)) {
      ticks->InsertNextValue(scaledCount(count, scale_));
      labels->InsertNextValue(QLocale().toString(count, 'f', 0).toStdString());
    }
  if (scale_ == CountScale::Linear)
    y->SetCustomTickPositions(nullptr);
  else
    y->SetCustomTickPositions(ticks, labels);
  y->SetTitle((scale_ == CountScale::Linear       ? tr("Triangles")
               : scale_ == CountScale::SquareRoot ? tr("Triangles (\u221a scale)")
                                                  : tr("Triangles (log scale)"))
                  .toUtf8()
                  .constData());
  chart_->RecalculateBounds();
  chartView_->requestRender();
}

void QualityPanel::updateSummary() {
  const QLocale locale;
  if (summary_.count == 0) {
    summaryLabel_->setText(tr("No mesh."));
    return;
  }
  QString text = tr("min <b>%1</b> \u00b7 mean <b>%2</b> \u00b7 max <b>%3</b> \u00b7 %4 triangles")
                     .arg(formatValue(summary_.min, metric_), formatValue(summary_.mean, metric_),
                          formatValue(summary_.max, metric_),
                          locale.toString(static_cast<qlonglong>(values_.size())));
  const int poor = summary_.worse(metric_);
  text += tr("<br>%1 poor (%2 %3)")
              .arg(locale.toString(poor), higherIsBetter(metric_) ? "&lt;" : "&gt;",
                   formatValue(summary_.threshold, metric_));
  const int outside = histogram_.below + histogram_.above;
  if (outside > 0) text += tr(" \u00b7 %1 outside the scale").arg(locale.toString(outside));
  if (histogram_.undefined > 0)
    text += tr(" \u00b7 %1 degenerate").arg(locale.toString(histogram_.undefined));
  summaryLabel_->setText(text);
}

void QualityPanel::updateWorstList() {
  const std::vector<int> worst = worstTriangles(values_, metric_, worstCount());
  worstTable_->setRowCount(static_cast<int>(worst.size()));
  for (int row = 0; row < static_cast<int>(worst.size()); ++row) {
    const int t = worst[static_cast<size_t>(row)];
    auto* id = new QTableWidgetItem(QString::number(t));
    id->setData(Qt::UserRole, t);
    auto* value = new QTableWidgetItem(formatValue(values_[static_cast<size_t>(t)], metric_));
    value->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    worstTable_->setItem(row, 0, id);
    worstTable_->setItem(row, 1, value);
  }
}

QString QualityPanel::binDescription(int bin) const {
  const QLocale locale;
  const bool last = bin + 1 == histogram_.bins();
  const double end = last ? histogram_.hi : histogram_.binStart(bin + 1);
  return tr("%1 in [%2, %3%4: %5 triangles")
      .arg(metricLabel(metric_), formatValue(histogram_.binStart(bin), metric_),
           formatValue(end, metric_), last ? "]" : ")",
           locale.toString(histogram_.counts[static_cast<size_t>(bin)]));
}

void QualityPanel::selectBin(int bin) {
  if (bin >= histogram_.bins()) bin = -1;
  selectedBin_ = bin;
  updateChart();
  if (bin < 0) {
    selection_.clear();
    showSelection(QString());
    emit highlightRequested({}, QString());
    emit selectionChanged(0);
    return;
  }
  selection_ = trianglesInBin(bin);
  std::sort(selection_.begin(), selection_.end());
  const QString text = binDescription(bin);
  showSelection(text);
  emit highlightRequested(selection_, text);
  emit selectionChanged(static_cast<int>(selection_.size()));
}

void QualityPanel::selectTriangles(std::vector<int> triangles, const QString& description) {
  std::sort(triangles.begin(), triangles.end());
  triangles.erase(std::unique(triangles.begin(), triangles.end()), triangles.end());
  const int n = document_.hasMesh() ? document_.mesh()->numTriangles() : 0;
  std::erase_if(triangles, [n](int t) { return t < 0 || t >= n; });
  if (selectedBin_ >= 0) {
    selectedBin_ = -1;
    updateChart();
  }
  selection_ = std::move(triangles);
  const QString text =
      selection_.empty() || !description.isEmpty()
          ? description
          : (selection_.size() == 1
                 ? tr("1 triangle selected")
                 : tr("%1 triangles selected").arg(static_cast<qlonglong>(selection_.size())));
  showSelection(text);
  emit highlightRequested(selection_, text);
  emit selectionChanged(static_cast<int>(selection_.size()));
}

void QualityPanel::selectTrianglesInBox(const BBox& box, bool additive) {
  if (!document_.hasMesh()) return;
  const std::vector<char> marks = marksInBox(*document_.mesh(), box);
  std::vector<int> triangles = additive ? selection_ : std::vector<int>{};
  for (size_t t = 0; t < marks.size(); ++t)
    if (marks[t]) triangles.push_back(static_cast<int>(t));
  selectTriangles(std::move(triangles), QString());
}

void QualityPanel::selectTriangleAt(const Vec2& point, bool additive) {
  if (!document_.hasMesh()) return;
  const TriMesh& mesh = *document_.mesh();
  std::vector<int> triangles = additive ? selection_ : std::vector<int>{};
  for (int t = 0; t < mesh.numTriangles(); ++t) {
    const Triangle& c = mesh.triangle(t);
    const Vec2 &a = mesh.point(c[0]), &b = mesh.point(c[1]), &d = mesh.point(c[2]);
    if (orient2dSign(a, b, point) >= 0 && orient2dSign(b, d, point) >= 0 &&
        orient2dSign(d, a, point) >= 0) {
      // Ctrl/Shift+click on a selected triangle takes it out again.
      const auto it = std::find(triangles.begin(), triangles.end(), t);
      if (additive && it != triangles.end())
        triangles.erase(it);
      else
        triangles.push_back(t);
      break;
    }
  }
  selectTriangles(std::move(triangles), QString());
}

void QualityPanel::showSelection(const QString& description) {
  const QLocale locale;
  const int n = static_cast<int>(selection_.size());
  clearSelection_->setEnabled(n > 0);
  refineButton_->setEnabled(n > 0);
  if (n == 0) {
    selectionLabel_->setText(document_.hasMesh()
                                 ? tr("Click a bar, or box-select with the Select Triangles tool "
                                      "(T), to select triangles.")
                                 : tr("Mesh the domain to see its quality."));
    return;
  }
  const QString count = tr("<b>%1</b> selected").arg(locale.toString(static_cast<qlonglong>(n)));
  selectionLabel_->setText(description.isEmpty() || selectedBin_ < 0
                               ? count
                               : count + QStringLiteral(": ") + description.toHtmlEscaped());
}

RefineMethod QualityPanel::refineMethod() const {
  return static_cast<RefineMethod>(refineMethodBox_->currentData().toInt());
}

void QualityPanel::setRefineMethod(RefineMethod method) {
  refineMethodBox_->setCurrentIndex(refineMethodBox_->findData(static_cast<int>(method)));
}

bool QualityPanel::refineSelection() {
  const std::vector<int> triangles = selection_;
  RefineReport report;
  const QString error = refineDocumentTriangles(document_, triangles, refineMethod(), &report);
  if (!error.isEmpty()) {
    emit failed(tr("Cannot refine"), error);
    return false;
  }
  const QLocale locale;
  emit status(tr("Refined %1 selected triangles: %2 split, %3 vertices added, %4 \u2192 %5 "
                 "triangles.")
                  .arg(locale.toString(report.marked), locale.toString(report.split),
                       locale.toString(report.addedVertices),
                       locale.toString(report.trianglesBefore),
                       locale.toString(report.trianglesAfter)));
  return true;
}

int QualityPanel::binAt(const QPointF& pos) const {
  if (histogram_.bins() == 0 || values_.empty()) return -1;
  vtkAxis* x = chart_->GetAxis(vtkAxis::BOTTOM);
  vtkAxis* y = chart_->GetAxis(vtkAxis::LEFT);
  const double dpr = chartView_->devicePixelRatioF();
  // Scene coordinates are device pixels from the bottom left.
  const double sx = pos.x() * dpr;
  const double sy = (chartView_->height() - pos.y()) * dpr;
  const float* x1 = x->GetPoint1();
  const float* x2 = x->GetPoint2();
  const float* y1 = y->GetPoint1();
  const float* y2 = y->GetPoint2();
  if (!(x2[0] > x1[0]) || sx < x1[0] || sx > x2[0] || sy < y1[1] || sy > y2[1]) return -1;
  const double value =
      x->GetMinimum() + (sx - x1[0]) / (x2[0] - x1[0]) * (x->GetMaximum() - x->GetMinimum());
  const double width = histogram_.binWidth();
  if (!(width > 0)) return -1;
  const int bin = static_cast<int>(std::floor((value - histogram_.lo) / width));
  return bin >= 0 && bin < histogram_.bins() ? bin : -1;
}

void QualityPanel::mousePress(const ViewMouseEvent& e) {
  const int bin = binAt(e.pos);
  selectBin(bin == selectedBin_ ? -1 : bin);
}

void QualityPanel::mouseMove(const ViewMouseEvent& e) {
  const int bin = binAt(e.pos);
  if (bin < 0) {
    QToolTip::hideText();
    return;
  }
  QToolTip::showText(chartView_->mapToGlobal(e.pos.toPoint()) + QPoint(12, 12), binDescription(bin),
                     chartView_);
}

}  // namespace fm::ui
