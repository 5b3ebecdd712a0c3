#include "ui/stepper/improve_overlay_layer.h"

#include "ui/stepper/front_step_phase.h"

namespace fm::ui {

namespace {

using namespace step_colours;

void showPoint(PolyActor& actor, const Vec2& p) {
  actor.setGeometry({p}, {0});
}

void showLines(PolyActor& actor, const std::vector<Vec2>& ends) {
  std::vector<int> ids(ends.size());
  for (size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<int>(i);
  actor.setGeometry(ends, ids);
}

}  // namespace

ImproveOverlayLayer::ImproveOverlayLayer(QObject* parent)
    : LiveOverlayLayer(parent),
      path_(PolyActor::Kind::Lines, kBase, layer_depth::kOverlay),
      quad_(PolyActor::Kind::Lines, kBase, layer_depth::kOverlay),
      oldEdge_(PolyActor::Kind::Lines, kRemoved, layer_depth::kOverlay + 0.1),
      newEdge_(PolyActor::Kind::Lines, kAdded, layer_depth::kOverlay + 0.2),
      ring_(PolyActor::Kind::Points, kSelected, layer_depth::kOverlay + 0.3),
      refused_(PolyActor::Kind::Points, kRemoved, layer_depth::kOverlay + 0.3) {
  path_.setSize(2.0);
  quad_.setSize(1.5);
  oldEdge_.setSize(3.0);
  newEdge_.setSize(4.0);
  ring_.setSize(12.0);
  refused_.setSize(12.0);
}

ImproveOverlayLayer::~ImproveOverlayLayer() = default;

std::vector<PolyActor*> ImproveOverlayLayer::actors() {
  return {&path_, &quad_, &oldEdge_, &newEdge_, &ring_, &refused_};
}

void ImproveOverlayLayer::clear() {
  clearActors();
  markedPoint_.reset();
  markedEdge_.reset();
  emit changed();
}

void ImproveOverlayLayer::show(const StepEvent& event, const TriMesh& mesh) {
  clearActors();
  markedPoint_.reset();
  markedEdge_.reset();
  if (const auto* move = std::get_if<VertexMove>(&event)) {
    if (move->accepted) {
      if (move->to != move->from) showLines(path_, {move->from, move->to});
      showPoint(ring_, move->to);
      markedPoint_ = move->to;
    } else {
      showPoint(refused_, move->from);
      markedPoint_ = move->from;
    }
  } else if (const auto* flip = std::get_if<EdgeFlip>(&event)) {
    if (mesh.hasPoint(flip->a) && mesh.hasPoint(flip->b) && mesh.hasPoint(flip->c) &&
        mesh.hasPoint(flip->d)) {
      const Vec2 a = mesh.point(flip->a), b = mesh.point(flip->b), c = mesh.point(flip->c),
                 d = mesh.point(flip->d);
      showLines(quad_, {a, c, c, b, b, d, d, a});
      showLines(oldEdge_, {a, b});
      showLines(newEdge_, {c, d});
      markedEdge_ = std::pair{flip->c, flip->d};
    }
  } else if (const auto* edit = std::get_if<LocalEdit>(&event)) {
    if (edit->kind == LocalEdit::Kind::EdgeCollapse)
      showPoint(ring_, edit->position);
    else
      showPoint(refused_, edit->position);
    markedPoint_ = edit->position;
  }
  applyVisibility();
  emit changed();
}

}  // namespace fm::ui
