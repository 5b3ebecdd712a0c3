#include "ui/editor/boundary_editor.h"

#include <QKeyEvent>
#include <QLineF>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/domain/validate.h"
#include "ui/document/document.h"
#include "ui/document/document_commands.h"
#include "ui/layers/tool_overlay_layer.h"
#include "ui/view/vtk_view.h"

namespace fm::ui {

namespace {

// A press turns into a drag after this many pixels, so a click never nudges a vertex.
constexpr double kDragStartPixels = 3.0;

ChainKind chainKind(BoundaryEditor::Tool tool) {
  switch (tool) {
    case BoundaryEditor::Tool::DrawHole:
      return ChainKind::HoleLoop;
    case BoundaryEditor::Tool::DrawConstraint:
      return ChainKind::Constraint;
    default:
      return ChainKind::OuterLoop;
  }
}

bool isDrawTool(BoundaryEditor::Tool tool) {
  return tool == BoundaryEditor::Tool::DrawOuter || tool == BoundaryEditor::Tool::DrawHole ||
         tool == BoundaryEditor::Tool::DrawConstraint;
}

}  // namespace

BoundaryEditor::BoundaryEditor(Document& document, VtkView& view, ToolOverlayLayer& overlay,
                               QObject* parent)
    : QObject(parent), document_(document), view_(view), overlay_(overlay) {
  connect(&document_, &Document::domainChanged, this, &BoundaryEditor::onDomainChanged);
}

QString BoundaryEditor::toolHint(Tool tool) {
  switch (tool) {
    case Tool::Select:
      return tr(
          "Click to select, Shift+click to add, drag to move; drag on empty space to select "
          "a box; double-click a segment to insert a vertex.");
    case Tool::DrawOuter:
      return tr(
          "Click to place the outer boundary's vertices; click the first vertex, "
          "double-click or press Enter to close it. Backspace removes the last point, Esc "
          "cancels.");
    case Tool::DrawHole:
      return tr(
          "Click to place the hole's vertices; click the first vertex, double-click or "
          "press Enter to close it. Backspace removes the last point, Esc cancels.");
    case Tool::DrawConstraint:
      return tr(
          "Click to place the constraint's vertices (click a vertex to connect to it); "
          "double-click or press Enter to finish, Esc cancels.");
    case Tool::InsertVertex:
      return tr("Click on a segment to insert a vertex there; drag to place it.");
    case Tool::SelectTriangles:
      return tr(
          "Drag a box to select the mesh triangles whose centres it covers, click to select "
          "one; Shift or Ctrl adds. Refine them in the Quality dock.");
  }
  return {};
}

void BoundaryEditor::setTool(Tool tool) {
  if (tool == tool_) return;
  cancelChain();
  gesture_ = Gesture::None;
  overlay_.clearAll();
  tool_ = tool;
  view_.setTool(this);
  emit toolChanged(tool_);
  emit hint(toolHint(tool_));
}

QCursor BoundaryEditor::cursor() const {
  return tool_ == Tool::Select ? QCursor(Qt::ArrowCursor) : QCursor(Qt::CrossCursor);
}

void BoundaryEditor::setSnapToGrid(bool snap) {
  snapToGrid_ = snap;
}

void BoundaryEditor::setGridSpacing(double spacing) {
  if (spacing > 0 && std::isfinite(spacing)) gridSpacing_ = spacing;
}

double BoundaryEditor::tolerance() const {
  return kPickPixels * view_.worldPerPixel();
}

DomainPick BoundaryEditor::pick(const Vec2& world) const {
  return pickDomain(document_.domain(), world, tolerance());
}

Vec2 BoundaryEditor::snappedToGrid(const Vec2& world) const {
  if (!snapToGrid_) return world;
  return {std::round(world.x() / gridSpacing_) * gridSpacing_,
          std::round(world.y() / gridSpacing_) * gridSpacing_};
}

DrawnPoint BoundaryEditor::snapped(const Vec2& world, bool toVertices) const {
  if (toVertices) {
    const DomainPick hit = pick(world);
    if (hit.kind == DomainPick::Kind::Vertex) return {hit.point, hit.id};
  }
  return {snappedToGrid(world), -1};
}

bool BoundaryEditor::nearFirstChainPoint(const Vec2& world) const {
  if (chain_.size() < 3 || tool_ == Tool::DrawConstraint) return false;
  return (chain_.front().position - world).norm() <= tolerance();
}

// --- selection -------------------------------------------------------------------------------

void BoundaryEditor::setSelection(const DomainSelection& selection) {
  if (selection == selection_) return;
  selection_ = selection;
  emit selectionChanged();
}

void BoundaryEditor::selectAll() {
  DomainSelection all;
  const Domain& d = document_.domain();
  for (int v = 0; v < static_cast<int>(d.vertices.size()); ++v) all.vertices.insert(v);
  for (int s = 0; s < static_cast<int>(d.segments.size()); ++s) all.segments.insert(s);
  for (int h = 0; h < static_cast<int>(d.holes.size()); ++h) all.holes.insert(h);
  setSelection(all);
}

void BoundaryEditor::clearSelection() {
  setSelection({});
}

std::vector<int> BoundaryEditor::selectedVertexIds() const {
  std::set<int> ids = selection_.vertices;
  const Domain& d = document_.domain();
  for (int s : selection_.segments) {
    if (s < 0 || s >= static_cast<int>(d.segments.size())) continue;
    ids.insert(d.segments[static_cast<size_t>(s)].a);
    ids.insert(d.segments[static_cast<size_t>(s)].b);
  }
  return {ids.begin(), ids.end()};
}

void BoundaryEditor::onDomainChanged() {
  const Domain& d = document_.domain();
  DomainSelection kept;
  for (int v : selection_.vertices)
    if (v < static_cast<int>(d.vertices.size())) kept.vertices.insert(v);
  for (int s : selection_.segments)
    if (s < static_cast<int>(d.segments.size())) kept.segments.insert(s);
  for (int h : selection_.holes)
    if (h < static_cast<int>(d.holes.size())) kept.holes.insert(h);
  // The chain being drawn may name vertices that no longer exist.
  for (const DrawnPoint& p : chain_)
    if (p.vertex >= static_cast<int>(d.vertices.size())) {
      cancelChain();
      break;
    }
  setSelection(kept);
}

void BoundaryEditor::selectionEdited() {
  selection_.clear();
  emit selectionChanged();
}

void BoundaryEditor::deleteSelection() {
  if (selection_.empty()) return;
  Domain after = withoutItems(document_.domain(), selection_.vertexList(), selection_.segmentList(),
                              selection_.holeList());
  document_.undoStack()->push(new EditDomainCommand(document_, tr("Delete"), std::move(after)));
  selectionEdited();
}

void BoundaryEditor::deleteSelectedChains() {
  if (selection_.vertices.empty() && selection_.segments.empty()) return;
  Domain after =
      withoutChains(document_.domain(), selection_.vertexList(), selection_.segmentList());
  document_.undoStack()->push(
      new EditDomainCommand(document_, tr("Delete loop"), std::move(after)));
  selectionEdited();
}

void BoundaryEditor::setTargetSizeOfSelection(double size) {
  const std::vector<int> ids = selectedVertexIds();
  if (ids.empty() || !(size >= 0) || !std::isfinite(size)) return;
  document_.undoStack()->push(new SetTargetSizeCommand(document_, ids, size));
}

void BoundaryEditor::setMarkerOfSelection(int marker) {
  if (selection_.segments.empty()) return;
  Domain after = withSegmentMarker(document_.domain(), selection_.segmentList(), marker);
  document_.undoStack()->push(
      new EditDomainCommand(document_, tr("Set marker %1").arg(marker), std::move(after)));
}

QString BoundaryEditor::resampleSelection(double spacing, double cornerAngleDegrees) {
  if (selection_.vertices.empty() && selection_.segments.empty())
    return tr("Select a vertex or segment of the loops to resample.");
  try {
    Domain after = withResampledChains(document_.domain(), selection_.vertexList(),
                                       selection_.segmentList(), spacing, cornerAngleDegrees);
    document_.undoStack()->push(
        new EditDomainCommand(document_, tr("Resample to %1").arg(spacing), std::move(after)));
  } catch (const std::invalid_argument& e) {
    return QString::fromStdString(e.what());
  }
  selectionEdited();
  return {};
}

QString BoundaryEditor::simplifyChains(double tolerance, double keepAngleDegrees, bool selectedOnly,
                                       SimplifyResult* result) {
  const Domain& domain = document_.domain();
  if (!(tolerance > 0) || !std::isfinite(tolerance))
    return tr("The tolerance must be a distance above 0.");
  if (domain.segments.empty()) return tr("There are no loops to simplify.");
  SimplifyOptions options;
  options.tolerance = tolerance;
  options.keepAngle = keepAngleDegrees;
  if (selectedOnly) {
    if (selection_.vertices.empty() && selection_.segments.empty())
      return tr("Select a vertex or segment of the loops to simplify, or choose all loops.");
    options.chains = chainsTouching(domain, selection_.vertexList(), selection_.segmentList());
    if (options.chains.empty()) return tr("The selection touches no loop or chain of segments.");
  }
  if (hasErrors(validate(domain)))
    return tr("The domain has errors (see the Problems dock): repair it first (Ctrl+R).");
  SimplifyResult simplified = simplifyDomain(domain, options);
  if (simplified.removedVertices == 0)
    return tr("Nothing to simplify: no vertex that may go lies within %1 of the chord that would "
              "replace it (chain ends, branch points, marker changes and target sizes stay%2).")
        .arg(tolerance)
        .arg(keepAngleDegrees > 0 ? tr(", and corners sharper than %1\u00b0").arg(keepAngleDegrees)
                                  : QString());
  const int removed = simplified.removedVertices;
  clearSelection();  // the ids shift over the removed vertices
  document_.undoStack()->push(new EditDomainCommand(
      document_, tr("Simplify: %1 vertices removed").arg(removed), simplified.domain));
  if (result) *result = std::move(simplified);
  return {};
}

// --- drawing ---------------------------------------------------------------------------------

void BoundaryEditor::updateChainOverlay(const std::optional<Vec2>& cursor) {
  std::vector<Vec2> points;
  for (const DrawnPoint& p : chain_) points.push_back(p.position);
  std::optional<Vec2> next;
  bool closing = false;
  if (cursor) {
    closing = nearFirstChainPoint(*cursor);
    next = snapped(*cursor, true).position;
  }
  overlay_.setChain(points, next, tool_ != Tool::DrawConstraint, closing);
}

void BoundaryEditor::finishChain() {
  if (chain_.empty()) return;
  const ChainKind kind = chainKind(tool_);
  const size_t needed = kind == ChainKind::Constraint ? 2 : 3;
  if (chain_.size() < needed) {
    emit hint(kind == ChainKind::Constraint ? tr("A constraint needs at least two points.")
                                            : tr("A loop needs at least three points."));
    return;
  }
  const int marker = kind == ChainKind::OuterLoop  ? kOuterMarker
                     : kind == ChainKind::HoleLoop ? kHoleMarker
                                                   : kConstraintMarker;
  Domain after = withChain(document_.domain(), chain_, kind, marker);
  const QString text = kind == ChainKind::OuterLoop  ? tr("Draw outer boundary")
                       : kind == ChainKind::HoleLoop ? tr("Draw hole")
                                                     : tr("Draw constraint");
  chain_.clear();
  overlay_.setChain({}, std::nullopt, false, false);
  document_.undoStack()->push(new EditDomainCommand(document_, text, std::move(after)));
  emit hint(toolHint(tool_));
}

void BoundaryEditor::cancelChain() {
  if (chain_.empty()) return;
  chain_.clear();
  overlay_.setChain({}, std::nullopt, false, false);
}

// --- mouse -----------------------------------------------------------------------------------

void BoundaryEditor::updateHover(const Vec2& world) {
  if (tool_ == Tool::SelectTriangles) {
    overlay_.setHover(std::nullopt, std::nullopt);  // it picks triangles, not the domain
    return;
  }
  const DomainPick hit = pick(world);
  std::optional<Vec2> vertex;
  std::optional<std::pair<Vec2, Vec2>> segment;
  const Domain& d = document_.domain();
  if (tool_ == Tool::InsertVertex) {
    if (hit.kind == DomainPick::Kind::Segment) {
      const Segment& s = d.segments[static_cast<size_t>(hit.id)];
      segment = std::make_pair(d.point(s.a), d.point(s.b));
      vertex = hit.point;
    }
  } else if (isDrawTool(tool_)) {
    if (hit.kind == DomainPick::Kind::Vertex) vertex = hit.point;
    if (nearFirstChainPoint(world)) vertex = chain_.front().position;
    overlay_.setSnap(snapToGrid_ && !vertex ? std::optional<Vec2>(snappedToGrid(world))
                                            : std::nullopt);
  } else if (hit.kind == DomainPick::Kind::Vertex || hit.kind == DomainPick::Kind::Hole) {
    vertex = hit.point;
  } else if (hit.kind == DomainPick::Kind::Segment) {
    const Segment& s = d.segments[static_cast<size_t>(hit.id)];
    segment = std::make_pair(d.point(s.a), d.point(s.b));
  }
  overlay_.setHover(vertex, segment);
}

void BoundaryEditor::beginDrag(const ViewMouseEvent& e, const Vec2& anchor) {
  gesture_ = Gesture::PendingDrag;
  pressPos_ = e.pos;
  pressWorld_ = e.world;
  anchorStart_ = anchor;
  dragVertices_ = selectedVertexIds();
  dragHoles_ = selection_.holeList();
  dragStart_.clear();
  const Domain& d = document_.domain();
  for (int v : dragVertices_) dragStart_.push_back(d.point(v));
  for (int h : dragHoles_) dragStart_.push_back(d.holes[static_cast<size_t>(h)]);
  dragId_ = nextDragId();
  dragMoved_ = false;
}

void BoundaryEditor::dragTo(const ViewMouseEvent& e) {
  // The grabbed point follows the cursor (snapped); everything else keeps its offset to it.
  const Vec2 target = snappedToGrid(anchorStart_ + (e.world - pressWorld_));
  const Vec2 delta = target - anchorStart_;
  std::vector<Vec2> to;
  to.reserve(dragStart_.size());
  for (const Vec2& p : dragStart_) to.push_back(p + delta);
  std::vector<Vec2> from;
  const Domain& d = document_.domain();
  for (int v : dragVertices_) from.push_back(d.point(v));
  for (int h : dragHoles_) from.push_back(d.holes[static_cast<size_t>(h)]);
  if (from == to) return;
  // The command's "before" is the drag's start: merged moves keep the first one's `from`.
  document_.undoStack()->push(
      new MovePointsCommand(document_, dragVertices_, dragHoles_, dragStart_, to, dragId_));
  dragMoved_ = true;
}

void BoundaryEditor::mousePress(const ViewMouseEvent& e) {
  view_.setFocus();
  if (isDrawTool(tool_)) {
    if (nearFirstChainPoint(e.world)) {
      finishChain();
      return;
    }
    const DrawnPoint p = snapped(e.world, true);
    if (!chain_.empty()) {
      const DrawnPoint& last = chain_.back();
      if ((p.vertex >= 0 && p.vertex == last.vertex) || p.position == last.position) return;
    }
    chain_.push_back(p);
    updateChainOverlay(e.world);
    emit hint(tool_ == Tool::DrawConstraint
                  ? tr("%n point(s) placed; double-click or Enter finishes, Esc cancels.", nullptr,
                       static_cast<int>(chain_.size()))
                  : tr("%n point(s) placed; click the first point, double-click or Enter closes "
                       "the loop; Esc cancels.",
                       nullptr, static_cast<int>(chain_.size())));
    return;
  }

  const DomainPick hit = pick(e.world);
  if (tool_ == Tool::InsertVertex) {
    if (hit.kind != DomainPick::Kind::Segment) {
      emit hint(tr("Click closer to a segment to insert a vertex."));
      return;
    }
    Domain after = withVertexOnSegment(document_.domain(), hit.id, snappedToGrid(hit.point));
    const int vertex = static_cast<int>(after.vertices.size()) - 1;
    document_.undoStack()->push(
        new EditDomainCommand(document_, tr("Insert vertex"), std::move(after)));
    DomainSelection s;
    s.vertices.insert(vertex);
    setSelection(s);
    beginDrag(e, document_.domain().point(vertex));
    return;
  }

  // Select tool (and Select Triangles, which only boxes).
  additive_ = e.modifiers & (Qt::ShiftModifier | Qt::ControlModifier);
  if (!hit || tool_ == Tool::SelectTriangles) {
    gesture_ = Gesture::BoxSelect;
    pressPos_ = e.pos;
    pressWorld_ = e.world;
    return;
  }
  DomainSelection s = additive_ ? selection_ : DomainSelection{};
  std::set<int>* set = hit.kind == DomainPick::Kind::Vertex ? &s.vertices
                       : hit.kind == DomainPick::Kind::Hole ? &s.holes
                                                            : &s.segments;
  const std::set<int>* current = hit.kind == DomainPick::Kind::Vertex ? &selection_.vertices
                                 : hit.kind == DomainPick::Kind::Hole ? &selection_.holes
                                                                      : &selection_.segments;
  const bool wasSelected = current->count(hit.id) > 0;
  if (e.modifiers & Qt::ControlModifier && wasSelected) {
    set->erase(hit.id);
    setSelection(s);
    return;
  }
  if (wasSelected && !additive_) s = selection_;  // grabbing part of a selection drags all of it
  set->insert(hit.id);
  setSelection(s);
  beginDrag(e, hit.point);
}

void BoundaryEditor::mouseMove(const ViewMouseEvent& e) {
  if (isDrawTool(tool_)) {
    if (!chain_.empty()) updateChainOverlay(e.world);
    updateHover(e.world);
    return;
  }
  switch (gesture_) {
    case Gesture::PendingDrag:
      if (QLineF(pressPos_, e.pos).length() < kDragStartPixels) return;
      gesture_ = Gesture::Dragging;
      overlay_.setHover(std::nullopt, std::nullopt);
      [[fallthrough]];
    case Gesture::Dragging:
      dragTo(e);
      return;
    case Gesture::BoxSelect: {
      BBox box;
      box.extend(pressWorld_);
      box.extend(e.world);
      overlay_.setRubberBand(box);
      return;
    }
    case Gesture::None:
      updateHover(e.world);
      return;
  }
}

void BoundaryEditor::mouseRelease(const ViewMouseEvent& e) {
  if (gesture_ == Gesture::BoxSelect) {
    overlay_.setRubberBand(std::nullopt);
    const bool clicked = QLineF(pressPos_, e.pos).length() < kDragStartPixels;
    if (tool_ == Tool::SelectTriangles) {
      gesture_ = Gesture::None;
      if (clicked) {
        emit triangleClicked(e.world, additive_);
        return;
      }
      BBox box;
      box.extend(pressWorld_);
      box.extend(e.world);
      emit trianglesBoxSelected(box, additive_);
      return;
    }
    DomainSelection s = additive_ ? selection_ : DomainSelection{};
    if (!clicked) {
      BBox box;
      box.extend(pressWorld_);
      box.extend(e.world);
      const Domain& d = document_.domain();
      for (int v : verticesInBox(d, box)) s.vertices.insert(v);
      for (int sg : segmentsInBox(d, box)) s.segments.insert(sg);
      for (int h : holesInBox(d, box)) s.holes.insert(h);
    }
    setSelection(s);
  }
  gesture_ = Gesture::None;
}

void BoundaryEditor::mouseDoubleClick(const ViewMouseEvent& e) {
  if (isDrawTool(tool_)) {
    finishChain();
    return;
  }
  if (tool_ == Tool::Select) {
    const DomainPick hit = pick(e.world);
    if (hit.kind != DomainPick::Kind::Segment) return;
    Domain after = withVertexOnSegment(document_.domain(), hit.id, snappedToGrid(hit.point));
    const int vertex = static_cast<int>(after.vertices.size()) - 1;
    document_.undoStack()->push(
        new EditDomainCommand(document_, tr("Insert vertex"), std::move(after)));
    DomainSelection s;
    s.vertices.insert(vertex);
    setSelection(s);
  }
}

bool BoundaryEditor::keyPress(QKeyEvent* event) {
  switch (event->key()) {
    case Qt::Key_Escape:
      if (isDrawing()) {
        cancelChain();
        emit hint(toolHint(tool_));
      } else if (gesture_ == Gesture::Dragging) {
        // Esc during a drag puts everything back.
        if (dragMoved_) document_.undoStack()->undo();
        gesture_ = Gesture::None;
      } else {
        clearSelection();
      }
      return true;
    case Qt::Key_Return:
    case Qt::Key_Enter:
      if (!isDrawing()) return false;
      finishChain();
      return true;
    case Qt::Key_Backspace:
      if (!isDrawing()) return false;
      chain_.pop_back();
      updateChainOverlay(std::nullopt);
      return true;
    default:
      return false;
  }
}

void BoundaryEditor::leave() {
  overlay_.setHover(std::nullopt, std::nullopt);
  overlay_.setSnap(std::nullopt);
  if (isDrawing()) updateChainOverlay(std::nullopt);
}

}  // namespace fm::ui
