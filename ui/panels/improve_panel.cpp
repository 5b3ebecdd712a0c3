#include "ui/panels/improve_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QUndoStack>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "core/quality/quality_stats.h"
#include "ui/document/document.h"
#include "ui/document/document_commands.h"
#include "ui/panels/before_after_histogram.h"

namespace fm::ui {

namespace {

constexpr int kHistogramBins = 20;
constexpr int kFrameMilliseconds = 30;
// Run works in slices this long, so the editor stays responsive and Stop works on big meshes.
constexpr int kSliceMilliseconds = 25;

// The bins start a little under the worst radius ratio (of the mesh before the run, so before
// and after share them): a good mesh's few poor triangles get bins of their own.
double histogramStart(const TriMesh& mesh) {
  const std::vector<double> values = qualityValues(mesh, Metric::RadiusRatio);
  double worst = 1.0;
  for (double v : values)
    if (std::isfinite(v)) worst = std::min(worst, v);
  return std::clamp(std::floor(worst * 20.0) / 20.0, 0.0, 0.9);
}

QualityHistogram radiusRatioHistogram(const TriMesh& mesh, double start) {
  return qualityHistogram(qualityValues(mesh, Metric::RadiusRatio), Metric::RadiusRatio,
                          kHistogramBins, std::make_pair(start, 1.0));
}

struct OperationChoice {
  const char* name;  // the core's name of the method or criterion, or "cleanup"
  const char* title;
  const char* tip;
};

const OperationChoice kOperations[] = {
    {"smart", QT_TRANSLATE_NOOP("fm::ui::ImprovePanel", "Smart Laplacian smoothing"),
     QT_TRANSLATE_NOOP("fm::ui::ImprovePanel",
                       "Laplacian moves kept only when the worst incident radius ratio does not "
                       "drop and nothing inverts")},
    {"laplace", QT_TRANSLATE_NOOP("fm::ui::ImprovePanel", "Plain Laplacian smoothing"),
     QT_TRANSLATE_NOOP("fm::ui::ImprovePanel",
                       "Every free vertex to the mean of its neighbours, unconditionally: on a "
                       "non-convex star it inverts triangles")},
    {"weighted", QT_TRANSLATE_NOOP("fm::ui::ImprovePanel", "Area-weighted Laplacian smoothing"),
     QT_TRANSLATE_NOOP("fm::ui::ImprovePanel",
                       "To the centroid of the incidence polygon; moves that would invert are "
                       "refused")},
    {"optimize", QT_TRANSLATE_NOOP("fm::ui::ImprovePanel", "Optimisation-based smoothing"),
     QT_TRANSLATE_NOOP("fm::ui::ImprovePanel",
                       "Each vertex where the worst incident radius ratio is highest (local "
                       "non-smooth ascent)")},
    {"spring", QT_TRANSLATE_NOOP("fm::ui::ImprovePanel", "Spring smoothing"),
     QT_TRANSLATE_NOOP("fm::ui::ImprovePanel",
                       "Massive nodes on damped springs whose rest length is the local edge "
                       "length")},
    {"delaunay", QT_TRANSLATE_NOOP("fm::ui::ImprovePanel", "Delaunay flips"),
     QT_TRANSLATE_NOOP("fm::ui::ImprovePanel",
                       "Lawson's flips until every unconstrained edge passes the exact incircle "
                       "test")},
    {"maxmin", QT_TRANSLATE_NOOP("fm::ui::ImprovePanel", "Max-min angle flips"),
     QT_TRANSLATE_NOOP("fm::ui::ImprovePanel",
                       "Flip where it raises the smaller minimum angle of the two triangles")},
    {"minmax", QT_TRANSLATE_NOOP("fm::ui::ImprovePanel", "Min-max angle flips"),
     QT_TRANSLATE_NOOP("fm::ui::ImprovePanel",
                       "Flip where it lowers the larger maximum angle of the two triangles")},
    {"cleanup", QT_TRANSLATE_NOOP("fm::ui::ImprovePanel", "Cleanup"),
     QT_TRANSLATE_NOOP("fm::ui::ImprovePanel",
                       "Collapse tiny edges, remove valence-3 vertices, balance valences by "
                       "flips")},
};

}  // namespace

struct ImprovePanel::Session {
  std::shared_ptr<const TriMesh> before;
  std::shared_ptr<const Domain> source;
  QualityHistogram beforeHistogram;
  double histogramStart = 0.0;
  std::unique_ptr<Improvement> improvement;
  QString title;
};

ImprovePanel::ImprovePanel(Document& document, QWidget* parent)
    : QWidget(parent), document_(document) {
  operation_ = new QComboBox;
  operation_->setObjectName("improveOperation");
  operation_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  operation_->setMinimumContentsLength(14);
  for (const OperationChoice& c : kOperations) {
    operation_->addItem(tr(c.title), QString(c.name));
    operation_->setItemData(operation_->count() - 1, tr(c.tip), Qt::ToolTipRole);
  }

  iterations_ = new QSpinBox;
  iterations_->setObjectName("improveIterations");
  iterations_->setRange(1, 1000);
  iterations_->setValue(SmoothingOptions{}.iterations);
  iterations_->setToolTip(tr("Sweeps over the movable vertices"));
  boundary_ = new QComboBox;
  boundary_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  boundary_->setMinimumContentsLength(10);
  boundary_->addItem(tr("Fixed"), QString::fromUtf8(boundaryModeName(BoundaryMode::Fixed).data()));
  boundary_->addItem(tr("Slide along straight segments"),
                     QString::fromUtf8(boundaryModeName(BoundaryMode::Slide).data()));
  boundary_->setCurrentIndex(SmoothingOptions{}.boundary == BoundaryMode::Fixed ? 0 : 1);
  boundary_->setToolTip(tr("Boundary vertices stay, or slide along their straight segment"));

  const CleanupOptions cleanupDefaults;
  collapse_ = new QCheckBox(tr("Collapse tiny edges"));
  collapse_->setChecked(cleanupDefaults.collapseTinyEdges);
  tinyEdgeRatio_ = new QDoubleSpinBox;
  tinyEdgeRatio_->setRange(0.01, 0.9);
  tinyEdgeRatio_->setSingleStep(0.05);
  tinyEdgeRatio_->setValue(cleanupDefaults.tinyEdgeRatio);
  tinyEdgeRatio_->setToolTip(
      tr("An edge is tiny below this fraction of the mean edge length around it"));
  valence3_ = new QCheckBox(tr("Remove valence-3 vertices"));
  valence3_->setObjectName("improveValence3");
  valence3_->setChecked(cleanupDefaults.removeValence3);
  balance_ = new QCheckBox(tr("Balance valences by flips"));
  balance_->setChecked(cleanupDefaults.balanceValence);

  stepsPerFrame_ = new QSpinBox;
  stepsPerFrame_->setObjectName("improveStepsPerFrame");
  stepsPerFrame_->setRange(1, 100000);
  stepsPerFrame_->setValue(20);
  stepsPerFrame_->setToolTip(tr("Vertex moves or flips between two frames of the animation"));

  runButton_ = new QPushButton(tr("Run"));
  runButton_->setObjectName("improveRun");
  runButton_->setToolTip(tr("Run the operation to the end: one undoable step"));
  stepButton_ = new QPushButton(tr("Step"));
  stepButton_->setObjectName("improveStep");
  stepButton_->setToolTip(tr("One vertex move or one flip"));
  animateButton_ = new QPushButton(tr("Animate"));
  animateButton_->setObjectName("improveAnimate");
  animateButton_->setToolTip(tr("Step on a timer and show the mesh as it changes"));
  stopButton_ = new QPushButton(tr("Stop"));
  stopButton_->setObjectName("improveStop");
  stopButton_->setToolTip(tr("End the run here; what it did so far is one undoable step"));
  progress_ = new QProgressBar;
  progress_->setRange(0, 1000);
  progress_->setTextVisible(false);
  progress_->setFixedHeight(8);

  histogram_ = new BeforeAfterHistogram;
  histogram_->setObjectName("improveHistogram");
  histogram_->setThreshold(ImproveOptions{}.reportThreshold);
  histogram_->setToolTip(tr("Radius ratio of the triangles before the run and now"));
  report_ = new QWidget;
  report_->setObjectName("improveReport");
  auto* table = new QGridLayout(report_);
  table->setContentsMargins(0, 0, 0, 0);
  table->setVerticalSpacing(1);
  for (int row = 0; row < kReportRows; ++row) {
    measureCells_[static_cast<size_t>(row)] = new QLabel;
    beforeCells_[static_cast<size_t>(row)] = new QLabel;
    afterCells_[static_cast<size_t>(row)] = new QLabel;
    QFont bold = afterCells_[static_cast<size_t>(row)]->font();
    bold.setBold(true);
    afterCells_[static_cast<size_t>(row)]->setFont(bold);
    table->addWidget(measureCells_[static_cast<size_t>(row)], row, 0);
    table->addWidget(beforeCells_[static_cast<size_t>(row)], row, 1, Qt::AlignRight);
    table->addWidget(new QLabel("\u2192"), row, 2);
    table->addWidget(afterCells_[static_cast<size_t>(row)], row, 3, Qt::AlignRight);
  }
  table->setColumnStretch(4, 1);
  counts_ = new QLabel;
  counts_->setObjectName("improveCounts");
  counts_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  form_ = new QFormLayout;
  form_->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  form_->addRow(tr("Operation"), operation_);
  form_->addRow(tr("Iterations"), iterations_);
  form_->addRow(tr("Boundary"), boundary_);
  form_->addRow(QString(), collapse_);
  form_->addRow(tr("Tiny edge below"), tinyEdgeRatio_);
  form_->addRow(QString(), valence3_);
  form_->addRow(QString(), balance_);
  form_->addRow(tr("Steps per frame"), stepsPerFrame_);
  auto* buttons = new QGridLayout;
  buttons->addWidget(runButton_, 0, 0, 1, 3);
  buttons->addWidget(stepButton_, 1, 0);
  buttons->addWidget(animateButton_, 1, 1);
  buttons->addWidget(stopButton_, 1, 2);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form_);
  layout->addLayout(buttons);
  layout->addWidget(progress_);
  layout->addWidget(histogram_, 1);
  layout->addWidget(report_);
  layout->addWidget(counts_);

