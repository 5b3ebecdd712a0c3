#include "ui/layers/vertex_number_layer.h"

#include <vtkActor2D.h>
#include <vtkLabelPlacementMapper.h>
#include <vtkPointData.h>
#include <vtkPointSetToLabelHierarchy.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <vtkStringArray.h>
#include <vtkTextProperty.h>

#include <cmath>
#include <string>

#include "ui/style/colours.h"
#include "ui/view/vtk_helpers.h"
#include "ui/view/vtk_view.h"

namespace fm::ui {

namespace {
const Domain kNoDomain;
constexpr int kFontSize = 10;
}  // namespace

VertexNumberLayer::VertexNumberLayer(QObject* parent) : ViewLayer(parent), domain_(&kNoDomain) {
  labelHierarchy_->SetInputData(labelPoints_);
  labelHierarchy_->SetLabelArrayName("labels");
  vtkTextProperty* text = labelHierarchy_->GetTextProperty();
  setColour(text, colours::kText);
  text->SetFontSize(kFontSize);
  text->ShadowOff();
  // The placement mapper centres each label on its point: the points sit beside the vertices.
  text->SetJustificationToCentered();
  text->SetVerticalJustificationToCentered();
  text->SetBackgroundColor(1.0, 1.0, 1.0);
  text->SetBackgroundOpacity(0.75);
  labelMapper_->SetInputConnection(labelHierarchy_->GetOutputPort());
  labelActor_->SetMapper(labelMapper_);
  labelActor_->SetVisibility(false);
  setVisible(false);
}

VertexNumberLayer::~VertexNumberLayer() = default;

void VertexNumberLayer::setDomain(const Domain& domain) {
  domain_ = &domain;
  rebuild(true);
}

void VertexNumberLayer::domainChanged() {
  rebuild(true);
}

void VertexNumberLayer::attach(VtkView& view) {
  view_ = &view;
  view.renderer()->AddActor2D(labelActor_);
  rebuild(true);
}

void VertexNumberLayer::detach(VtkView& view) {
  view.renderer()->RemoveActor2D(labelActor_);
  view_ = nullptr;
}

void VertexNumberLayer::viewChanged(const VtkView& view) {
  labelHierarchy_->GetTextProperty()->SetFontSize(
      static_cast<int>(std::lround(kFontSize * view.devicePixelRatioF())));
  rebuild(false);
}

void VertexNumberLayer::applyVisibility() {
  rebuild(true);
}

void VertexNumberLayer::rebuild(bool force) {
  std::vector<int> shown;
  if (isVisible() && view_) {
    const BBox box = view_->visibleBox();
    const Domain& d = *domain_;
    for (int v = 0; v < static_cast<int>(d.vertices.size()); ++v) {
      if (!box.contains(d.point(v))) continue;
      // Too many to read: none until the view is zoomed in further.
      if (static_cast<int>(shown.size()) == kMaxLabels) {
        shown.clear();
        break;
      }
      shown.push_back(v);
    }
  }
  const double wpp = view_ ? view_->worldPerPixel() : 0.0;
  if (!force && shown == labelled_ && wpp == worldPerPixel_) return;
  labelled_ = std::move(shown);
  worldPerPixel_ = wpp;
  vtkNew<vtkPoints> positions;
  vtkNew<vtkStringArray> labels;
  labels->SetName("labels");
  for (int v : labelled_) {
    const std::string label = std::to_string(v + domain_->idBase);
    // Up and to the right of the vertex, clear of its dot: half the label's width (about 3.5 px
    // a digit) and a few pixels more.
    const double dx = (6.0 + 3.5 * static_cast<double>(label.size())) * wpp;
    const Vec2 p = domain_->point(v) + Vec2(dx, 9.0 * wpp);
    positions->InsertNextPoint(p.x(), p.y(), layer_depth::kBoundaryVertices);
    labels->InsertNextValue(label);
  }
  labelPoints_->SetPoints(positions);
  labelPoints_->GetPointData()->AddArray(labels);
  labelPoints_->Modified();
  labelActor_->SetVisibility(!labelled_.empty());
  emit changed();
}

}  // namespace fm::ui
