#pragma once

#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>
#include <array>
#include <memory>
#include <optional>

#include "core/improve/improvement.h"

class QAction;
class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QProgressBar;
class QSettings;
class QSpinBox;

namespace fm::ui {

class BeforeAfterHistogram;
class Document;
class StepController;
class StepPanel;

// The Improve dock: one improvement operation (a smoothing, a flip pass or the cleanup) with its
// options, run on the document's mesh by the same step controls as the front: step, back, play
// at a speed, run to the end, reset, and the timeline to scrub. A run opens with its first step
// and stays open (the view shows it; the document keeps the mesh before it) until Apply makes
// it, as far as it got, one undoable command; a run is dropped when the document's mesh changes
// under it. The histogram overlays the radius ratios before the run and
// now, over a table of the quality before and now and the counts of what the run did.
class ImprovePanel : public QWidget {
  Q_OBJECT

 public:
  explicit ImprovePanel(Document& document, QWidget* parent = nullptr);
  ~ImprovePanel() override;

  // The one-stage improvement the controls describe.
  ImproveOptions plan() const;
  // A run is open: from its first step until it is applied or dropped.
  bool isOpen() const;
  bool isPlaying() const;
  // The report of the open run at its current step, else of the last one applied (none before
  // the first).
  std::optional<ImproveReport> report() const;
  const BeforeAfterHistogram& histogram() const { return *histogram_; }
  StepController& controller() { return *controller_; }
  StepPanel& controls() { return *controls_; }

  // Chooses the operation by its core name: "smart", "delaunay", "cleanup", ...
  void setOperation(const QString& name);
  void setIterations(int sweeps);
  void setSpeed(double stepsPerSecond);
  // The last operation, its options and the speed, in the settings' "improve" group.
  void readSettings(QSettings& settings);
  void writeSettings(QSettings& settings) const;

 public slots:
  // Opens a run on the document's mesh unless one is open; false (and a status message) when
  // there is no mesh to improve.
  bool open();
  void step();
  void play();
  void runToEnd();
  // The open run as far as it got becomes one undoable command (none at its start); the run
  // closes.
  void apply();

 signals:
  void status(const QString& message);
  void openChanged(bool open);
  // A run is about to open and take the view (whatever else it showed ends first).
  void runStarting();

 private:
  struct Session;

  const Improvement& improvement() const;
  void close(const QString& why);
  void onStepped();
  void onDocumentMeshChanged();
  void updateOptionsShown();
  void updateActions();
  // The histogram and the table follow the run at most every kReportRefreshMs while it runs.
  void refreshReportSoon();
  void refreshReport();
  void updateReport();

  Document& document_;
  StepController* controller_;
  std::unique_ptr<Session> session_;
  std::optional<ImproveReport> lastReport_;
  bool settingMesh_ = false;  // the document's mesh changes because of this panel
  QElapsedTimer reportClock_;
  QTimer reportTimer_;

  QComboBox* operation_;
  QFormLayout* form_;
  QSpinBox* iterations_;
  QComboBox* boundary_;
  QCheckBox* collapse_;
  QDoubleSpinBox* tinyEdgeRatio_;
  QCheckBox* valence3_;
  QCheckBox* balance_;
  QAction* reset_;
  QAction* back_;
  QAction* step_;
  QAction* play_;
  QAction* runToEnd_;
  QAction* apply_;
  StepPanel* controls_;
  QProgressBar* progress_;
  BeforeAfterHistogram* histogram_;
  // The report: one row per measure, before and after.
  static constexpr int kReportRows = 6;
  QWidget* report_;
  std::array<QLabel*, kReportRows> measureCells_{};
  std::array<QLabel*, kReportRows> beforeCells_{};
  std::array<QLabel*, kReportRows> afterCells_{};
  QLabel* counts_;
};

}  // namespace fm::ui
