#pragma once

#include <QString>
#include <QWidget>

class QAction;
class QLabel;
class QSlider;
class QSpinBox;

namespace fm::ui {

class StepController;

// The step controls of one StepController, for any operation: its step actions as buttons (three
// to a row), checkable actions as check boxes under them, Step ×N's count, the play speed (a log
// slider from 1 to 5000 steps per second), "run to step k", and the timeline slider that scrubs
// to any step reached so far (and the whole run once its end is known), with the position and
// the steps of the last frame. The Step Controls dock is one; the Improve dock shows another.
class StepPanel : public QWidget {
  Q_OBJECT

 public:
  struct Options {
    QList<QAction*> toggles;  // shown as check boxes under the buttons ("Follow the step")
    bool stepCount = true;    // the count of Step ×N
    bool runTo = true;        // "run to step k"
    bool stretch = true;      // a stretch under the controls, for a dock of its own
    QString idleText;         // the position line without a session
  };

  // actions: the buttons in reading order (the Step Controls dock's are reset, back, step,
  // stepMany, play, runToEnd).
  StepPanel(StepController& controller, const QList<QAction*>& actions, const Options& options,
            QWidget* parent = nullptr);

  int stepCount() const;
  QSlider* timeline() const { return timeline_; }
  QSlider* speedSlider() const { return speed_; }
  // Moves the speed slider (and so the controller's speed) to the tick nearest this speed.
  void setSpeed(double stepsPerSecond);

 public slots:
  void refresh();

 private:
  void speedChanged(int value);

  StepController& controller_;
  QString idleText_;
  QSpinBox* count_ = nullptr;
  QSlider* speed_;
  QLabel* speedLabel_;
  QSlider* timeline_;
  QLabel* position_;
  QSpinBox* target_ = nullptr;
  QLabel* rate_;
  bool updating_ = false;
};

}  // namespace fm::ui
