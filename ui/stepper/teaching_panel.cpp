#include "ui/stepper/teaching_panel.h"

#include <QFile>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QTextStream>
#include <QVBoxLayout>
#include <algorithm>

#include "ui/stepper/step_explanation.h"
#include "ui/stepper/step_text_box.h"

namespace fm::ui {

namespace {

const QColor kLit(0xff, 0xe0, 0x66);
const QColor kVisited(0xfd, 0xf3, 0xd0);
constexpr qsizetype kTagColumn = 12;  // a tagged line's text starts after its padded "@tag"

const char* tagOf(StepPhase phase) {
  switch (phase) {
    case StepPhase::SelectEdge:
      return "select";
    case StepPhase::PlaceOpt:
      return "opt";
    case StepPhase::Gather:
      return "gather";
    case StepPhase::Reject:
      return "reject";
    case StepPhase::GrowBall:
      return "grow";
    case StepPhase::Score:
      return "score";
    case StepPhase::Emit:
      return "emit";
    case StepPhase::UpdateFront:
      return "update";
  }
  return "";
}

const char* tagOf(PartitionEvent::Kind kind) {
  switch (kind) {
    case PartitionEvent::Kind::Cut:
      return "cut";
    case PartitionEvent::Kind::LeafStart:
      return "leafstart";
    case PartitionEvent::Kind::LeafEnd:
      return "leafend";
    case PartitionEvent::Kind::MergeStart:
      return "mergestart";
    case PartitionEvent::Kind::MergeEnd:
      return "mergeend";
  }
  return "";
}

const char* tagOf(InsertionStep::Reason reason) {
  switch (reason) {
    case InsertionStep::Reason::InputVertex:
      return "input";
    case InsertionStep::Reason::EncroachedSegment:
      return "encroached";
    case InsertionStep::Reason::RejectedCentre:
      return "rejected";
    case InsertionStep::Reason::BadAngle:
      return "badangle";
    case InsertionStep::Reason::TooLarge:
      return "toolarge";
  }
  return "";
}

}  // namespace

TeachingPanel::TeachingPanel(QWidget* parent) : QWidget(parent) {
  code_ = new QListWidget;
  code_->setObjectName("pseudoCode");
  code_->setSelectionMode(QAbstractItemView::NoSelection);
  code_->setFocusPolicy(Qt::NoFocus);
  code_->setWordWrap(true);
  QFont mono(QStringLiteral("DejaVu Sans Mono"));
  mono.setStyleHint(QFont::Monospace);
  mono.setPointSizeF(font().pointSizeF() * 0.95);
  code_->setFont(mono);
  frontCode_ = load(QStringLiteral(":/teaching/advancing_front.txt"));
  partitionCode_ = load(QStringLiteral(":/teaching/divide_and_conquer.txt"));
  delaunayCode_ = load(QStringLiteral(":/teaching/delaunay.txt"));
  hybridCode_ = load(QStringLiteral(":/teaching/hybrid.txt"));

  explanation_ = new StepTextBox(8);
  explanation_->label()->setObjectName("stepExplanation");
  explanation_->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Expanding);

  previous_ = new QPushButton(tr("\u25c0 Previous phase"));
  previous_->setObjectName("previousPhase");
  next_ = new QPushButton(tr("Next phase \u25b6"));
  next_->setObjectName("nextPhase");
  next_->setToolTip(tr("Walk through the current step one phase at a time"));
  connect(previous_, &QPushButton::clicked, this, &TeachingPanel::previousPhase);
  connect(next_, &QPushButton::clicked, this, &TeachingPanel::nextPhase);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(previous_);
  buttons->addWidget(next_);

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(code_);
  layout->addLayout(buttons);
  layout->addWidget(explanation_, 1);
  showStep(nullptr, nullptr);
}

TeachingPanel::Listing TeachingPanel::load(const QString& resource) {
  Listing listing;
  QFile file(resource);
  if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) return listing;
  QTextStream in(&file);
  while (!in.atEnd()) {
    const QString line = in.readLine();
    if (line.startsWith('#')) continue;
    QString tag;
    QString text = line;
    if (line.startsWith('@')) {
      const qsizetype space = line.indexOf(' ');
      tag = line.mid(1, space - 1);
      text = line.mid(std::min<qsizetype>(kTagColumn, line.size()));
    }
    listing.lines << text;
    listing.tags << tag;
  }
  return listing;
}

void TeachingPanel::showListing(const Listing& listing) {
  if (shown_ == &listing) return;
  shown_ = &listing;
  code_->clear();
  code_->addItems(listing.lines);
  code_->setMinimumHeight(code_->sizeHintForRow(0) * (code_->count() + 1) + 8);
}

