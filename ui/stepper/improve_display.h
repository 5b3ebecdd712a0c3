#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <cstdint>
#include <vector>

#include "core/mesh/tri_mesh.h"
#include "core/operation/step_event.h"

namespace fm::ui {

class Document;
class ImproveOverlayLayer;
class MeshLayer;
class StepController;
class VtkView;

// Shows the Improve dock's run in the view while it is open: the mesh layer draws the run's own
// mesh and is told, each frame, only what the frame's steps changed (a moved vertex: its point
// and its triangles; a flip: its two triangles; a cleanup edit: the triangles it names), and an
// overlay marks what the current step did. A jump on the timeline, or a frame that changed most
// of the mesh, redraws the mesh whole. When the run closes the layer draws the document's mesh.
class ImproveDisplay : public QObject {
  Q_OBJECT

 public:
  ImproveDisplay(StepController& controller, Document& document, VtkView& view,
                 MeshLayer& meshLayer, QObject* parent = nullptr);
  ~ImproveDisplay() override;

  ImproveOverlayLayer& overlay() { return *overlay_; }
  // Frames drawn by telling the mesh layer what changed, and by redrawing it whole.
  long updates() const { return updates_; }
  long rebuilds() const { return rebuilds_; }

 private:
  // The controller's check after every step it takes forwards: what the step changed.
  void observe(const StepEvent& event);
  void addFan(const TriMesh& mesh, int v);
  void addTriangle(const TriMesh& mesh, int t);
  void draw();
  void rebuild(const TriMesh& mesh);
  void end();

  StepController& controller_;
  Document& document_;
  VtkView& view_;
  MeshLayer& meshLayer_;
  ImproveOverlayLayer* overlay_;
  std::vector<int> vertexTriangle_;  // one triangle around each vertex of the mesh drawn
  std::vector<int> fan_;
  // Changed since the last frame.
  std::vector<int> points_;
  std::vector<int> triangles_;
  std::int64_t drawnPosition_ = -1;
  std::int64_t observed_ = 0;  // steps observed since the last frame
  bool overflow_ = false;      // the next frame redraws the whole mesh
  long updates_ = 0;
  long rebuilds_ = 0;
  QElapsedTimer rebuildClock_;  // since the mesh was last drawn whole
};

}  // namespace fm::ui
