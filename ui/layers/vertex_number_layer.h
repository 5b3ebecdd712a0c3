#pragma once

#include <vtkNew.h>

#include <vector>

#include "core/domain/domain.h"
#include "ui/view/view_layer.h"

class vtkActor2D;
class vtkLabelPlacementMapper;
class vtkPointSetToLabelHierarchy;
class vtkPolyData;

namespace fm::ui {

// The domain's vertex numbers as labels beside the vertices, as its file numbers them (from its
// idBase), once the view is zoomed in to at most kMaxLabels vertices; labels that would overlap
// are left out. The labels are 2D overlays: drawing them never redraws the cached scene.
class VertexNumberLayer : public ViewLayer {
  Q_OBJECT

 public:
  static constexpr int kMaxLabels = 250;

  explicit VertexNumberLayer(QObject* parent = nullptr);
  ~VertexNumberLayer() override;

  // The domain to label (it must outlive the layer or be replaced).
  void setDomain(const Domain& domain);
  // Vertices were added, removed or moved.
  void domainChanged();

  // The vertices labelled now (for tests).
  const std::vector<int>& labelled() const { return labelled_; }

  void attach(VtkView& view) override;
  void detach(VtkView& view) override;
  void viewChanged(const VtkView& view) override;
  bool isLive() const override { return true; }

 protected:
  void applyVisibility() override;

 private:
  void rebuild(bool force);

  const Domain* domain_;
  const VtkView* view_ = nullptr;
  std::vector<int> labelled_;
  double worldPerPixel_ = 0.0;  // the scale the labels' offsets were made for
  vtkNew<vtkPolyData> labelPoints_;
  vtkNew<vtkPointSetToLabelHierarchy> labelHierarchy_;
  vtkNew<vtkLabelPlacementMapper> labelMapper_;
  vtkNew<vtkActor2D> labelActor_;
};

}  // namespace fm::ui
