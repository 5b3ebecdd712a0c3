#pragma once

#include <QColor>
#include <QWidget>
#include <memory>
#include <optional>

#include "core/domain/domain.h"
#include "core/mesh/tri_mesh.h"
#include "core/pipeline/mesh_options.h"
#include "core/quality/quality_stats.h"
#include "ui/compare/compare_choice.h"
#include "ui/compare/compare_stats.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;

namespace fm::ui {

class BoundaryLayer;
class MeshJob;
class MeshLayer;
class VtkView;

// One side of the compare view: the mesher and its options above, its mesh coloured by quality
// in a view of its own, and a line saying what the run made or why it failed. It meshes a copy of
// the domain off the GUI thread (MeshJob) and keeps the result to itself.
class CompareSide : public QWidget {
  Q_OBJECT

 public:
  // `colour` tags the side in the view's histogram and table.
  CompareSide(const QColor& colour, QWidget* parent = nullptr);
  ~CompareSide() override;

  void setOptions(const CompareSideOptions& options);
  CompareSideOptions options() const;
  QString label() const { return compareSideLabel(options()); }
  QColor colour() const { return colour_; }

  // Meshes `domain` with the side's choice over `base` (the document's options); false when it
  // cannot start (an empty domain, a run going), with the reason shown.
  bool start(const Domain& domain, const MeshOptions& base);
  void cancel();
  bool isRunning() const;
  // The boundary the view draws under the mesh (an empty domain shows nothing).
  void showDomain(const Domain& domain);
  // The mesh shown was made from another domain than the document's now.
  void setStale(bool stale);

  // The last finished run: its mesh (null when it failed), the domain it meshed (the input with
  // its split segments), its figures, and the error when it did not succeed.
  const std::shared_ptr<const TriMesh>& mesh() const { return mesh_; }
  const std::shared_ptr<const Domain>& meshedDomain() const { return meshedDomain_; }
  const std::optional<CompareStats>& stats() const { return stats_; }
  const QualityHistogram& histogram() const { return histogram_; }
  const QString& error() const { return error_; }
  bool hasResult() const { return mesh_ != nullptr || !error_.isEmpty(); }

  VtkView& view() { return *view_; }
  MeshLayer& meshLayer() { return *meshLayer_; }
  // The line under the options: the run's outcome or error.
  QString statusText() const;

 signals:
  // The user changed the mesher or its options.
  void optionsEdited();
  void finished();

 private:
  void onFinished();
  void updateEnabled();
  void showStatus(const QString& text, bool isError);

  QColor colour_;
  QComboBox* choice_ = nullptr;
  QComboBox* sizeMode_ = nullptr;
  QDoubleSpinBox* sizeH_ = nullptr;
  QLabel* sizeNote_ = nullptr;
  QLabel* minAngleLabel_ = nullptr;
  QDoubleSpinBox* minAngle_ = nullptr;
  QLabel* status_ = nullptr;
  VtkView* view_ = nullptr;
  MeshLayer* meshLayer_ = nullptr;
  BoundaryLayer* boundaryLayer_ = nullptr;
  MeshJob* job_ = nullptr;
  bool updating_ = false;

  std::shared_ptr<const TriMesh> mesh_;
  std::shared_ptr<const Domain> meshedDomain_;
  std::optional<CompareStats> stats_;
  QualityHistogram histogram_;
  QString error_;
};

}  // namespace fm::ui
