#include "ui/stepper/step_overlay_layer.h"

#include <vtkActor2D.h>
#include <vtkCoordinate.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <QFont>
#include <QFontMetricsF>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "core/geometry/predicates.h"
#include "ui/view/vtk_helpers.h"
#include "ui/view/vtk_view.h"

namespace fm::ui {

namespace {

constexpr int kCircleSegments = 96;
constexpr double kTickFraction = 0.22;  // inward tick length, in units of its edge's length
constexpr double kLabelOffsetPixels = 9.0;
constexpr int kLabelFontPixels = 13;

using namespace step_colours;

struct Lines {
  std::vector<Vec2> points;
  std::vector<int> ids;
  void add(const Vec2& a, const Vec2& b) {
    ids.push_back(static_cast<int>(points.size()));
    points.push_back(a);
    ids.push_back(static_cast<int>(points.size()));
    points.push_back(b);
  }
  void point(const Vec2& p) {
    ids.push_back(static_cast<int>(points.size()));
    points.push_back(p);
  }
  void circle(const Vec2& centre, double radius) {
    for (int i = 0; i < kCircleSegments; ++i) {
      const double t0 = 2 * std::numbers::pi * i / kCircleSegments;
      const double t1 = 2 * std::numbers::pi * (i + 1) / kCircleSegments;
      add(centre + radius * Vec2(std::cos(t0), std::sin(t0)),
          centre + radius * Vec2(std::cos(t1), std::sin(t1)));
    }
  }
};

void show(PolyActor& actor, const Lines& lines) {
  actor.setGeometry(lines.points, lines.ids);
}

std::optional<Vec2> crossingPoint(const Vec2& p, const Vec2& q, const Vec2& u, const Vec2& v) {
  if (!segmentsCrossProperly(p, q, u, v)) return std::nullopt;
  const Vec2 r = q - p, s = v - u;
  const double d = r.x() * s.y() - r.y() * s.x();
  if (d == 0) return std::nullopt;
  const double t = ((u - p).x() * s.y() - (u - p).y() * s.x()) / d;
  return Vec2(p + t * r);
}

}  // namespace

StepOverlayLayer::StepOverlayLayer(QObject* parent)
    : ViewLayer(parent),
      frontLines_(PolyActor::Kind::Lines, kFront, layer_depth::kOverlay),
      frontTicks_(PolyActor::Kind::Lines, kFront, layer_depth::kOverlay),
      queueHead_(PolyActor::Kind::Lines, kQueueHead, layer_depth::kOverlay + 0.05),
      newTriangle_(PolyActor::Kind::Triangles, kNewTriangle, layer_depth::kOverlay - 0.2),
      newTriangleOutline_(PolyActor::Kind::Lines, kNewTriangle.darker(160),
                          layer_depth::kOverlay - 0.15),
      removed_(PolyActor::Kind::Lines, kRemoved, layer_depth::kOverlay + 0.1),
      added_(PolyActor::Kind::Lines, kAdded, layer_depth::kOverlay + 0.1),
      balls_(PolyActor::Kind::Lines, kBall, layer_depth::kOverlay + 0.15),
      trialSides_(PolyActor::Kind::Lines, verdictColour(Verdict::CrossesFront),
                  layer_depth::kOverlay + 0.2),
      crossMarks_(PolyActor::Kind::Lines, kCrossing, layer_depth::kOverlay + 0.5),
      base_(PolyActor::Kind::Lines, kBase, layer_depth::kOverlay + 0.25),
      // A halo under the candidates, so Opt's own verdict colour shows in its middle.
      opt_(PolyActor::Kind::Points, kOpt, layer_depth::kOverlay + 0.38),
      selectedRing_(PolyActor::Kind::Points, kSelected, layer_depth::kOverlay + 0.3),
      problemEdges_(PolyActor::Kind::Lines, kProblem, layer_depth::kOverlay + 0.3),
      problemPoints_(PolyActor::Kind::Points, kProblem, layer_depth::kOverlay + 0.35) {
  frontLines_.setSize(2.0);
  frontTicks_.setSize(1.5);
  queueHead_.setSize(5.0);
  newTriangle_.setOpacity(0.8);
  newTriangleOutline_.setSize(2.0);
  removed_.setSize(5.0);
  added_.setSize(4.0);
  balls_.setSize(1.5);
  trialSides_.setSize(2.0);
  crossMarks_.setSize(3.0);
  base_.setSize(6.0);
  opt_.setSize(18.0);
  selectedRing_.setSize(22.0);
  problemEdges_.setSize(7.0);
  problemPoints_.setSize(16.0);
  for (int v = 0; v < kVerdictCount; ++v) {
    const auto verdict = static_cast<Verdict>(v);
    candidates_[static_cast<size_t>(v)] = std::make_unique<PolyActor>(
        PolyActor::Kind::Points, verdictColour(verdict), layer_depth::kOverlay + 0.4);
    candidates_[static_cast<size_t>(v)]->setSize(verdict == Verdict::Accepted ? 13.0 : 10.0);
  }
}

StepOverlayLayer::~StepOverlayLayer() = default;

std::vector<PolyActor*> StepOverlayLayer::actors() {
  std::vector<PolyActor*> all{&frontLines_,         &frontTicks_,   &queueHead_,    &newTriangle_,
                              &newTriangleOutline_, &removed_,      &added_,        &balls_,
                              &trialSides_,         &crossMarks_,   &base_,         &opt_,
                              &selectedRing_,       &problemEdges_, &problemPoints_};
  for (auto& c : candidates_) all.push_back(c.get());
  return all;
}

void StepOverlayLayer::attach(VtkView& view) {
  view_ = &view;
  for (PolyActor* a : actors()) {
    a->addTo(view.renderer());
    view.setPropRole(a->actor(), PropRole::Live);
  }
  for (auto& t : textActors_) {
    view.renderer()->AddActor2D(t);
    view.setPropRole(t, PropRole::Live);
  }
  applyVisibility();
}

void StepOverlayLayer::detach(VtkView& view) {
  for (PolyActor* a : actors()) {
    a->removeFrom(view.renderer());
    view.forgetProp(a->actor());
  }
  for (auto& t : textActors_) {
    view.renderer()->RemoveActor2D(t);
    view.forgetProp(t);
  }
  view_ = nullptr;
}

QMargins StepOverlayLayer::fitMargins() const {
  return isVisible() ? legendRoom_ : QMargins();
}

void StepOverlayLayer::viewChanged(const VtkView& view) {
  dpr_ = view.devicePixelRatioF();
  for (PolyActor* a : actors()) a->setDevicePixelRatio(dpr_);
  worldPerPixel_ = view.worldPerPixel();
  placeLabels();
}

void StepOverlayLayer::setLabelsVisible(bool visible) {
  labelsWanted_ = visible;
  placeLabels();
  emit changed();
}

void StepOverlayLayer::setFrontVisible(bool visible) {
  frontWanted_ = visible;
  applyVisibility();
  emit changed();
}

void StepOverlayLayer::clearAll() {
  for (PolyActor* a : actors()) a->clear();
  labels_.clear();
  bounds_ = BBox();
  selected_ = -1;
  crossingMarks_ = 0;
  legendContent_ = {};
  placeLabels();
  emit changed();
}

// What the step itself draws, gathered before it is shown.
struct StepOverlayLayer::StepShapes {
  Lines base, opt, balls, removed, added, triangleOutline, trial, marks, ring;
  std::array<Lines, kVerdictCount> byVerdict;
  std::vector<Vec2> trianglePoints;
  std::vector<int> triangleIds;
};

void StepOverlayLayer::setState(const State& state) {
  labels_.clear();
  bounds_ = BBox();
  if (!state.mesh) {
    clearAll();
    return;
  }
  const TriMesh& mesh = *state.mesh;
  const FrontStep* step = state.step;
  const bool hasStep = step && mesh.hasPoint(step->base.first) && mesh.hasPoint(step->base.second);
  const bool frontUpdated = !hasStep || state.phase >= StepPhase::UpdateFront;

  // The front as the phase sees it: before the step until the front is updated.
  std::vector<DirectedEdge> front = state.front;
  if (!frontUpdated) {
    std::erase_if(front, [step](const DirectedEdge& e) {
      return std::find(step->added.begin(), step->added.end(), e) != step->added.end();
    });
    front.insert(front.end(), step->removed.begin(), step->removed.end());
  }
  showFront(mesh, front);

  Lines head;
  if (frontUpdated && mesh.hasPoint(state.queueHead.first) && mesh.hasPoint(state.queueHead.second))
    head.add(mesh.point(state.queueHead.first), mesh.point(state.queueHead.second));
  show(queueHead_, head);

  StepShapes shapes;
  if (hasStep) addStep(state, front, shapes);
  showStep(shapes, state.selectedCandidate);
  const bool problems = showProblems(mesh, state.problems);

  legendContent_ = {};
  for (size_t v = 0; v < shapes.byVerdict.size(); ++v)
    legendContent_.verdicts[v] = !shapes.byVerdict[v].ids.empty();
  legendContent_.crossing = crossingMarks_ > 0;
  legendContent_.problem = problems;
  legendContent_.picked = selected_ >= 0;

  applyVisibility();
  placeLabels();
  emit changed();
}

void StepOverlayLayer::showFront(const TriMesh& mesh, const std::vector<DirectedEdge>& front) {
  Lines frontLines, ticks;
  for (const auto& [a, b] : front) {
    if (!mesh.hasPoint(a) || !mesh.hasPoint(b)) continue;
    const Vec2 p = mesh.point(a), q = mesh.point(b);
    frontLines.add(p, q);
    const Vec2 d = q - p;
    const Vec2 mid = 0.5 * (p + q);
    ticks.add(mid, mid + kTickFraction * Vec2(-d.y(), d.x()));
    bounds_.extend(p);
  }
  show(frontLines_, frontLines);
  show(frontTicks_, ticks);
}

void StepOverlayLayer::addStep(const State& state, const std::vector<DirectedEdge>& front,
                               StepShapes& shapes) {
  const TriMesh& mesh = *state.mesh;
  const FrontStep& step = *state.step;
  const StepPhase phase = state.phase;
  const Vec2 A = mesh.point(step.base.first), B = mesh.point(step.base.second);
  shapes.base.add(A, B);
  labels_.push_back({A, QStringLiteral("A %1").arg(step.base.first), kBase});
  labels_.push_back({B, QStringLiteral("B %1").arg(step.base.second), kBase});
  if (phase >= StepPhase::PlaceOpt) {
    shapes.opt.point(step.opt);
    // Opt is candidate 1 once gathered; its label says both.
    const bool numbered = phase >= StepPhase::Gather && !step.candidates.empty() &&
                          step.candidates.front().vertex < 0;
    if (!numbered) labels_.push_back({step.opt, tr("Opt"), kOpt});
  }
  if (phase >= StepPhase::Gather && !step.radii.empty()) {
    const size_t shownRadii = phase >= StepPhase::GrowBall ? step.radii.size() : 1;
    for (size_t r = 0; r < shownRadii; ++r) shapes.balls.circle(step.opt, step.radii[r]);
  }
  if (phase >= StepPhase::Gather) addCandidates(state, front, shapes);
  if (phase >= StepPhase::Emit) {
    for (int k = 0; k < 3; ++k) {
      const int v = step.triangle[static_cast<size_t>(k)];
      if (!mesh.hasPoint(v)) continue;
      shapes.trianglePoints.push_back(mesh.point(v));
      shapes.triangleIds.push_back(k);
    }
    if (shapes.triangleIds.size() == 3) {
      for (int k = 0; k < 3; ++k)
        shapes.triangleOutline.add(shapes.trianglePoints[static_cast<size_t>(k)],
                                   shapes.trianglePoints[static_cast<size_t>((k + 1) % 3)]);
    } else {
      shapes.trianglePoints.clear();
      shapes.triangleIds.clear();
    }
  }
  if (phase >= StepPhase::UpdateFront) {
    for (const auto& [a, b] : step.removed)
      if (mesh.hasPoint(a) && mesh.hasPoint(b)) shapes.removed.add(mesh.point(a), mesh.point(b));
    for (const auto& [a, b] : step.added)
      if (mesh.hasPoint(a) && mesh.hasPoint(b)) shapes.added.add(mesh.point(a), mesh.point(b));
  }
  bounds_.extend(A);
  bounds_.extend(B);
  bounds_.extend(step.opt);
}

void StepOverlayLayer::addCandidates(const State& state, const std::vector<DirectedEdge>& front,
                                     StepShapes& shapes) {
  const TriMesh& mesh = *state.mesh;
  const FrontStep& step = *state.step;
  const Vec2 A = mesh.point(step.base.first), B = mesh.point(step.base.second);
  const double markSize = 0.07 * (B - A).norm();
  const bool verdictsShown = state.phase >= StepPhase::Reject;
  const bool scoresShown = state.phase >= StepPhase::Score;
  for (size_t i = 0; i < step.candidates.size(); ++i) {
    const Candidate& c = step.candidates[i];
    Verdict shown = c.verdict;
    const bool survives = c.verdict == Verdict::Accepted || c.verdict == Verdict::LowerScore;
    if (!verdictsShown || (survives && !scoresShown)) shown = Verdict::LowerScore;
    shapes.byVerdict[static_cast<size_t>(shown)].point(c.position);
    // A and B are labelled already.
    if (c.verdict != Verdict::IsBaseVertex)
      labels_.push_back({c.position,
                         c.vertex < 0 ? tr("%1 Opt").arg(i + 1) : QString::number(i + 1),
                         c.vertex < 0 ? kOpt : verdictColour(shown)});
    bounds_.extend(c.position);
    if (static_cast<int>(i) == state.selectedCandidate) shapes.ring.point(c.position);
    if (!verdictsShown || c.verdict != Verdict::CrossesFront) continue;
    // The sides AC and BC it would have made, and where they cross the front.
    shapes.trial.add(A, c.position);
    shapes.trial.add(B, c.position);
    for (const auto& [u, v] : front) {
      if (!mesh.hasPoint(u) || !mesh.hasPoint(v)) continue;
      for (const auto& [end, endId] :
           {std::pair{A, step.base.first}, std::pair{B, step.base.second}}) {
        if (u == endId || v == endId || u == c.vertex || v == c.vertex) continue;
        if (auto x = crossingPoint(end, c.position, mesh.point(u), mesh.point(v))) {
          shapes.marks.add(*x + markSize * Vec2(-1, -1), *x + markSize * Vec2(1, 1));
          shapes.marks.add(*x + markSize * Vec2(-1, 1), *x + markSize * Vec2(1, -1));
        }
      }
    }
  }
}

void StepOverlayLayer::showStep(const StepShapes& shapes, int selectedCandidate) {
  show(base_, shapes.base);
  show(opt_, shapes.opt);
  show(balls_, shapes.balls);
  show(removed_, shapes.removed);
  show(added_, shapes.added);
  show(trialSides_, shapes.trial);
  show(crossMarks_, shapes.marks);
  show(selectedRing_, shapes.ring);
  show(newTriangleOutline_, shapes.triangleOutline);
  newTriangle_.setGeometry(shapes.trianglePoints, shapes.triangleIds);
  for (size_t v = 0; v < shapes.byVerdict.size(); ++v) show(*candidates_[v], shapes.byVerdict[v]);
  selected_ = shapes.ring.ids.empty() ? -1 : selectedCandidate;
  crossingMarks_ = static_cast<int>(shapes.marks.ids.size() / 4);  // two strokes per mark
}

bool StepOverlayLayer::showProblems(const TriMesh& mesh,
                                    const std::vector<FrontProblem>& problems) {
  Lines problemEdges, problemPoints;
  for (const FrontProblem& p : problems) {
    for (const auto& [a, b] : p.edges)
      if (mesh.hasPoint(a) && mesh.hasPoint(b)) problemEdges.add(mesh.point(a), mesh.point(b));
    problemPoints.point(p.where);
  }
  show(problemEdges_, problemEdges);
  show(problemPoints_, problemPoints);
  return !problemPoints.ids.empty();
}

void StepOverlayLayer::placeLabels() {
  const size_t wanted = labelsWanted_ && isVisible() ? labels_.size() : 0;
  while (textActors_.size() < wanted) {
    auto text = vtkSmartPointer<vtkTextActor>::New();
    vtkTextProperty* p = text->GetTextProperty();
    p->SetFontSize(kLabelFontPixels);
    p->BoldOn();
    p->ShadowOff();
    p->SetFontFamilyToArial();
    p->SetBackgroundColor(1.0, 1.0, 1.0);
    p->SetBackgroundOpacity(0.75);
    p->SetVerticalJustificationToBottom();
    text->GetPositionCoordinate()->SetCoordinateSystemToWorld();
    text->PickableOff();
    if (view_) {
      view_->renderer()->AddActor2D(text);
      view_->setPropRole(text, PropRole::Live);
    }
    textActors_.push_back(text);
  }
  // Labels in priority order (A, B, Opt, then the candidates by rank) each take the first free
  // corner around their point; one that finds none is left out (the Inspector lists them all).
  labelBoxes_.clear();
  QFont font;
  font.setBold(true);
  font.setPixelSize(kLabelFontPixels);
  const QFontMetricsF metrics(font);
  const double s = worldPerPixel_ > 0 ? worldPerPixel_ : 1.0;
  for (size_t i = 0; i < textActors_.size(); ++i) {
    vtkTextActor* text = textActors_[i];
    if (i >= wanted) {
      text->SetVisibility(false);
      continue;
    }
    const Label& label = labels_[i];
    // Logical pixels, y down, relative to the world origin: only differences matter.
    const QPointF at(label.at.x() / s, -label.at.y() / s);
    const QSizeF size(metrics.horizontalAdvance(label.text) + 4, metrics.height() + 2);
    std::optional<QRectF> placed;
    bool right = true, above = true;
    for (const auto& [r, a] :
         {std::pair{true, true}, {false, true}, {true, false}, {false, false}}) {
      const QPointF corner(
          r ? at.x() + kLabelOffsetPixels : at.x() - kLabelOffsetPixels - size.width(),
          a ? at.y() - kLabelOffsetPixels - size.height() : at.y() + kLabelOffsetPixels);
      const QRectF box(corner, size);
      if (std::none_of(labelBoxes_.begin(), labelBoxes_.end(),
                       [&box](const QRectF& b) { return b.intersects(box); })) {
        placed = box;
        right = r;
        above = a;
        break;
      }
    }
    if (!placed) {
      text->SetVisibility(false);
      continue;
    }
    labelBoxes_.push_back(*placed);
    text->SetInput(label.text.toUtf8().constData());
    vtkTextProperty* p = text->GetTextProperty();
    setColour(p, label.colour.darker(115));
    p->SetFontSize(static_cast<int>(std::lround(kLabelFontPixels * dpr_)));
    if (right)
      p->SetJustificationToLeft();
    else
      p->SetJustificationToRight();
    if (above)
      p->SetVerticalJustificationToBottom();
    else
      p->SetVerticalJustificationToTop();
    const double dx = (right ? 1 : -1) * kLabelOffsetPixels * s;
    const double dy = (above ? 1 : -1) * kLabelOffsetPixels * s;
    text->GetPositionCoordinate()->SetValue(label.at.x() + dx, label.at.y() + dy, 6.0);
    text->SetVisibility(true);
  }
}

void StepOverlayLayer::applyVisibility() {
  const bool on = isVisible();
  for (PolyActor* a : actors()) a->setVisible(on);
  frontLines_.setVisible(on && frontWanted_);
  frontTicks_.setVisible(on && frontWanted_);
  placeLabels();
}

}  // namespace fm::ui