  timer_.setInterval(kFrameMilliseconds);
  connect(&timer_, &QTimer::timeout, this, &ImprovePanel::advance);
  connect(operation_, &QComboBox::currentIndexChanged, this, [this] { updateOptionsShown(); });
  connect(collapse_, &QCheckBox::toggled, tinyEdgeRatio_, &QWidget::setEnabled);
  connect(runButton_, &QPushButton::clicked, this, &ImprovePanel::run);
  connect(stepButton_, &QPushButton::clicked, this, &ImprovePanel::step);
  connect(animateButton_, &QPushButton::clicked, this, &ImprovePanel::toggleAnimation);
  connect(stopButton_, &QPushButton::clicked, this, &ImprovePanel::stop);
  connect(&document_, &Document::meshChanged, this, &ImprovePanel::onDocumentMeshChanged);

  updateOptionsShown();
  onDocumentMeshChanged();
}

ImprovePanel::~ImprovePanel() = default;

ImproveOptions ImprovePanel::plan() const {
  ImproveOptions plan;
  const std::string name = operation_->currentData().toString().toStdString();
  if (const auto method = parseSmoothingMethod(name)) {
    SmoothingOptions smoothing;
    smoothing.method = *method;
    smoothing.iterations = iterations_->value();
    smoothing.boundary = parseBoundaryMode(boundary_->currentData().toString().toStdString())
                             .value_or(BoundaryMode::Fixed);
    plan.stages.push_back(smoothing);
  } else if (const auto criterion = parseFlipCriterion(name)) {
    FlipOptions flips;
    flips.criterion = *criterion;
    plan.stages.push_back(flips);
  } else {
    CleanupOptions cleanup;
    cleanup.collapseTinyEdges = collapse_->isChecked();
    cleanup.tinyEdgeRatio = tinyEdgeRatio_->value();
    cleanup.removeValence3 = valence3_->isChecked();
    cleanup.balanceValence = balance_->isChecked();
    plan.stages.push_back(cleanup);
  }
  return plan;
}

