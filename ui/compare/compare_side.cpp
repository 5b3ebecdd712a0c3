#include "ui/compare/compare_side.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QVBoxLayout>
#include <cmath>

#include "core/delaunay/delaunay_options.h"
#include "ui/document/mesh_failure.h"
#include "ui/document/mesh_job.h"
#include "ui/layers/boundary_layer.h"
#include "ui/layers/mesh_layer.h"
#include "ui/view/vtk_view.h"

namespace fm::ui {

namespace {

// The uniform size offered before the user sets one: a fortieth of the domain's diagonal.
double suggestedSize(const Domain& domain) {
  const double diagonal = domain.bounds().diagonal();
  return diagonal > 0 ? diagonal / 40.0 : 0.05;
}

}  // namespace

CompareSide::CompareSide(const QColor& colour, QWidget* parent)
    : QWidget(parent), colour_(colour), job_(new MeshJob(this)) {
  auto* swatch = new QLabel;
  swatch->setFixedSize(14, 14);
  swatch->setStyleSheet(QStringLiteral("background: %1; border: 1px solid %2;")
                            .arg(colour.name(), colour.darker(150).name()));
  swatch->setToolTip(tr("This side's colour in the histogram and the table"));

  choice_ = new QComboBox;
  choice_->setObjectName("compareChoice");
  for (CompareChoice c : allCompareChoices())
    choice_->addItem(compareChoiceTitle(c), compareChoiceName(c));
  choice_->setToolTip(tr("The mesher of this side"));
  // The row's width follows the window, not the longest mesher's name.
  choice_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  choice_->setMinimumContentsLength(10);

  sizeMode_ = new QComboBox;
  sizeMode_->setObjectName("compareSizeMode");
  sizeMode_->addItem(tr("Automatic size"));
  sizeMode_->addItem(tr("Uniform h"));
  sizeMode_->setToolTip(
      tr("Automatic: sizes follow the boundary's spacing; uniform: one target edge length h"));
  sizeH_ = new QDoubleSpinBox;
  sizeH_->setObjectName("compareSizeH");
  sizeH_->setDecimals(6);
  sizeH_->setRange(1e-6, 1e6);
  sizeH_->setSingleStep(0.01);
  sizeH_->setValue(0.05);
  sizeH_->setToolTip(tr("Target edge length"));
  sizeNote_ = new QLabel(tr("sizes from the boundary"));
  sizeNote_->setToolTip(
      tr("The Delaunay meshers and the hybrid take their sizes from the boundary's points"));
  sizeNote_->setEnabled(false);

  minAngleLabel_ = new QLabel(tr("Min angle"));
  minAngle_ = new QDoubleSpinBox;
  minAngle_->setObjectName("compareMinAngle");
  minAngle_->setRange(0.0, kMaxRefinementAngle - 0.2);
  minAngle_->setDecimals(1);
  minAngle_->setValue(30.0);
  minAngle_->setSuffix(QStringLiteral("\u00b0"));
  minAngle_->setToolTip(tr("Refine until no triangle has an angle below this"));

  auto* options = new QHBoxLayout;
  options->setContentsMargins(0, 0, 0, 0);
  options->addWidget(swatch);
  options->addWidget(choice_, 1);
  options->addWidget(sizeMode_);
  options->addWidget(sizeH_);
  options->addWidget(sizeNote_);
  options->addWidget(minAngleLabel_);
  options->addWidget(minAngle_);

  status_ = new QLabel;
  status_->setObjectName("compareStatus");
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  view_ = new VtkView;
  view_->setObjectName("compareView");
  view_->setMinimumSize(200, 150);
  meshLayer_ = new MeshLayer(this);
  boundaryLayer_ = new BoundaryLayer(this);
  // The outline only: the boundary's vertices are the mesh's, drawn by its edges.
  boundaryLayer_->setVerticesVisible(false);
  view_->addLayer(meshLayer_);
  view_->addLayer(boundaryLayer_);
  connect(meshLayer_, &ViewLayer::changed, view_, &VtkView::requestRender);
  connect(boundaryLayer_, &ViewLayer::changed, view_, &VtkView::requestRender);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(4);
  layout->addLayout(options);
  layout->addWidget(status_);
  layout->addWidget(view_, 1);

  auto edited = [this] {
    if (updating_) return;
    updateEnabled();
    emit optionsEdited();
  };
  connect(choice_, &QComboBox::currentIndexChanged, this, edited);
  connect(sizeMode_, &QComboBox::currentIndexChanged, this, edited);
  connect(sizeH_, &QDoubleSpinBox::editingFinished, this, edited);
  connect(minAngle_, &QDoubleSpinBox::editingFinished, this, edited);
  connect(job_, &MeshJob::progressChanged, this, [this](double fraction) {
    if (job_->isRunning())
      showStatus(tr("Meshing\u2026 %1%").arg(std::lround(100.0 * fraction)), false);
  });
  connect(job_, &MeshJob::finished, this, &CompareSide::onFinished);
  updateEnabled();
}

CompareSide::~CompareSide() {
  view_->removeLayer(meshLayer_);
  view_->removeLayer(boundaryLayer_);
}

void CompareSide::setOptions(const CompareSideOptions& options) {
  updating_ = true;
  choice_->setCurrentIndex(std::max(0, choice_->findData(compareChoiceName(options.choice))));
  sizeMode_->setCurrentIndex(options.automaticSize ? 0 : 1);
  if (options.h > 0) sizeH_->setValue(options.h);
  minAngle_->setValue(options.minAngle);
  updating_ = false;
  updateEnabled();
}

CompareSideOptions CompareSide::options() const {
  CompareSideOptions o;
  o.choice =
      parseCompareChoice(choice_->currentData().toString()).value_or(CompareChoice::AdvancingFront);
  o.automaticSize = sizeMode_->currentIndex() == 0;
  o.h = sizeH_->value();
  o.minAngle = minAngle_->value();
  return o;
}

void CompareSide::updateEnabled() {
  const CompareSideOptions o = options();
  const bool running = job_->isRunning();
  const bool sized = choiceTakesSize(o.choice);
  sizeMode_->setVisible(sized);
  sizeH_->setVisible(sized);
  sizeH_->setEnabled(!o.automaticSize);
  sizeNote_->setVisible(!sized);
  minAngleLabel_->setVisible(choiceTakesMinAngle(o.choice));
  minAngle_->setVisible(choiceTakesMinAngle(o.choice));
  for (QWidget* w : std::initializer_list<QWidget*>{choice_, sizeMode_, minAngle_})
    w->setEnabled(!running);
  if (running) sizeH_->setEnabled(false);
}

void CompareSide::showDomain(const Domain& domain) {
  boundaryLayer_->setDomain(domain);
  if (sizeMode_->currentIndex() == 0 && !domain.empty()) {
    updating_ = true;
    sizeH_->setValue(suggestedSize(domain));
    updating_ = false;
  }
}

bool CompareSide::start(const Domain& domain, const MeshOptions& base) {
  if (job_->isRunning()) return false;
  showDomain(domain);
  if (domain.empty()) {
    mesh_.reset();
    meshedDomain_.reset();
    stats_.reset();
    histogram_ = {};
    error_ = tr("Nothing to mesh: draw or open a boundary first.");
    meshLayer_->setMesh(nullptr);
    showStatus(error_, true);
    emit finished();
    return false;
  }
  job_->start(domain, meshOptionsFor(options(), base));
  showStatus(tr("Meshing\u2026"), false);
  updateEnabled();
  return true;
}

void CompareSide::cancel() {
  job_->cancel();
}

bool CompareSide::isRunning() const {
  return job_->isRunning();
}

void CompareSide::setStale(bool stale) {
  meshLayer_->setStale(stale);
}

QString CompareSide::statusText() const {
  return status_->text();
}

void CompareSide::showStatus(const QString& text, bool isError) {
  status_->setText(text);
  status_->setStyleSheet(isError ? QStringLiteral("color: #d62728;") : QString());
}

void CompareSide::onFinished() {
  updateEnabled();
  MeshResult& r = *job_->result();
  meshLayer_->setStale(false);
  if (r.ok()) {
    mesh_ = std::make_shared<const TriMesh>(std::move(r.mesh));
    meshedDomain_ = r.meshedDomain;
    stats_ = compareStats(*mesh_, r.seconds);
    histogram_ = compareHistogram(*mesh_);
    error_.clear();
    meshLayer_->setMesh(mesh_);
    const QLocale locale;
    showStatus(tr("%1 triangles, %2 points in %3 ms")
                   .arg(locale.toString(stats_->triangles), locale.toString(stats_->points),
                        QString::number(stats_->milliseconds, 'f', 0)),
               false);
  } else {
    mesh_.reset();
    meshedDomain_.reset();
    stats_.reset();
    histogram_ = {};
    meshLayer_->setMesh(nullptr);
    if (r.status == MeshResult::Status::Cancelled) {
      error_ = tr("Cancelled.");
    } else {
      const MeshFailure failure = MeshFailure::describe(r, job_->source()->idBase);
      error_ = failure.title + QStringLiteral(": ") + failure.message;
    }
    showStatus(error_, true);
  }
  emit finished();
}

}  // namespace fm::ui
