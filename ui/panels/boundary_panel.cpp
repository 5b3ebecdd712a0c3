#include "ui/panels/boundary_panel.h"

#include <QAction>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QRadioButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QToolButton>
#include <QVBoxLayout>
#include <cmath>

#include "core/domain/simplify.h"
#include "ui/document/document.h"
#include "ui/editor/boundary_editor.h"

namespace fm::ui {

namespace {

// Resampling keeps the points where the boundary turns by more than this.
constexpr double kDefaultCornerAngle = 20.0;
// Until the user sets it, the simplification's tolerance is this share of the domain's diagonal.
constexpr double kDefaultToleranceShare = 0.002;

QDoubleSpinBox* lengthBox(double value) {
  auto* box = new QDoubleSpinBox;
  box->setDecimals(5);
  box->setRange(0.0, 1e6);
  box->setSingleStep(0.01);
  box->setValue(value);
  return box;
}

}  // namespace

BoundaryPanel::BoundaryPanel(Document& document, BoundaryEditor& editor, QAction* snapAction,
                             QWidget* parent)
    : QWidget(parent), document_(document), editor_(editor) {
  summary_ = new QLabel;
  summary_->setWordWrap(true);

  targetSize_ = lengthBox(0.05);
  targetSize_->setToolTip(tr("Desired element size near the selected vertices"));
  setTargetSize_ = new QPushButton(tr("Set"));
  setTargetSize_->setToolTip(tr("Give the selected vertices this target size"));
  clearTargetSize_ = new QPushButton(tr("Clear"));
  clearTargetSize_->setToolTip(tr("Remove the selected vertices' target sizes"));
  auto* sizeRow = new QHBoxLayout;
  sizeRow->addWidget(targetSize_, 1);
  sizeRow->addWidget(setTargetSize_);
  sizeRow->addWidget(clearTargetSize_);

  marker_ = new QSpinBox;
  marker_->setRange(-1000000, 1000000);
  marker_->setToolTip(tr("Boundary marker of the selected segments (as in Triangle's files)"));
  setMarker_ = new QPushButton(tr("Set"));
  setMarker_->setToolTip(tr("Give the selected segments this marker"));
  auto* markerRow = new QHBoxLayout;
  markerRow->addWidget(marker_, 1);
  markerRow->addWidget(setMarker_);

  auto* selection = new QGroupBox(tr("Selection"));
  auto* selectionForm = new QFormLayout(selection);
  selectionForm->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  selectionForm->addRow(summary_);
  selectionForm->addRow(tr("Target size"), sizeRow);
  selectionForm->addRow(tr("Marker"), markerRow);

  spacing_ = lengthBox(0.05);
  spacing_->setToolTip(tr("Largest distance between consecutive vertices after resampling"));
  corner_ = new QDoubleSpinBox;
  corner_->setRange(0.0, 180.0);
  corner_->setDecimals(1);
  corner_->setSuffix(QStringLiteral("\u00b0"));
  corner_->setValue(kDefaultCornerAngle);
  corner_->setToolTip(tr("Vertices where the boundary turns by more than this are kept"));
  resample_ = new QPushButton(QIcon(":/icons/resample.svg"), tr("Resample selected loops"));
  resample_->setToolTip(tr("Respace the vertices of the loops or chains the selection touches"));
  auto* resample = new QGroupBox(tr("Resample"));
  auto* resampleForm = new QFormLayout(resample);
  resampleForm->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  resampleForm->addRow(tr("Spacing"), spacing_);
  resampleForm->addRow(tr("Keep corners over"), corner_);
  resampleForm->addRow(resample_);

  tolerance_ = lengthBox(0.001);
  tolerance_->setObjectName("simplifyToleranceBox");
  tolerance_->setMinimum(1e-9);
  tolerance_->setDecimals(6);
  tolerance_->setToolTip(
      tr("The largest distance a removed vertex may lie from the segment that replaces it (at "
         "first 0.2% of the domain's diagonal)"));
  keepAngle_ = new QDoubleSpinBox;
  keepAngle_->setObjectName("simplifyKeepAngleBox");
  keepAngle_->setRange(0.0, 180.0);
  keepAngle_->setDecimals(1);
  keepAngle_->setSuffix(QStringLiteral("\u00b0"));
  keepAngle_->setSpecialValueText(tr("None"));
  keepAngle_->setToolTip(
      tr("Keep every corner sharper than this (the smaller angle between its two segments), "
         "however close it lies to its neighbours' chord"));
  selectedLoops_ = new QRadioButton(tr("Selected loops"));
  selectedLoops_->setObjectName("simplifySelectedLoops");
  selectedLoops_->setToolTip(tr("Only the loops and chains the selection touches"));
  allLoops_ = new QRadioButton(tr("All loops"));
  allLoops_->setObjectName("simplifyAllLoops");
  allLoops_->setToolTip(tr("Every loop and chain of segments"));
  allLoops_->setChecked(true);
  auto* scopeRow = new QHBoxLayout;
  scopeRow->addWidget(selectedLoops_);
  scopeRow->addWidget(allLoops_);
  scopeRow->addStretch(1);
  simplify_ = new QPushButton(tr("Simplify"));
  simplify_->setObjectName("simplifyButton");
  simplify_->setToolTip(
      tr("Remove the vertices that lie within the tolerance of their neighbours' chord "
         "(Douglas\u2013Peucker; the loops never cross). One undo step"));
  simplifyReport_ = new QLabel;
  simplifyReport_->setObjectName("simplifyReport");
  simplifyReport_->setWordWrap(true);
  simplifyReport_->hide();
  auto* simplifyBox = new QGroupBox(tr("Simplify"));
  auto* simplifyForm = new QFormLayout(simplifyBox);
  simplifyForm->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  simplifyForm->addRow(tr("Tolerance"), tolerance_);
  simplifyForm->addRow(tr("Keep corners under"), keepAngle_);
  simplifyForm->addRow(scopeRow);
  simplifyForm->addRow(simplify_);
  simplifyForm->addRow(simplifyReport_);

  auto* snap = new QToolButton;
  snap->setDefaultAction(snapAction);
  snap->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  gridSpacing_ = lengthBox(editor_.gridSpacing());
  gridSpacing_->setMinimum(1e-6);
  gridSpacing_->setToolTip(tr("Grid spacing"));
  auto* grid = new QGroupBox(tr("Grid"));
  auto* gridForm = new QFormLayout(grid);
  gridForm->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  gridForm->addRow(snap);
  gridForm->addRow(tr("Spacing"), gridSpacing_);

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(selection);
  layout->addWidget(resample);
  layout->addWidget(simplifyBox);
  layout->addWidget(grid);
  layout->addStretch(1);

  connect(setTargetSize_, &QPushButton::clicked, this,
          [this] { editor_.setTargetSizeOfSelection(targetSize_->value()); });
  connect(clearTargetSize_, &QPushButton::clicked, this,
          [this] { editor_.setTargetSizeOfSelection(0.0); });
  connect(setMarker_, &QPushButton::clicked, this,
          [this] { editor_.setMarkerOfSelection(marker_->value()); });
  connect(resample_, &QPushButton::clicked, this,
          [this] { emit resampleRequested(spacing_->value(), corner_->value()); });
  connect(simplify_, &QPushButton::clicked, this, &BoundaryPanel::simplify);
  connect(tolerance_, &QDoubleSpinBox::valueChanged, this, [this] { toleranceEdited_ = true; });
  connect(&document_, &Document::domainChanged, this, [this] {
    simplifyReport_->hide();
    suggestTolerance();
  });
  connect(gridSpacing_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
    editor_.setGridSpacing(v);
    emit gridSpacingChanged(v);
  });
  connect(&editor_, &BoundaryEditor::selectionChanged, this, &BoundaryPanel::updateFromSelection);
  connect(&document_, &Document::domainChanged, this, &BoundaryPanel::updateFromSelection);
  connect(&document_, &Document::targetSizesChanged, this, &BoundaryPanel::updateFromSelection);
  updateFromSelection();
  suggestTolerance();
}

