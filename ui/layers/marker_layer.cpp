#include "ui/layers/marker_layer.h"

#include <vtkActor2D.h>
#include <vtkLabelPlacementMapper.h>
#include <vtkPointData.h>
#include <vtkPointSetToLabelHierarchy.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <vtkStringArray.h>
#include <vtkTextProperty.h>

#include "ui/style/colours.h"
#include "ui/view/vtk_helpers.h"
#include "ui/view/vtk_view.h"

namespace fm::ui {

namespace {
const Domain kNoDomain;
}  // namespace

MarkerLayer::MarkerLayer(QObject* parent) : ViewLayer(parent), domain_(&kNoDomain) {
  for (const QColor& c : colours::kMarkers) {
    auto actor = std::make_unique<PolyActor>(PolyActor::Kind::Lines, c, layer_depth::kMarkers);
    actor->setSize(3.0);
    lines_.push_back(std::move(actor));
  }
  labelHierarchy_->SetInputData(labelPoints_);
  labelHierarchy_->SetLabelArrayName("labels");
  vtkTextProperty* text = labelHierarchy_->GetTextProperty();
  setColour(text, colours::kText);
  text->SetFontSize(11);
  text->BoldOn();
  text->ShadowOff();
  text->SetJustificationToCentered();
  text->SetVerticalJustificationToCentered();
  // The text's own background: the mapper's label shapes sit off the centred text in VTK 9.1.
  text->SetBackgroundColor(1.0, 1.0, 1.0);
  text->SetBackgroundOpacity(0.85);
  labelMapper_->SetInputConnection(labelHierarchy_->GetOutputPort());
  labelActor_->SetMapper(labelMapper_);

  rebuild();
}

void MarkerLayer::setDomain(const Domain& domain) {
  domain_ = &domain;
  rebuild();
}

MarkerLayer::~MarkerLayer() = default;

void MarkerLayer::attach(VtkView& view) {
  view_ = &view;
  for (auto& a : lines_) a->addTo(view.renderer());
  view.renderer()->AddActor2D(labelActor_);
  updateActors();
}

void MarkerLayer::detach(VtkView& view) {
  for (auto& a : lines_) a->removeFrom(view.renderer());
  view.renderer()->RemoveActor2D(labelActor_);
  view_ = nullptr;
}

void MarkerLayer::viewChanged(const VtkView& view) {
  for (auto& a : lines_) a->setDevicePixelRatio(view.devicePixelRatioF());
  labelHierarchy_->GetTextProperty()->SetFontSize(
      static_cast<int>(std::lround(11 * view.devicePixelRatioF())));
}

void MarkerLayer::rebuild() {
  // Edits made while hidden are drawn when the layer is turned on again.
  if (!isVisible()) {
    dirty_ = true;
    return;
  }
  dirty_ = false;
  const Domain& d = *domain_;
  const size_t colours = lines_.size();
  std::vector<std::vector<Vec2>> pts(colours);
  std::vector<std::vector<int>> ids(colours);
  vtkNew<vtkPoints> labelPositions;
  vtkNew<vtkStringArray> labels;
  labels->SetName("labels");
  const int n = static_cast<int>(d.vertices.size());
  for (const Segment& s : d.segments) {
    if (s.marker == 0 || s.a < 0 || s.b < 0 || s.a >= n || s.b >= n) continue;
    const size_t c =
        static_cast<size_t>(((s.marker % static_cast<int>(colours)) + static_cast<int>(colours)) %
                            static_cast<int>(colours));
    ids[c].push_back(static_cast<int>(pts[c].size()));
    pts[c].push_back(d.point(s.a));
    ids[c].push_back(static_cast<int>(pts[c].size()));
    pts[c].push_back(d.point(s.b));
    const Vec2 mid = 0.5 * (d.point(s.a) + d.point(s.b));
    labelPositions->InsertNextPoint(mid.x(), mid.y(), layer_depth::kMarkers);
    labels->InsertNextValue(std::to_string(s.marker));
  }
  for (size_t c = 0; c < colours; ++c) lines_[c]->setGeometry(pts[c], ids[c]);
  labelPoints_->SetPoints(labelPositions);
  labelPoints_->GetPointData()->AddArray(labels);
  labelPoints_->Modified();
  updateActors();
  emit changed();
}

void MarkerLayer::updateActors() {
  for (auto& a : lines_) a->setVisible(isVisible());
  labelActor_->SetVisibility(isVisible() && labelPoints_->GetNumberOfPoints() > 0);
}

void MarkerLayer::applyVisibility() {
  if (isVisible() && dirty_)
    rebuild();
  else
    updateActors();
}

}  // namespace fm::ui
