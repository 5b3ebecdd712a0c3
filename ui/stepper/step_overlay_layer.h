#pragma once

#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <QMargins>
#include <QRectF>
#include <array>
#include <memory>
#include <vector>

#include "core/front/front_check.h"
#include "core/mesh/tri_mesh.h"
#include "core/operation/step_event.h"
#include "ui/stepper/front_step_phase.h"
#include "ui/stepper/step_legend.h"
#include "ui/view/poly_actor.h"
#include "ui/view/view_layer.h"

class vtkTextActor;

namespace fm::ui {

// What one advancing-front step shows over the mesh: the front (oriented edges with inward
// ticks) and the queue's head, the base edge AB, Opt, the candidate ball at each radius tried,
// every candidate coloured by its verdict with its number (the Inspector's row), the sides of a
// candidate rejected for crossing the front with the crossings marked, the new triangle and the
// front edges the step removed and added, and the front problems found. The phase limits what
// is shown, for the teaching panel's walk through a step. Everything is rebuilt per frame from
// the step record and the front, O(front), never from the mesh.
class StepOverlayLayer : public ViewLayer {
  Q_OBJECT

 public:
  explicit StepOverlayLayer(QObject* parent = nullptr);
  ~StepOverlayLayer() override;

  struct State {
    const TriMesh* mesh = nullptr;
    std::vector<DirectedEdge> front;  // after the step
    DirectedEdge queueHead{-1, -1};   // the next step's base edge
    const FrontStep* step = nullptr;  // the step just taken, if any
    StepPhase phase = StepPhase::UpdateFront;
    int selectedCandidate = -1;
    std::vector<FrontProblem> problems;
  };
  void setState(const State& state);
  void clearAll();

  // The candidate drawn with a ring, -1 when none (what the Inspector's click selected).
  int selectedCandidate() const { return selected_; }
  int labelCount() const { return static_cast<int>(labels_.size()); }
  // The labels drawn, as boxes in logical pixels (relative positions only): those that would
  // have covered a label of higher priority are left out.
  const std::vector<QRectF>& labelBoxes() const { return labelBoxes_; }
  // Points where a rejected candidate's sides cross the front, as drawn.
  int crossingMarks() const { return crossingMarks_; }
  // The legend's entries for what is drawn.
  const StepLegendContent& legendContent() const { return legendContent_; }

  void setLabelsVisible(bool visible);
  void setFrontVisible(bool visible);

  void attach(VtkView& view) override;
  void detach(VtkView& view) override;
  void viewChanged(const VtkView& view) override;
  BBox bounds() const override { return bounds_; }
  QMargins fitMargins() const override;
  bool isLive() const override { return true; }
  // The room beside or below the step legend in the view's top-left corner (null: no legend),
  // which "fit to data" keeps the data out of.
  void setLegendRoom(const QMargins& room) { legendRoom_ = room; }
  const QMargins& legendRoom() const { return legendRoom_; }

 protected:
  void applyVisibility() override;

 private:
  struct Label {
    Vec2 at;
    QString text;
    QColor colour;
  };
  struct StepShapes;
  std::vector<PolyActor*> actors();
  void showFront(const TriMesh& mesh, const std::vector<DirectedEdge>& front);
  void addStep(const State& state, const std::vector<DirectedEdge>& front, StepShapes& shapes);
  void addCandidates(const State& state, const std::vector<DirectedEdge>& front,
                     StepShapes& shapes);
  void showStep(const StepShapes& shapes, int selectedCandidate);
  // Draws the problems' edges and points; true when there were any.
  bool showProblems(const TriMesh& mesh, const std::vector<FrontProblem>& problems);
  void placeLabels();

  PolyActor frontLines_;
  PolyActor frontTicks_;
  PolyActor queueHead_;
  PolyActor newTriangle_;
  PolyActor newTriangleOutline_;
  PolyActor removed_;
  PolyActor added_;
  PolyActor balls_;
  PolyActor trialSides_;
  PolyActor crossMarks_;
  PolyActor base_;
  PolyActor opt_;
  PolyActor selectedRing_;
  std::array<std::unique_ptr<PolyActor>, kVerdictCount> candidates_;  // by verdict
  PolyActor problemEdges_;
  PolyActor problemPoints_;

  std::vector<Label> labels_;
  std::vector<QRectF> labelBoxes_;
  std::vector<vtkSmartPointer<vtkTextActor>> textActors_;
  VtkView* view_ = nullptr;
  int selected_ = -1;
  int crossingMarks_ = 0;
  StepLegendContent legendContent_;
  double worldPerPixel_ = 0.0;
  double dpr_ = 1.0;
  QMargins legendRoom_;
  bool labelsWanted_ = true;
  bool frontWanted_ = true;
  BBox bounds_;
};

}  // namespace fm::ui
