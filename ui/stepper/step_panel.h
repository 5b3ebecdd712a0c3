#pragma once

#include <QWidget>

class QAction;
class QLabel;
class QSlider;
class QSpinBox;

namespace fm::ui {

class StepController;

// The Step controls dock: the step actions as buttons, Step xN's count, the play speed (a log
// slider from 1 to 5000 steps per second), "run to step k", and the timeline slider that
// scrubs to any step reached so far (and the whole run once its end is known).
class StepPanel : public QWidget {
  Q_OBJECT

 public:
  // actions: step, stepMany, play, back, reset, runToEnd, in that order; toggles: checkable
  // actions shown as check boxes under the buttons ("Follow the step").
  StepPanel(StepController& controller, const QList<QAction*>& actions,
            const QList<QAction*>& toggles = {}, QWidget* parent = nullptr);

  int stepCount() const;
  QSlider* timeline() const { return timeline_; }
  QSlider* speedSlider() const { return speed_; }

 public slots:
  void refresh();

 private:
  void speedChanged(int value);

  StepController& controller_;
  QSpinBox* count_;
  QSlider* speed_;
  QLabel* speedLabel_;
  QSlider* timeline_;
  QLabel* position_;
  QSpinBox* target_;
  QLabel* rate_;
  bool updating_ = false;
};

}  // namespace fm::ui
