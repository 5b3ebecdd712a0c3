#pragma once

#include <optional>
#include <utility>

#include "core/mesh/tri_mesh.h"
#include "core/operation/step_event.h"
#include "ui/view/live_overlay_layer.h"
#include "ui/view/poly_actor.h"

namespace fm::ui {

// What one improvement step did, over the mesh: a moved vertex ringed at its new place with the
// path it moved along (a refused move ringed in red where it stayed), a flipped edge as the quad
// with the old diagonal in red and the new one in green, an edge collapse as the point the two
// vertices merged into, a removed vertex as a red point. Drawn over the view's cached scene
// (live), rebuilt per frame from the step's record alone.
class ImproveOverlayLayer : public LiveOverlayLayer {
  Q_OBJECT

 public:
  explicit ImproveOverlayLayer(QObject* parent = nullptr);
  ~ImproveOverlayLayer() override;

  // The step that led to the mesh as it is now (monostate: nothing to mark).
  void show(const StepEvent& event, const TriMesh& mesh);
  void clear();

  // What is marked, for tests: the vertex ringed, the new diagonal of a flip.
  std::optional<Vec2> markedPoint() const { return markedPoint_; }
  std::optional<std::pair<int, int>> markedEdge() const { return markedEdge_; }

 protected:
  std::vector<PolyActor*> actors() override;

 private:
  PolyActor path_;
  PolyActor quad_;
  PolyActor oldEdge_;
  PolyActor newEdge_;
  PolyActor ring_;
  PolyActor refused_;
  std::optional<Vec2> markedPoint_;
  std::optional<std::pair<int, int>> markedEdge_;
};

}  // namespace fm::ui