std::optional<ImproveReport> ImprovePanel::report() const {
  if (session_) return session_->improvement->report();
  return lastReport_;
}

void ImprovePanel::setOperation(const QString& name) {
  const int index = operation_->findData(name);
  if (index >= 0) operation_->setCurrentIndex(index);
}

void ImprovePanel::setIterations(int sweeps) {
  iterations_->setValue(sweeps);
}

void ImprovePanel::setStepsPerFrame(int steps) {
  stepsPerFrame_->setValue(steps);
}

void ImprovePanel::readSettings(QSettings& settings) {
  settings.beginGroup("improve");
  setOperation(settings.value("operation", operation_->currentData()).toString());
  iterations_->setValue(settings.value("iterations", iterations_->value()).toInt());
  const int boundary = boundary_->findData(settings.value("boundary", boundary_->currentData()));
  if (boundary >= 0) boundary_->setCurrentIndex(boundary);
  collapse_->setChecked(settings.value("collapseTinyEdges", collapse_->isChecked()).toBool());
  tinyEdgeRatio_->setValue(settings.value("tinyEdgeRatio", tinyEdgeRatio_->value()).toDouble());
  valence3_->setChecked(settings.value("removeValence3", valence3_->isChecked()).toBool());
  balance_->setChecked(settings.value("balanceValence", balance_->isChecked()).toBool());
  stepsPerFrame_->setValue(settings.value("stepsPerFrame", stepsPerFrame_->value()).toInt());
  settings.endGroup();
  updateOptionsShown();
}

