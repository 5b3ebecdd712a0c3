#pragma once

#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>
#include <array>
#include <memory>
#include <optional>

#include "core/improve/improvement.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QProgressBar;
class QSettings;
class QPushButton;
class QSpinBox;

namespace fm::ui {

class BeforeAfterHistogram;
class Document;

// The Improve dock: one improvement operation (a smoothing, a flip pass or the cleanup) with its
// options, run on the document's mesh. Run goes to the end in short time slices; Step does one
// vertex move or flip; Animate steps on a timer and shows the mesh as it goes. Whatever a run
// did, finished or stopped, becomes one undoable command. The histogram overlays the radius
// ratios before the run and now.
class ImprovePanel : public QWidget {
  Q_OBJECT

 public:
  explicit ImprovePanel(Document& document, QWidget* parent = nullptr);
  ~ImprovePanel() override;

  // The one-stage improvement the controls describe.
  ImproveOptions plan() const;
  // A run is open: stepped, animating or running.
  bool isOpen() const { return session_ != nullptr; }
  bool isAnimating() const { return mode_ == Mode::Animating; }
  // The report of the open run, else of the last one (none before the first run).
  std::optional<ImproveReport> report() const;
  const BeforeAfterHistogram& histogram() const { return *histogram_; }

  // Chooses the operation by its core name: "smart", "delaunay", "cleanup", ...
  void setOperation(const QString& name);
  void setIterations(int sweeps);
  void setStepsPerFrame(int steps);
  // The last operation and its options, in the settings' "improve" group.
  void readSettings(QSettings& settings);
  void writeSettings(QSettings& settings) const;

 public slots:
  void run();
  void step();
  void toggleAnimation();
  // Ends the open run here: what it did so far becomes one undoable command.
  void stop();

 signals:
  void status(const QString& message);
  void openChanged(bool open);

 private:
  enum class Mode { Idle, Stepping, Animating, Running };
  struct Session;

  bool openSession();
  void advance();
  void showWork();
  void finish();
  void abandon(const QString& why);
  void onDocumentMeshChanged();
  void updateOptionsShown();
  void updateEnabled();
  void updateReport();
  void setMode(Mode mode);

  Document& document_;
  std::unique_ptr<Session> session_;
  std::optional<ImproveReport> lastReport_;
  Mode mode_ = Mode::Idle;
  QTimer timer_;
  bool settingMesh_ = false;  // the document's mesh changes because of this panel

  QComboBox* operation_;
  QFormLayout* form_;
  QSpinBox* iterations_;
  QComboBox* boundary_;
  QCheckBox* collapse_;
  QDoubleSpinBox* tinyEdgeRatio_;
  QCheckBox* valence3_;
  QCheckBox* balance_;
  QSpinBox* stepsPerFrame_;
  QPushButton* runButton_;
  QPushButton* stepButton_;
  QPushButton* animateButton_;
  QPushButton* stopButton_;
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
