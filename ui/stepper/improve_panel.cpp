#include "ui/stepper/improve_panel.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QLabel>
#include <QLocale>
#include <QProgressBar>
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
#include "ui/stepper/step_controller.h"
#include "ui/stepper/step_panel.h"
#include "ui/style/actions.h"

namespace fm::ui {

namespace {

constexpr int kHistogramBins = 20;
// While a run plays, the histogram and the table (each a pass over the mesh) follow it ten
// times a second: more is a blur.
constexpr int kReportRefreshMs = 100;
constexpr double kDefaultSpeed = 500.0;  // steps per second
// The timeline's snapshots (each a copy of the mesh) together stay under this.
constexpr double kSnapshotBudgetBytes = 256.0 * 1024 * 1024;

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

// Snapshots far enough apart that a run on a large mesh keeps its copies within the budget: a
// snapshot holds the mesh (points, triangles, neighbours, tags) and the stage's state.
TimelineOptions timelineFor(const TriMesh& mesh) {
  const double bytes = 48.0 * mesh.numPoints() + 40.0 * mesh.numTriangles() + 1.0;
  TimelineOptions options;
  options.maxSnapshots = static_cast<int>(
      std::clamp(kSnapshotBudgetBytes / bytes, 4.0, static_cast<double>(options.maxSnapshots)));
  return options;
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
  QString title;
};

ImprovePanel::ImprovePanel(Document& document, QWidget* parent)
    : QWidget(parent), document_(document), controller_(new StepController(this)) {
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

  reset_ = makeAction(this, "improveReset", tr("Reset"), nullptr, {},
                      tr("Back to the mesh before the run"));
  back_ = makeAction(this, "improveBack", tr("Back"), nullptr, {},
                     tr("Undo the last step (replayed from a kept snapshot)"));
  step_ = makeAction(this, "improveStep", tr("Step"), nullptr, {},
                     tr("One vertex move, flip or cleanup edit (opens a run)"));
  play_ = makeAction(this, "improvePlay", tr("Play"), nullptr, {},
                     tr("Step at the chosen speed and show the mesh as it changes"));
  play_->setCheckable(true);
  runToEnd_ = makeAction(this, "improveRunToEnd", tr("Run to End"), nullptr, {},
                         tr("Run the operation to its end (the editor stays live)"));
  apply_ = makeAction(this, "improveApply", tr("Apply"), nullptr, {},
                      tr("Keep the mesh as the run left it at this step, as one undoable step, "
                         "and close the run (at the start: nothing changes)"));
  connect(reset_, &QAction::triggered, controller_, &StepController::reset);
  connect(back_, &QAction::triggered, controller_, &StepController::back);
  connect(step_, &QAction::triggered, this, &ImprovePanel::step);
  connect(play_, &QAction::triggered, this, [this](bool on) {
    if (on)
      play();
    else
      controller_->pause();
    updateActions();
  });
  connect(runToEnd_, &QAction::triggered, this, &ImprovePanel::runToEnd);
  connect(apply_, &QAction::triggered, this, &ImprovePanel::apply);
  StepPanel::Options controls;
  controls.stepCount = false;
  controls.runTo = false;
  controls.stretch = false;
  controls.idleText = tr("No run: Step or Play starts one.");
  controls_ =
      new StepPanel(*controller_, {reset_, back_, step_, play_, runToEnd_, apply_}, controls);
  controls_->setObjectName("improveControls");
  controls_->timeline()->setObjectName("improveTimeline");
  controls_->speedSlider()->setObjectName("improveSpeed");
  controls_->setSpeed(kDefaultSpeed);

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
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form_);
  layout->addWidget(controls_);
  layout->addWidget(progress_);
  layout->addWidget(histogram_, 1);
  layout->addWidget(report_);
  layout->addWidget(counts_);