void ImprovePanel::writeSettings(QSettings& settings) const {
  settings.beginGroup("improve");
  settings.setValue("operation", operation_->currentData());
  settings.setValue("iterations", iterations_->value());
  settings.setValue("boundary", boundary_->currentData());
  settings.setValue("collapseTinyEdges", collapse_->isChecked());
  settings.setValue("tinyEdgeRatio", tinyEdgeRatio_->value());
  settings.setValue("removeValence3", valence3_->isChecked());
  settings.setValue("balanceValence", balance_->isChecked());
  settings.setValue("stepsPerFrame", stepsPerFrame_->value());
  settings.endGroup();
}

bool ImprovePanel::openSession() {
  if (session_) return true;
  if (!document_.hasMesh()) {
    emit status(tr("Nothing to improve: mesh the domain or open a mesh first."));
    return false;
  }
  auto session = std::make_unique<Session>();
  session->before = document_.mesh();
  session->source = document_.meshSource();
  session->histogramStart = histogramStart(*session->before);
  session->beforeHistogram = radiusRatioHistogram(*session->before, session->histogramStart);
  const ImproveOptions options = plan();
  session->improvement = std::make_unique<Improvement>(*session->before, options);
  QString title = QString::fromStdString(stageName(options.stages.front()));
  if (const auto* smoothing = std::get_if<SmoothingOptions>(&options.stages.front()))
    title += QString(" \u00d7%1").arg(smoothing->iterations);
  session->title = tr("Improve: %1").arg(title);
  session_ = std::move(session);
  histogram_->setBefore(session_->beforeHistogram);
  emit openChanged(true);
  return true;
}

void ImprovePanel::setMode(Mode mode) {
  mode_ = mode;
  if (mode_ == Mode::Animating)
    timer_.start(kFrameMilliseconds);
  else if (mode_ == Mode::Running)
    timer_.start(0);
  else
    timer_.stop();
  updateEnabled();
}

