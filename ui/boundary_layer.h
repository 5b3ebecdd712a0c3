#pragma once

#include <vtkNew.h>

#include <QVector>
#include <memory>
#include <vector>

#include "core/domain/domain_issue.h"
#include "ui/domain_selection.h"
#include "ui/poly_actor.h"
#include "ui/view_layer.h"

class vtkPoints;

namespace fm::ui {

class Document;

// The domain being edited: segments, vertices, hole and region points, per-vertex target sizes
// (a circle of that diameter), the selection, and the validation findings (in red).
// Moving vertices only updates their coordinates; structural edits rebuild the cells.
class BoundaryLayer : public ViewLayer {
  Q_OBJECT

 public:
  explicit BoundaryLayer(const Document& document, QObject* parent = nullptr);
  ~BoundaryLayer() override;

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
  void onVerticesMoved(const QVector<int>& vertices);
  void updatePoints();
  void rebuildSelection();
  void rebuildIssues();
  void rebuildGlyphs();
  void rebuildTargetSizes();
  bool verticesReadable() const;
  std::vector<PolyActor*> actors() const;

  const Document& document_;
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
