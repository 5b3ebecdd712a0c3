#include "ui/view/poly_actor.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTypeInt32Array.h>

#include "ui/view/vtk_helpers.h"

namespace fm::ui {

PolyActor::PolyActor(Kind kind, const QColor& colour, double depth) : kind_(kind) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  data_->SetPoints(points);
  switch (kind_) {
    case Kind::Points:
      data_->SetVerts(cells_);
      break;
    case Kind::Lines:
      data_->SetLines(cells_);
      break;
    case Kind::Triangles:
      data_->SetPolys(cells_);
      break;
  }
  mapper_->SetInputData(data_);
  mapper_->ScalarVisibilityOff();
  actor_->SetMapper(mapper_);
  actor_->SetPosition(0, 0, depth);
  actor_->PickableOff();
  vtkProperty* p = actor_->GetProperty();
  p->LightingOff();
  if (kind_ == Kind::Points) p->RenderPointsAsSpheresOn();
  setColour(colour);
  applySize();
}

PolyActor::~PolyActor() = default;

void PolyActor::addTo(vtkRenderer* renderer) const {
  renderer->AddActor(actor_);
}
void PolyActor::removeFrom(vtkRenderer* renderer) const {
  renderer->RemoveActor(actor_);
}

void PolyActor::setSharedPoints(vtkPoints* points) {
  data_->SetPoints(points);
  data_->Modified();
}

void PolyActor::setCells(const std::vector<int>& ids) {
  vtkNew<vtkTypeInt32Array> connectivity;
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(ids.size()));
  for (size_t i = 0; i < ids.size(); ++i) connectivity->SetValue(static_cast<vtkIdType>(i), ids[i]);
  cells_->SetData(static_cast<vtkIdType>(kind_), connectivity);
  data_->Modified();
  actor_->SetVisibility(visible_ && !ids.empty());
}

void PolyActor::setGeometry(const std::vector<Vec2>& points, const std::vector<int>& ids) {
  vtkNew<vtkPoints> own;
  own->SetDataTypeToDouble();
  own->SetNumberOfPoints(static_cast<vtkIdType>(points.size()));
  for (size_t i = 0; i < points.size(); ++i)
    own->SetPoint(static_cast<vtkIdType>(i), points[i].x(), points[i].y(), 0.0);
  data_->SetPoints(own);
  setCells(ids);
}

void PolyActor::clear() {
  setCells({});
}

bool PolyActor::empty() const {
  return cells_->GetNumberOfCells() == 0;
}

void PolyActor::pointsModified() {
  data_->GetPoints()->Modified();
  data_->Modified();
}

void PolyActor::setColour(const QColor& colour) {
  fm::ui::setColour(actor_->GetProperty(), colour);
}

void PolyActor::setSize(double logicalPixels) {
  size_ = logicalPixels;
  applySize();
}

void PolyActor::setDevicePixelRatio(double dpr) {
  if (dpr == dpr_) return;
  dpr_ = dpr;
  applySize();
}

void PolyActor::applySize() {
  const auto px = static_cast<float>(size_ * dpr_);
  if (kind_ == Kind::Points)
    actor_->GetProperty()->SetPointSize(px);
  else
    actor_->GetProperty()->SetLineWidth(px);
}

void PolyActor::setVisible(bool visible) {
  visible_ = visible;
  actor_->SetVisibility(visible_ && !empty());
}

void PolyActor::setOpacity(double opacity) {
  actor_->GetProperty()->SetOpacity(opacity);
}

}  // namespace fm::ui
