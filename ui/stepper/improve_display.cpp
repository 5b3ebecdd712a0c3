#include "ui/stepper/improve_display.h"

#include "core/mesh/vertex_fan.h"
#include "ui/document/document.h"
#include "ui/layers/mesh_layer.h"
#include "ui/stepper/improve_overlay_layer.h"
#include "ui/stepper/step_controller.h"
#include "ui/view/vtk_view.h"

namespace fm::ui {

namespace {
constexpr int kRunRebuildMs = 250;
}  // namespace

ImproveDisplay::ImproveDisplay(StepController& controller, Document& document, VtkView& view,
                               MeshLayer& meshLayer, QObject* parent)
    : QObject(parent),
      controller_(controller),
      document_(document),
      view_(view),
      meshLayer_(meshLayer),
      overlay_(new ImproveOverlayLayer(this)) {
  view_.addLayer(overlay_);
  controller_.setCheck([this](const StepEvent& event) {
    observe(event);
    return true;
  });
  connect(&controller_, &StepController::started, this, [this] { drawnPosition_ = -1; });
  connect(&controller_, &StepController::stepped, this, &ImproveDisplay::draw);
  connect(&controller_, &StepController::stopped, this, &ImproveDisplay::end);
  // A run's last frame may have been left for later: draw it when the run stops.
  connect(&controller_, &StepController::runningChanged, this, [this](bool running) {
    if (!running && overflow_) draw();
  });
}

ImproveDisplay::~ImproveDisplay() = default;

void ImproveDisplay::addTriangle(const TriMesh& mesh, int t) {
  triangles_.push_back(t);
  for (int v : mesh.triangle(t)) vertexTriangle_[static_cast<size_t>(v)] = t;
}

void ImproveDisplay::addFan(const TriMesh& mesh, int v) {
  const int start = vertexTriangle_[static_cast<size_t>(v)];
  if (start < 0 || start >= mesh.numTriangles() || cornerOf(mesh.triangle(start), v) < 0) {
    overflow_ = true;  // not a vertex of the mesh drawn: draw it whole
    return;
  }
  collectVertexFan(mesh, v, start, fan_);
  triangles_.insert(triangles_.end(), fan_.begin(), fan_.end());
}

void ImproveDisplay::observe(const StepEvent& event) {
  ++observed_;
  if (overflow_) return;
  const TriMesh& mesh = controller_.operation().mesh();
  if (const auto* move = std::get_if<VertexMove>(&event)) {
    if (move->accepted && move->to != move->from) {
      points_.push_back(move->vertex);
      addFan(mesh, move->vertex);
    }
  } else if (const auto* flip = std::get_if<EdgeFlip>(&event)) {
    addTriangle(mesh, flip->t0);
    addTriangle(mesh, flip->t1);
  } else if (const auto* edit = std::get_if<LocalEdit>(&event)) {
    // Ids stay dense: the vertex and triangles past the end are gone.
    vertexTriangle_.resize(static_cast<size_t>(mesh.numPoints()), -1);
    if (edit->changedTriangles.empty()) overflow_ = true;  // not recorded
    for (int t : edit->changedTriangles) addTriangle(mesh, t);
    if (edit->keptVertex >= 0) points_.push_back(edit->keptVertex);
    points_.push_back(edit->removedVertex);  // now the renumbered vertex, or past the end
  }
  // Past half the mesh, drawing it whole costs less than rewriting what changed.
  if (triangles_.size() > static_cast<size_t>(mesh.numTriangles() / 2)) overflow_ = true;
}

void ImproveDisplay::rebuild(const TriMesh& mesh) {
  meshLayer_.rebuildFrom(mesh);
  vertexTriangle_.assign(static_cast<size_t>(mesh.numPoints()), -1);
  for (int t = 0; t < mesh.numTriangles(); ++t)
    for (int v : mesh.triangle(t)) vertexTriangle_[static_cast<size_t>(v)] = t;
  ++rebuilds_;
  rebuildClock_.start();
}

void ImproveDisplay::draw() {
  if (!controller_.active()) return;
  const TriMesh& mesh = controller_.operation().mesh();
  const std::int64_t position = controller_.position();
  // Every step since the last frame was observed: the mesh is the one drawn with the changes
  // observed (a stage that hands the mesh on to the next one moves it to another object). A
  // seek (from a snapshot's clone) changes the position without observed steps.
  const bool followed = drawnPosition_ >= 0 && position == drawnPosition_ + observed_ && !overflow_;
  // A run to the end changes most of the mesh every frame: it is drawn whole a few times a
  // second, not at every frame (the layer keeps the mesh it draws while it is the same object).
  if (!followed && controller_.running() && meshLayer_.mesh() == &mesh && rebuildClock_.isValid() &&
      rebuildClock_.elapsed() < kRunRebuildMs) {
    overflow_ = true;
    overlay_->show(controller_.lastEvent(), mesh);
    return;
  }
  if (!followed) {
    rebuild(mesh);
  } else if (!points_.empty() || !triangles_.empty() || meshLayer_.mesh() != &mesh) {
    meshLayer_.updateFrom(mesh, points_, triangles_);
    ++updates_;
  }
  points_.clear();
  triangles_.clear();
  observed_ = 0;
  overflow_ = false;
  drawnPosition_ = position;
  overlay_->show(controller_.lastEvent(), mesh);
  // Each frame is drawn over the kept picture of the mesh; the full one follows when it stops.
  view_.setMoving();
}

void ImproveDisplay::end() {
  points_.clear();
  triangles_.clear();
  vertexTriangle_.clear();
  drawnPosition_ = -1;
  overlay_->clear();
  // Applying the run has given the document its mesh, and the layer drew it already.
  if (meshLayer_.mesh() != document_.mesh().get()) meshLayer_.setMesh(document_.mesh());
}

}  // namespace fm::ui
