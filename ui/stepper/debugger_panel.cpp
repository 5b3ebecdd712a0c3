#include "ui/stepper/debugger_panel.h"

#include <QAction>
#include <QCheckBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QLocale>
#include <QToolButton>
#include <QVBoxLayout>

#include "ui/stepper/front_step_phase.h"

namespace fm::ui {

DebuggerPanel::DebuggerPanel(const QList<QAction*>& actions, QWidget* parent) : QWidget(parent) {
  halt_ = new QCheckBox(tr("Halt on problem"));
  halt_->setObjectName("haltOnProblem");
  halt_->setChecked(true);
  halt_->setToolTip(
      tr("Pause play and runs at the step where a front problem appears "
         "(crossing edges, an unbalanced node, the fallback, a stall)"));
  connect(halt_, &QCheckBox::toggled, this, &DebuggerPanel::haltChanged);
  list_ = new QListWidget;
  list_->setObjectName("problemList");
  list_->setWordWrap(true);
  list_->setMinimumHeight(100);
  connect(list_, &QListWidget::itemActivated, this,
          [this](QListWidgetItem* item) { emit problemActivated(list_->row(item)); });
  connect(list_, &QListWidget::itemClicked, this,
          [this](QListWidgetItem* item) { emit problemActivated(list_->row(item)); });
  status_ = new QLabel;
  status_->setWordWrap(true);
  auto* buttons = new QHBoxLayout;
  for (QAction* a : actions) {
    auto* button = new QToolButton;
    button->setDefaultAction(a);
    button->setToolButtonStyle(Qt::ToolButtonTextOnly);
    button->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    buttons->addWidget(button);
  }
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(halt_);
  layout->addWidget(status_);
  layout->addWidget(list_, 1);
  layout->addLayout(buttons);
  showProblems({}, 0);
}

bool DebuggerPanel::haltOnProblem() const {
  return halt_->isChecked();
}

void DebuggerPanel::setHaltOnProblem(bool on) {
  halt_->setChecked(on);
}

void DebuggerPanel::showProblems(const std::vector<FrontProblem>& problems, std::int64_t position) {
  if (problems.size() < shown_) {
    list_->clear();
    shown_ = 0;
  }
  for (; shown_ < problems.size(); ++shown_) {
    const FrontProblem& p = problems[shown_];
    const QString when = p.step < 0 ? tr("start") : tr("step %1").arg(p.step + 1);
    auto* item = new QListWidgetItem(QStringLiteral("%1 \u00b7 %2: %3")
                                         .arg(when, QString::fromUtf8(frontProblemName(p.kind)),
                                              QString::fromStdString(p.message)));
    item->setForeground(p.kind == FrontProblem::Kind::Fallback
                            ? QColor(0x8a, 0x5a, 0x00)
                            : step_colours::kProblem.darker(130));
    list_->addItem(item);
  }
  const QLocale locale;
  status_->setText(problems.empty()
                       ? tr("No front problem in %1 step(s).")
                             .arg(locale.toString(static_cast<qlonglong>(position)))
                       : tr("%n problem(s) found.", nullptr, static_cast<int>(problems.size())));
  if (!problems.empty()) list_->scrollToBottom();
}

}  // namespace fm::ui