void ImprovePanel::run() {
  if (!openSession()) return;
  setMode(Mode::Running);
  emit status(tr("Improving\u2026"));
}

void ImprovePanel::step() {
  if (mode_ == Mode::Running) return;
  if (!openSession()) return;
  setMode(Mode::Stepping);
  Improvement& improvement = *session_->improvement;
  if (!improvement.done()) improvement.step();
  if (improvement.done()) {
    finish();
    return;
  }
  showWork();
}

void ImprovePanel::toggleAnimation() {
  if (mode_ == Mode::Animating) {
    setMode(Mode::Stepping);  // paused: Step, Animate, Run and Stop go on from here
    return;
  }
  if (!openSession()) return;
  setMode(Mode::Animating);
}

void ImprovePanel::stop() {
  if (session_) finish();
}

void ImprovePanel::advance() {
  if (!session_) {
    setMode(Mode::Idle);
    return;
  }
  Improvement& improvement = *session_->improvement;
  if (mode_ == Mode::Animating) {
    for (int i = 0; i < stepsPerFrame_->value() && !improvement.done(); ++i) improvement.step();
    if (improvement.done()) {
      finish();
      return;
    }
    showWork();
    return;
  }
  QElapsedTimer slice;
  slice.start();
  while (!improvement.done() && slice.elapsed() < kSliceMilliseconds)
    for (int i = 0; i < 64 && !improvement.done(); ++i) improvement.step();
  if (improvement.done()) {
    finish();
    return;
  }
  progress_->setValue(static_cast<int>(std::lround(1000 * improvement.progress())));
}

void ImprovePanel::showWork() {
  settingMesh_ = true;
  document_.setMesh(std::make_shared<const TriMesh>(session_->improvement->mesh()),
                    session_->source, document_.partition());
  settingMesh_ = false;
  histogram_->setAfter(
      radiusRatioHistogram(session_->improvement->mesh(), session_->histogramStart));
  progress_->setValue(static_cast<int>(std::lround(1000 * session_->improvement->progress())));
  updateReport();
}

void ImprovePanel::finish() {
  std::unique_ptr<Session> session = std::move(session_);
  lastReport_ = session->improvement->report();
  const TriMesh& work = session->improvement->mesh();
  const bool changed =
      work.points != session->before->points || work.triangles != session->before->triangles;
  auto after = changed ? std::make_shared<const TriMesh>(work) : session->before;
  settingMesh_ = true;
  // Back to where the run started, so the command's undo returns there and nowhere else.
  // Smoothing and flips keep every triangle's tag: the cut tree still describes the mesh.
  const std::shared_ptr<const PartitionTree> partition = document_.partition();
  if (document_.mesh() != session->before)
    document_.setMesh(session->before, session->source, partition);
  if (changed)
    document_.undoStack()->push(
        new SetMeshCommand(document_, session->title, after, session->source, partition));
  settingMesh_ = false;
  histogram_->setBefore(session->beforeHistogram);
  histogram_->setAfter(radiusRatioHistogram(*after, session->histogramStart));
  progress_->setValue(1000);
  setMode(Mode::Idle);
  updateReport();
  emit openChanged(false);
  const ImproveCounts& c = lastReport_->counts;
  emit status(changed ? tr("%1: %2 moves, %3 flips, %4 removed vertices")
                            .arg(session->title)
                            .arg(c.moves)
                            .arg(c.flips)
                            .arg(c.collapses + c.vertexRemovals)
                      : tr("%1: nothing to change").arg(session->title));
}

void ImprovePanel::abandon(const QString& why) {
  session_.reset();
  setMode(Mode::Idle);
  emit openChanged(false);
  emit status(why);
}

