#include "ui/stepper/insertion_overlay_layer.h"

#include "ui/stepper/front_step_phase.h"

namespace fm::ui {

namespace {

using namespace step_colours;

const QColor kEncroached{0xff, 0x8c, 0x00};
const QColor kBadTriangle{0x9a, 0x3a, 0xc8};

// The outlines of triangles given by their corners; corners outside the mesh are skipped.
int showTriangles(PolyActor& actor, const TriMesh& mesh,
                  const std::vector<std::array<int, 3>>& triangles) {
  std::vector<Vec2> ends;
  int shown = 0;
  for (const std::array<int, 3>& t : triangles) {
    if (!mesh.hasPoint(t[0]) || !mesh.hasPoint(t[1]) || !mesh.hasPoint(t[2])) continue;
    for (int k = 0; k < 3; ++k) {
      ends.push_back(mesh.point(t[static_cast<size_t>(k)]));
      ends.push_back(mesh.point(t[static_cast<size_t>((k + 1) % 3)]));
    }
    ++shown;
  }
  std::vector<int> ids(ends.size());
  for (size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<int>(i);
  actor.setGeometry(ends, ids);
  return shown;
}

bool showEdge(PolyActor& actor, const TriMesh& mesh, int a, int b) {
  if (!mesh.hasPoint(a) || !mesh.hasPoint(b)) return false;
  actor.setGeometry({mesh.point(a), mesh.point(b)}, {0, 1});
  return true;
}

}  // namespace

InsertionOverlayLayer::InsertionOverlayLayer(QObject* parent)
    : LiveOverlayLayer(parent),
      cavity_(PolyActor::Kind::Lines, kRemoved, layer_depth::kOverlay),
      fan_(PolyActor::Kind::Lines, kAdded, layer_depth::kOverlay + 0.1),
      segment_(PolyActor::Kind::Lines, kEncroached, layer_depth::kOverlay + 0.2),
      badTriangle_(PolyActor::Kind::Lines, kBadTriangle, layer_depth::kOverlay + 0.2),
      point_(PolyActor::Kind::Points, kSelected, layer_depth::kOverlay + 0.3),
      refused_(PolyActor::Kind::Points, kRemoved, layer_depth::kOverlay + 0.3) {
  cavity_.setSize(2.0);
  fan_.setSize(2.0);
  segment_.setSize(5.0);
  badTriangle_.setSize(3.5);
  point_.setSize(12.0);
  refused_.setSize(10.0);
}

InsertionOverlayLayer::~InsertionOverlayLayer() = default;

std::vector<PolyActor*> InsertionOverlayLayer::actors() {
  return {&cavity_, &fan_, &segment_, &badTriangle_, &point_, &refused_};
}

void InsertionOverlayLayer::clear() {
  clearActors();
  markedPoint_.reset();
  cavityTriangles_ = fanTriangles_ = 0;
  segmentMarked_ = badTriangleMarked_ = false;
  emit changed();
}

void InsertionOverlayLayer::show(const StepEvent& event, const TriMesh& mesh) {
  clearActors();
  markedPoint_.reset();
  cavityTriangles_ = fanTriangles_ = 0;
  segmentMarked_ = badTriangleMarked_ = false;
  if (const auto* insertion = std::get_if<InsertionStep>(&event)) {
    cavityTriangles_ = showTriangles(cavity_, mesh, insertion->cavity);
    fanTriangles_ = showTriangles(fan_, mesh, insertion->fan);
    point_.setGeometry({insertion->position}, {0});
    markedPoint_ = insertion->position;
    using Reason = InsertionStep::Reason;
    if (insertion->reason == Reason::EncroachedSegment ||
        insertion->reason == Reason::RejectedCentre)
      segmentMarked_ = showEdge(segment_, mesh, insertion->segment[0], insertion->segment[1]);
    if (insertion->reason != Reason::InputVertex && insertion->reason != Reason::EncroachedSegment)
      badTriangleMarked_ = showTriangles(badTriangle_, mesh, {insertion->badTriangle}) == 1;
    if (insertion->reason == Reason::RejectedCentre) refused_.setGeometry({insertion->centre}, {0});
  } else if (const auto* recovery = std::get_if<SegmentRecovery>(&event)) {
    cavityTriangles_ = showTriangles(cavity_, mesh, recovery->removed);
    fanTriangles_ = showTriangles(fan_, mesh, recovery->added);
    segmentMarked_ = showEdge(segment_, mesh, recovery->a, recovery->b);
  }
  applyVisibility();
  emit changed();
}

}  // namespace fm::ui