void BoundaryPanel::suggestTolerance() {
  const double diagonal = document_.domain().bounds().diagonal();
  if (toleranceEdited_ || !(diagonal > 0) || !std::isfinite(diagonal)) return;
  const QSignalBlocker block(tolerance_);
  tolerance_->setValue(kDefaultToleranceShare * diagonal);
}

bool BoundaryPanel::simplify() {
  const size_t before = document_.domain().vertices.size();
  SimplifyResult result;
  const QString error = editor_.simplifyChains(tolerance_->value(), keepAngle_->value(),
                                               selectedLoops_->isChecked(), &result);
  if (!error.isEmpty()) {
    simplifyReport_->hide();
    emit failed(tr("Cannot simplify"), error);
    return false;
  }
  QString text =
      result.simplifiedChains == 1
          ? tr("Removed %1 of %2 vertices from 1 loop").arg(result.removedVertices).arg(before)
          : tr("Removed %1 of %2 vertices from %3 loops")
                .arg(result.removedVertices)
                .arg(before)
                .arg(result.simplifiedChains);
  if (result.restoredForCrossings > 0)
    text += tr("; %1 kept so that no segments cross").arg(result.restoredForCrossings);
  text += QLatin1Char('.');
  // After the edit, whose domainChanged hid the last report.
  simplifyReport_->setText(text);
  simplifyReport_->show();
  emit status(text);
  return true;
}