void ImprovePanel::onDocumentMeshChanged() {
  if (settingMesh_) return;
  // Someone else replaced the mesh (undo, a new mesh, another file): a run on the old one has no
  // place to go, and the old "before" means nothing for the new mesh.
  if (session_) abandon(tr("The improvement run stopped: the mesh changed."));
  lastReport_.reset();
  histogram_->setBefore(std::nullopt);
  histogram_->setAfter(document_.hasMesh() ? radiusRatioHistogram(*document_.mesh(),
                                                                  histogramStart(*document_.mesh()))
                                           : QualityHistogram{});
  progress_->setValue(0);
  updateReport();
  updateEnabled();
}

void ImprovePanel::updateOptionsShown() {
  const std::string name = operation_->currentData().toString().toStdString();
  const bool smoothing = parseSmoothingMethod(name).has_value();
  const bool cleanup = name == "cleanup";
  form_->setRowVisible(iterations_, smoothing);
  form_->setRowVisible(boundary_, smoothing);
  form_->setRowVisible(collapse_, cleanup);
  form_->setRowVisible(tinyEdgeRatio_, cleanup);
  form_->setRowVisible(valence3_, cleanup);
  form_->setRowVisible(balance_, cleanup);
  tinyEdgeRatio_->setEnabled(collapse_->isChecked());
  operation_->setToolTip(operation_->currentData(Qt::ToolTipRole).toString());
}

void ImprovePanel::updateEnabled() {
  const bool open = session_ != nullptr;
  const bool canStart = open || document_.hasMesh();
  runButton_->setEnabled(canStart && mode_ != Mode::Running);
  stepButton_->setEnabled(canStart && mode_ != Mode::Running);
  animateButton_->setEnabled(canStart && mode_ != Mode::Running);
  animateButton_->setText(mode_ == Mode::Animating ? tr("Pause") : tr("Animate"));
  stopButton_->setEnabled(open);
  for (QWidget* w : std::initializer_list<QWidget*>{operation_, iterations_, boundary_, collapse_,
                                                    tinyEdgeRatio_, valence3_, balance_})
    w->setEnabled(!open && (w != tinyEdgeRatio_ || collapse_->isChecked()));
  progress_->setVisible(open || lastReport_.has_value());
}

void ImprovePanel::updateReport() {
  const std::optional<ImproveReport> r = report();
  report_->setVisible(r.has_value());
  if (!r) {
    counts_->setText(document_.hasMesh() ? tr("Radius ratio of the current mesh.") : QString());
    return;
  }
  const QualitySnapshot& b = r->before;
  const QualitySnapshot& a = r->after;
  int row = 0;
  auto show = [&](const QString& measure, const QString& before, const QString& after) {
    measureCells_[static_cast<size_t>(row)]->setText(measure);
    beforeCells_[static_cast<size_t>(row)]->setText(before);
    afterCells_[static_cast<size_t>(row)]->setText(after);
    ++row;
  };
  auto degrees = [](double angle) { return QString::number(angle, 'f', 1) + "\u00b0"; };
  show(tr("min \u03c1"), QString::number(b.minRadiusRatio, 'f', 3),
       QString::number(a.minRadiusRatio, 'f', 3));
  show(tr("mean \u03c1"), QString::number(b.meanRadiusRatio, 'f', 4),
       QString::number(a.meanRadiusRatio, 'f', 4));
  show(tr("min angle"), degrees(b.minAngle), degrees(a.minAngle));
  show(tr("max angle"), degrees(b.maxAngle), degrees(a.maxAngle));
  show(tr("\u03c1 < %1").arg(b.threshold), QString::number(b.belowThreshold),
       QString::number(a.belowThreshold));
  show(tr("inverted"), QString::number(b.inverted), QString::number(a.inverted));
  const ImproveCounts& c = r->counts;
  counts_->setText(tr("%1 moves (%2 refused), %3 flips\n%4 collapses, %5 removals, %6 steps")
                       .arg(c.moves)
                       .arg(c.rejectedMoves)
                       .arg(c.flips)
                       .arg(c.collapses)
                       .arg(c.vertexRemovals)
                       .arg(r->steps));
}

}  // namespace fm::ui
