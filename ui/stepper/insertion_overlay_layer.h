#pragma once

#include <optional>

#include "core/mesh/tri_mesh.h"
#include "core/operation/step_event.h"
#include "ui/view/live_overlay_layer.h"
#include "ui/view/poly_actor.h"

namespace fm::ui {

// What one Delaunay step did, over the mesh: the inserted point ringed, the cavity its insertion
// emptied (red) and the fan of triangles made around it (green); for a refinement split, the
// encroached segment piece (thick, orange) or the bad triangle that asked for the point (thick,
// purple), and a refused circumcentre as a red point; for a recovered segment, the segment with
// the triangles it crossed and those made along it. Drawn over the view's cached scene (live),
// from the step's record alone.
class InsertionOverlayLayer : public LiveOverlayLayer {
  Q_OBJECT

 public:
  explicit InsertionOverlayLayer(QObject* parent = nullptr);
  ~InsertionOverlayLayer() override;

  void show(const StepEvent& event, const TriMesh& mesh);
  void clear();

  // What is marked, for tests: the point ringed; the cavity's and the fan's triangle counts.
  std::optional<Vec2> markedPoint() const { return markedPoint_; }
  int cavityTriangles() const { return cavityTriangles_; }
  int fanTriangles() const { return fanTriangles_; }
  bool segmentMarked() const { return segmentMarked_; }
  bool badTriangleMarked() const { return badTriangleMarked_; }

 protected:
  std::vector<PolyActor*> actors() override;

 private:
  PolyActor cavity_;
  PolyActor fan_;
  PolyActor segment_;
  PolyActor badTriangle_;
  PolyActor point_;
  PolyActor refused_;
  std::optional<Vec2> markedPoint_;
  int cavityTriangles_ = 0;
  int fanTriangles_ = 0;
  bool segmentMarked_ = false;
  bool badTriangleMarked_ = false;
};

}  // namespace fm::ui