  reportTimer_.setSingleShot(true);
  connect(&reportTimer_, &QTimer::timeout, this, &ImprovePanel::refreshReport);
  connect(operation_, &QComboBox::currentIndexChanged, this, [this] { updateOptionsShown(); });
  connect(collapse_, &QCheckBox::toggled, tinyEdgeRatio_, &QWidget::setEnabled);
  connect(controller_, &StepController::stepped, this, &ImprovePanel::onStepped);
  connect(controller_, &StepController::runningChanged, this, [this](bool running) {
    updateActions();
    if (!running && isOpen()) refreshReport();
  });
  connect(controller_, &StepController::finished, this, [this] {
    if (session_)
      emit status(tr("%1 reached its end after %2 steps: Apply keeps it as one undoable step.")
                      .arg(session_->title)
                      .arg(QLocale().toString(static_cast<qlonglong>(controller_->position()))));
  });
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

bool ImprovePanel::isOpen() const {
  return controller_->active();
}

bool ImprovePanel::isPlaying() const {
  return controller_->playing();
}

const Improvement& ImprovePanel::improvement() const {
  // The timeline's operations are the Improvements this panel's factory makes.
  return static_cast<const Improvement&>(controller_->operation());
}

std::optional<ImproveReport> ImprovePanel::report() const {
  if (isOpen()) return improvement().report();
  return lastReport_;
}

void ImprovePanel::setOperation(const QString& name) {
  const int index = operation_->findData(name);
  if (index >= 0) operation_->setCurrentIndex(index);
}

void ImprovePanel::setIterations(int sweeps) {
  iterations_->setValue(sweeps);
}

void ImprovePanel::setSpeed(double stepsPerSecond) {
  controls_->setSpeed(stepsPerSecond);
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
  setSpeed(settings.value("speed", controller_->speed()).toDouble());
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
  settings.setValue("speed", controller_->speed());
  settings.endGroup();
}

bool ImprovePanel::open() {
  if (isOpen()) return true;
  if (!document_.hasMesh()) {
    emit status(tr("Nothing to improve: mesh the domain or open a mesh first."));
    return false;
  }
  emit runStarting();
  auto session = std::make_unique<Session>();
  session->before = document_.mesh();
  session->source = document_.meshSource();
  session->histogramStart = histogramStart(*session->before);
  session->beforeHistogram = radiusRatioHistogram(*session->before, session->histogramStart);
  const ImproveOptions options = plan();
  QString title = QString::fromStdString(stageName(options.stages.front()));
  if (const auto* smoothing = std::get_if<SmoothingOptions>(&options.stages.front()))
    title += QString(" \u00d7%1").arg(smoothing->iterations);
  session->title = tr("Improve: %1").arg(title);
  session_ = std::move(session);
  histogram_->setBefore(session_->beforeHistogram);
  const std::shared_ptr<const TriMesh> before = session_->before;
  controller_->start([before, options] { return std::make_unique<Improvement>(*before, options); },
                     timelineFor(*before));
  emit openChanged(true);
  return true;
}

void ImprovePanel::step() {
  if (open()) controller_->step();
}

void ImprovePanel::play() {
  if (open()) controller_->play();
  updateActions();
}

void ImprovePanel::runToEnd() {
  if (open()) controller_->runToEnd();
}

void ImprovePanel::apply() {
  if (!isOpen()) return;
  controller_->pause();
  lastReport_ = improvement().report();
  const std::unique_ptr<Session> session = std::move(session_);
  const TriMesh& now = improvement().mesh();
  const bool changed =
      now.points != session->before->points || now.triangles != session->before->triangles;
  // The run ends here: its operation gives its mesh away rather than a copy of it.
  const auto after = changed
                         ? std::make_shared<const TriMesh>(
                               static_cast<Improvement&>(controller_->operation()).releaseMesh())
                         : session->before;
  settingMesh_ = true;
  // Smoothing and flips keep every triangle's tag: the cut tree still describes the mesh.
  if (changed)
    document_.undoStack()->push(new SetMeshCommand(document_, session->title, after,
                                                   session->source, document_.partition()));
  settingMesh_ = false;
  controller_->stop();
  histogram_->setBefore(session->beforeHistogram);
  histogram_->setAfter(radiusRatioHistogram(*after, session->histogramStart));
  progress_->setValue(1000);
  updateActions();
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

void ImprovePanel::close(const QString& why) {
  session_.reset();
  controller_->stop();
  lastReport_.reset();
  onDocumentMeshChanged();
  emit openChanged(false);
  emit status(why);
}

void ImprovePanel::onStepped() {
  updateActions();
  refreshReportSoon();
}

void ImprovePanel::refreshReportSoon() {
  const bool due = !controller_->running() || !reportClock_.isValid() ||
                   reportClock_.elapsed() >= kReportRefreshMs;
  if (due) {
    refreshReport();
  } else if (!reportTimer_.isActive()) {
    reportTimer_.start(static_cast<int>(kReportRefreshMs - reportClock_.elapsed()));
  }
}

void ImprovePanel::refreshReport() {
  reportTimer_.stop();
  reportClock_.start();
  if (!isOpen()) return;
  histogram_->setAfter(radiusRatioHistogram(improvement().mesh(), session_->histogramStart));
  progress_->setValue(static_cast<int>(std::lround(1000 * improvement().progress())));
  updateReport();
}

void ImprovePanel::onDocumentMeshChanged() {
  if (settingMesh_) return;
  // Someone else replaced the mesh (undo, a new mesh, another file): a run on the old one has no
  // place to go, and the old "before" means nothing for the new mesh.
  if (isOpen()) {
    close(tr("The improvement run stopped: the mesh changed."));
    return;
  }
  lastReport_.reset();
  histogram_->setBefore(std::nullopt);
  histogram_->setAfter(document_.hasMesh() ? radiusRatioHistogram(*document_.mesh(),
                                                                  histogramStart(*document_.mesh()))
                                           : QualityHistogram{});
  progress_->setValue(0);
  updateReport();
  updateActions();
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

void ImprovePanel::updateActions() {
  const bool open = isOpen();
  const bool canStart = open || document_.hasMesh();
  const bool forward = canStart && !(open && controller_->done());
  const bool atStart = controller_->position() == 0;
  step_->setEnabled(forward);
  runToEnd_->setEnabled(forward);
  play_->setEnabled(forward || controller_->playing());
  play_->setChecked(controller_->playing());
  play_->setText(controller_->playing() ? tr("Pause") : tr("Play"));
  back_->setEnabled(open && !atStart);
  reset_->setEnabled(open && !atStart);
  apply_->setEnabled(open);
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
