#pragma once

#include <vtkNew.h>

#include <QVector>
#include <memory>
#include <vector>

#include "core/domain/domain.h"
#include "core/domain/domain_issue.h"
#include "ui/document/domain_selection.h"
#include "ui/view/poly_actor.h"
#include "ui/view/view_layer.h"

class vtkPoints;

namespace fm::ui {

// The domain being edited: segments, vertices, hole and region points, per-vertex target sizes
// (a circle of that diameter), the selection, and the validation findings (in red).
// It draws the domain it is given and is told how it changed: moving vertices only updates
// their coordinates; structural edits rebuild the cells.
class BoundaryLayer : public ViewLayer {
  Q_OBJECT

 public:
  explicit BoundaryLayer(QObject* parent = nullptr);
  ~BoundaryLayer() override;

  // The domain to draw (it must outlive the layer or be replaced); rebuilds everything.
  void setDomain(const Domain& domain);
  // The domain's structure changed (vertices, segments, holes or regions added or removed).
  void domainChanged();
  // Only these vertices moved.
  void verticesMoved(const QVector<int>& vertices);
  void targetSizesChanged();

  void setSelection(const DomainSelection& selection);
  void setIssues(const std::vector<DomainIssue>& issues);
  void setVerticesVisible(bool visible);
  bool verticesVisible() const { return verticesVisible_; }
  void setTargetSizesVisible(bool visible);
  bool targetSizesVisible() const { return targetSizesVisible_; }

  void attach(VtkView& view) override;
  void detach(VtkView& view) override;
  void viewChanged(const VtkView& view) override;
  BBox bounds() const override;

 protected:
  void applyVisibility() override;

 private:
  void rebuild();
  void updatePoints();
  void rebuildSelection();
  void rebuildIssues();
  void rebuildGlyphs();
  void rebuildTargetSizes();
  bool verticesReadable() const;
  std::vector<PolyActor*> actors() const;

  const Domain* domain_;
  vtkNew<vtkPoints> points_;
  PolyActor segments_;
  PolyActor vertices_;
  PolyActor targetSizes_;
  PolyActor holes_;
  PolyActor regions_;
  PolyActor issueSegments_;
  PolyActor issueVertices_;
  PolyActor warningSegments_;
  PolyActor issuePoints_;
  PolyActor selectedSegments_;
  PolyActor selectedVertices_;
  PolyActor selectedHoles_;
  DomainSelection selection_;
  std::vector<DomainIssue> issues_;
  bool verticesVisible_ = true;
  bool targetSizesVisible_ = true;
  double worldPerPixel_ = 1.0;
  double meanSegmentLength_ = 0.0;
  double dpr_ = 1.0;
};

}  // namespace fm::ui