void BoundaryPanel::setGridSpacing(double spacing) {
  if (spacing > 0) gridSpacing_->setValue(spacing);
  editor_.setGridSpacing(gridSpacing_->value());
  emit gridSpacingChanged(gridSpacing_->value());
}

double BoundaryPanel::resampleSpacing() const {
  return spacing_->value();
}
double BoundaryPanel::cornerAngle() const {
  return corner_->value();
}

void BoundaryPanel::updateFromSelection() {
  const DomainSelection& s = editor_.selection();
  const Domain& d = document_.domain();
  QStringList parts;
  auto count = [](size_t n, const QString& one, const QString& many) {
    return QStringLiteral("%1 %2").arg(n).arg(n == 1 ? one : many);
  };
  if (!s.vertices.empty()) parts << count(s.vertices.size(), tr("vertex"), tr("vertices"));
  if (!s.segments.empty()) parts << count(s.segments.size(), tr("segment"), tr("segments"));
  if (!s.holes.empty()) parts << count(s.holes.size(), tr("hole point"), tr("hole points"));
  summary_->setText(parts.isEmpty() ? tr("Nothing selected. Click or box-select with the Select "
                                         "tool (S).")
                                    : parts.join(QStringLiteral(", ")));
  const std::vector<int> vertices = editor_.selectedVertexIds();
  setTargetSize_->setEnabled(!vertices.empty());
  clearTargetSize_->setEnabled(!vertices.empty());
  setMarker_->setEnabled(!s.segments.empty());
  resample_->setEnabled(!s.vertices.empty() || !s.segments.empty());
  // "Selected loops" with nothing selected is refused with a message, not a dead button.
  simplify_->setEnabled(!d.segments.empty());
  // Show the selection's common values, so "Set" starts from what is there.
  if (!vertices.empty()) {
    const double first = d.vertices[static_cast<size_t>(vertices.front())].targetSize;
    bool same = true;
    for (int v : vertices) same = same && d.vertices[static_cast<size_t>(v)].targetSize == first;
    if (same && first > 0) targetSize_->setValue(first);
  }
  if (!s.segments.empty()) {
    const int first = d.segments[static_cast<size_t>(*s.segments.begin())].marker;
    bool same = true;
    for (int seg : s.segments) same = same && d.segments[static_cast<size_t>(seg)].marker == first;
    if (same) marker_->setValue(first);
  }
}

}  // namespace fm::ui