void TeachingPanel::showStep(const FrontStep* step, const TriMesh* mesh) {
  showListing(frontCode_);
  step_ = step ? std::optional<FrontStep>(*step) : std::nullopt;
  mesh_ = mesh;
  setPhase(StepPhase::UpdateFront, true);
}

void TeachingPanel::showPartitionEvent(const PartitionEvent* event, const QString& text) {
  showEvent(partitionCode_, event ? QString::fromLatin1(tagOf(event->kind)) : QString(), text);
}

void TeachingPanel::showDelaunayStep(const StepEvent& event, bool started, const QString& text) {
  QString tag;
  if (const auto* insertion = std::get_if<InsertionStep>(&event))
    tag = QString::fromLatin1(tagOf(insertion->reason));
  else if (std::holds_alternative<SegmentRecovery>(event))
    tag = QStringLiteral("recover");
  else if (started && std::holds_alternative<std::monostate>(event))
    tag = QStringLiteral("carve");
  showEvent(delaunayCode_, tag, text);
}

void TeachingPanel::showHybridStep(const QString& phaseTag, const QString& text) {
  showEvent(hybridCode_, phaseTag, text);
}

void TeachingPanel::showEvent(const Listing& listing, const QString& tag, const QString& text) {
  showListing(listing);
  eventTag_ = tag;
  step_.reset();
  mesh_ = nullptr;
  phase_ = StepPhase::UpdateFront;
  whole_ = true;
  explanation_->setText(text.toHtmlEscaped());
  previous_->setEnabled(false);
  next_->setEnabled(false);
  paint();
}

QString TeachingPanel::explanation() const {
  return explanation_->text();
}

void TeachingPanel::nextPhase() {
  if (!step_) return;
  const std::vector<StepPhase> phases = phasesOf(*step_);
  if (whole_) {
    setPhase(phases.front(), false);
    return;
  }
  auto it = std::find(phases.begin(), phases.end(), phase_);
  if (it == phases.end() || std::next(it) == phases.end())
    setPhase(StepPhase::UpdateFront, true);
  else
    setPhase(*std::next(it), false);
}

void TeachingPanel::previousPhase() {
  if (!step_) return;
  const std::vector<StepPhase> phases = phasesOf(*step_);
  auto it = std::find(phases.begin(), phases.end(), phase_);
  if (whole_ || it == phases.end()) {
    setPhase(phases.back(), false);
    return;
  }
  if (it != phases.begin()) setPhase(*std::prev(it), false);
}

void TeachingPanel::setPhase(StepPhase phase, bool whole) {
  phase_ = phase;
  whole_ = whole;
  if (!step_) {
    explanation_->setText(
        tr("Step the front to see each decision explained here. The base edge is black, Opt "
           "pink, the candidate balls violet; the candidates take their verdict's colour."));
  } else if (whole) {
    explanation_->setText(tr("<b>Step %1.</b> ").arg(step_->step + 1) +
                          explainStep(*step_, mesh_ ? *mesh_ : TriMesh()).toHtmlEscaped());
  } else {
    explanation_->setText(
        tr("<b>Step %1, phase %2.</b> ").arg(step_->step + 1).arg(static_cast<int>(phase) + 1) +
        explainPhase(*step_, mesh_ ? *mesh_ : TriMesh(), phase).toHtmlEscaped());
  }
  previous_->setEnabled(step_.has_value());
  next_->setEnabled(step_.has_value());
  paint();
  emit phaseChanged(phase_);
}

std::vector<int> TeachingPanel::litLines() const {
  const QString lit = shown_ != &frontCode_ ? eventTag_
                      : step_               ? QString::fromLatin1(tagOf(phase_))
                                            : QString();
  std::vector<int> lines;
  if (lit.isEmpty() || !shown_) return lines;
  for (int row = 0; row < shown_->tags.size(); ++row)
    if (shown_->tags[row] == lit) lines.push_back(row);
  return lines;
}

void TeachingPanel::paint() {
  // The front's phases the step went through (up to the current one when walking phases).
  QStringList visited;
  if (step_ && shown_ == &frontCode_)
    for (StepPhase phase : phasesOf(*step_))
      if (whole_ || static_cast<int>(phase) <= static_cast<int>(phase_))
        visited << QString::fromLatin1(tagOf(phase));
  const std::vector<int> lit = litLines();
  for (int row = 0; row < code_->count(); ++row) {
    QListWidgetItem* line = code_->item(row);
    QColor background = Qt::transparent;
    QFont font = code_->font();
    if (std::find(lit.begin(), lit.end(), row) != lit.end()) {
      background = kLit;
      font.setBold(true);
    } else if (!shown_->tags[row].isEmpty() && visited.contains(shown_->tags[row])) {
      background = kVisited;
    }
    line->setBackground(background);
    line->setFont(font);
  }
}

}  // namespace fm::ui
