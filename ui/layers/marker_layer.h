#pragma once

#include <vtkNew.h>

#include <memory>
#include <vector>

#include "core/domain/domain.h"
#include "ui/view/poly_actor.h"
#include "ui/view/view_layer.h"

class vtkActor2D;
class vtkLabelPlacementMapper;
class vtkPointSetToLabelHierarchy;
class vtkPolyData;

namespace fm::ui {

// Boundary markers: each marked segment in its marker's colour, with the marker's number at the
// segment's middle (labels that would overlap are left out).
class MarkerLayer : public ViewLayer {
  Q_OBJECT

 public:
  explicit MarkerLayer(QObject* parent = nullptr);
  ~MarkerLayer() override;

  // The domain to draw (it must outlive the layer or be replaced).
  void setDomain(const Domain& domain);
  // Its segments, markers or vertex positions changed.
  void domainChanged() { rebuild(); }

  void attach(VtkView& view) override;
  void detach(VtkView& view) override;
  void viewChanged(const VtkView& view) override;

 protected:
  void applyVisibility() override;

 private:
  void rebuild();
  void updateActors();

  const Domain* domain_;
  std::vector<std::unique_ptr<PolyActor>> lines_;  // one per marker colour
  vtkNew<vtkPolyData> labelPoints_;
  vtkNew<vtkPointSetToLabelHierarchy> labelHierarchy_;
  vtkNew<vtkLabelPlacementMapper> labelMapper_;
  vtkNew<vtkActor2D> labelActor_;
  VtkView* view_ = nullptr;
  bool dirty_ = true;
};

}  // namespace fm::ui
