#include "ui/teaching_panel.h"

#include <QFile>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QTextStream>
#include <QVBoxLayout>
#include <algorithm>

#include "ui/step_explanation.h"

namespace fm::ui {

namespace {

const QColor kLit(0xff, 0xe0, 0x66);
const QColor kVisited(0xfd, 0xf3, 0xd0);

std::optional<StepPhase> phaseTag(const QString& tag) {
  static const std::pair<const char*, StepPhase> tags[] = {
      {"select", StepPhase::SelectEdge}, {"opt", StepPhase::PlaceOpt},
      {"gather", StepPhase::Gather},     {"reject", StepPhase::Reject},
      {"grow", StepPhase::GrowBall},     {"score", StepPhase::Score},
      {"emit", StepPhase::Emit},         {"update", StepPhase::UpdateFront}};
  for (const auto& [name, phase] : tags)
    if (tag == QLatin1String(name)) return phase;
  return std::nullopt;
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
  QFile file(QStringLiteral(":/teaching/advancing_front.txt"));
  if (file.open(QIODevice::ReadOnly | QIODevice::Text)) {
    QTextStream in(&file);
    while (!in.atEnd()) {
      const QString line = in.readLine();
      if (line.startsWith('#')) continue;
      std::optional<StepPhase> phase;
      QString text = line;
      if (line.startsWith('@')) {
        const qsizetype space = line.indexOf(' ');
        phase = phaseTag(line.mid(1, space - 1));
        text = QStringLiteral("    ") + line.mid(space).trimmed();
        if (line.mid(space).startsWith(QStringLiteral("        ")))
          text = QStringLiteral("        ") + line.mid(space).trimmed();
      }
      code_->addItem(text);
      linePhase_.push_back(phase);
    }
  }
  code_->setMinimumHeight(code_->sizeHintForRow(0) * (code_->count() + 1) + 8);

  explanation_ = new QLabel;
  explanation_->setObjectName("stepExplanation");
  explanation_->setWordWrap(true);
  explanation_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  explanation_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  explanation_->setMinimumHeight(80);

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

void TeachingPanel::showStep(const FrontStep* step, const TriMesh* mesh) {
  step_ = step ? std::optional<FrontStep>(*step) : std::nullopt;
  mesh_ = mesh;
  setPhase(StepPhase::UpdateFront, true);
}

void TeachingPanel::showText(const QString& text) {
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
  std::vector<int> lines;
  if (!step_) return lines;
  for (size_t i = 0; i < linePhase_.size(); ++i)
    if (linePhase_[i] == phase_) lines.push_back(static_cast<int>(i));
  return lines;
}

void TeachingPanel::paint() {
  std::vector<StepPhase> visited;
  if (step_) visited = phasesOf(*step_);
  for (int row = 0; row < code_->count(); ++row) {
    QListWidgetItem* line = code_->item(row);
    const std::optional<StepPhase>& phase = linePhase_[static_cast<size_t>(row)];
    QColor background = Qt::transparent;
    QFont font = code_->font();
    if (step_ && phase) {
      const bool wasVisited = std::find(visited.begin(), visited.end(), *phase) != visited.end();
      const bool before = static_cast<int>(*phase) <= static_cast<int>(phase_);
      if (*phase == phase_) {
        background = kLit;
        font.setBold(true);
      } else if (wasVisited && (whole_ || before)) {
        background = kVisited;
      }
    }
    line->setBackground(background);
    line->setFont(font);
  }
}

}  // namespace fm::ui
