#include "ui/stepper/step_panel.h"

#include <QAction>
#include <QCheckBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>

#include "ui/stepper/step_controller.h"

namespace fm::ui {

namespace {

constexpr int kSpeedTicks = 1000;

double speedAt(int tick) {
  const double t = static_cast<double>(tick) / kSpeedTicks;
  return StepController::kMinSpeed *
         std::pow(StepController::kMaxSpeed / StepController::kMinSpeed, t);
}

int tickFor(double speed) {
  const double t = std::log(speed / StepController::kMinSpeed) /
                   std::log(StepController::kMaxSpeed / StepController::kMinSpeed);
  return static_cast<int>(std::lround(t * kSpeedTicks));
}

}  // namespace

StepPanel::StepPanel(StepController& controller, const QList<QAction*>& actions,
                     const Options& options, QWidget* parent)
    : QWidget(parent), controller_(controller), idleText_(options.idleText) {
  auto* buttons = new QGridLayout;
  int column = 0;
  for (QAction* a : actions) {
    auto* button = new QToolButton;
    button->setDefaultAction(a);
    button->setToolButtonStyle(Qt::ToolButtonTextOnly);
    button->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    buttons->addWidget(button, column / 3, column % 3);
    ++column;
  }

  speed_ = new QSlider(Qt::Horizontal);
  speed_->setObjectName("speedSlider");
  speed_->setRange(0, kSpeedTicks);
  speed_->setToolTip(tr("Play speed: from one step per second to %1 per second (several steps "
                        "per frame when faster than the screen)")
                         .arg(StepController::kMaxSpeed));
  speedLabel_ = new QLabel;
  speedLabel_->setMinimumWidth(80);
  connect(speed_, &QSlider::valueChanged, this, &StepPanel::speedChanged);
  auto* speedRow = new QHBoxLayout;
  speedRow->addWidget(speed_, 1);
  speedRow->addWidget(speedLabel_);

  timeline_ = new QSlider(Qt::Horizontal);
  timeline_->setObjectName("timelineSlider");
  timeline_->setToolTip(tr("Scrub to any step reached so far (a kept snapshot makes it instant)"));
  connect(timeline_, &QSlider::valueChanged, this, [this](int value) {
    if (!updating_ && controller_.active()) controller_.seek(value);
  });
  position_ = new QLabel;
  position_->setObjectName("stepPosition");
  // Not wrapped (a wrapped label makes the dock's scroll area ask for the preferred height of
  // everything), and not pushing the dock wider: a long position stays whole in the tooltip.
  position_->setMinimumWidth(1);
  rate_ = new QLabel;
  rate_->setObjectName("stepRate");
  rate_->setAlignment(Qt::AlignRight | Qt::AlignTop);
  auto* positionRow = new QHBoxLayout;
  positionRow->addWidget(position_, 1);
  positionRow->addWidget(rate_);

  auto* form = new QFormLayout;
  if (options.stepCount) {
    count_ = new QSpinBox;
    count_->setObjectName("stepCount");
    count_->setRange(2, 1000000);
    count_->setValue(10);
    count_->setToolTip(tr("How many steps Step \u00d7N takes"));
    form->addRow(tr("Step \u00d7N"), count_);
  }
  form->addRow(tr("Speed"), speedRow);
  if (options.runTo) {
    target_ = new QSpinBox;
    target_->setObjectName("runToStep");
    target_->setRange(0, 1000000000);
    target_->setToolTip(tr("The step to run to (forward with checks, backward from a snapshot)"));
    auto* go = new QPushButton(tr("Run to"));
    go->setObjectName("runToButton");
    connect(go, &QPushButton::clicked, this, [this] { controller_.runTo(target_->value()); });
    auto* targetRow = new QHBoxLayout;
    targetRow->addWidget(target_, 1);
    targetRow->addWidget(go);
    form->addRow(tr("Step k"), targetRow);
  }
  form->addRow(tr("Timeline"), timeline_);

  auto* layout = new QVBoxLayout(this);
  if (!options.stretch) layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(buttons);
  for (QAction* a : options.toggles) {
    auto* box = new QCheckBox(a->text().remove('&'));
    box->setObjectName(a->objectName() + "Box");
    box->setToolTip(a->toolTip());
    box->setChecked(a->isChecked());
    connect(box, &QCheckBox::toggled, a, &QAction::setChecked);
    connect(a, &QAction::toggled, box, &QCheckBox::setChecked);
    layout->addWidget(box);
  }
  layout->addLayout(form);
  layout->addLayout(positionRow);
  if (options.stretch) layout->addStretch(1);

  speed_->setValue(tickFor(controller_.speed()));
  speedChanged(speed_->value());
  connect(&controller_, &StepController::stepped, this, &StepPanel::refresh);
  connect(&controller_, &StepController::started, this, &StepPanel::refresh);
  connect(&controller_, &StepController::stopped, this, &StepPanel::refresh);
  refresh();
}

int StepPanel::stepCount() const {
  return count_ ? count_->value() : 1;
}

void StepPanel::setSpeed(double stepsPerSecond) {
  speed_->setValue(
      tickFor(std::clamp(stepsPerSecond, StepController::kMinSpeed, StepController::kMaxSpeed)));
}

void StepPanel::speedChanged(int value) {
  const double speed = speedAt(value);
  controller_.setSpeed(speed);
  speedLabel_->setText(
      tr("%1 steps/s")
          .arg(speed < 10 ? QString::number(speed, 'f', 1) : QString::number(std::lround(speed))));
}

void StepPanel::refresh() {
  updating_ = true;
  const QLocale locale;
  if (!controller_.active()) {
    timeline_->setRange(0, 0);
    timeline_->setEnabled(false);
    position_->setText(idleText_);
    rate_->clear();
  } else {
    const std::int64_t length = controller_.knownLength();
    timeline_->setEnabled(true);
    timeline_->setRange(
        0, static_cast<int>(std::min<std::int64_t>(length, std::numeric_limits<int>::max())));
    timeline_->setValue(static_cast<int>(controller_.position()));
    const QString total = controller_.lengthKnown()
                              ? locale.toString(static_cast<qlonglong>(length))
                              : tr("%1+").arg(locale.toString(static_cast<qlonglong>(length)));
    position_->setText(tr("Step %1 of %2 \u00b7 %3 triangles")
                           .arg(locale.toString(static_cast<qlonglong>(controller_.position())),
                                total,
                                locale.toString(controller_.operation().mesh().numTriangles())));
    rate_->setText(
        controller_.running() && controller_.lastFrameSteps() > 1
            ? tr("%1 a frame")
                  .arg(locale.toString(static_cast<qlonglong>(controller_.lastFrameSteps())))
            : QString());
  }
  position_->setToolTip(position_->text());
  updating_ = false;
}

}  // namespace fm::ui
