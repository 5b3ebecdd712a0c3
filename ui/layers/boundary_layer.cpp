#include "ui/layers/boundary_layer.h"

#include <vtkActor.h>
#include <vtkPoints.h>

#include <cmath>
#include <numbers>

#include "ui/style/colours.h"
#include "ui/view/vtk_view.h"

namespace fm::ui {

namespace {

constexpr double kHoleGlyphPixels = 6.0;
constexpr double kRegionGlyphPixels = 5.0;
constexpr int kCircleSides = 48;
// Vertices closer than this on screen are not drawn: they would merge into a dark bead string.
constexpr double kMinPixelsBetweenVertices = 9.0;

// Two strokes through each point: an "x" (rotated) or a "+".
void addCross(std::vector<Vec2>& pts, std::vector<int>& ids, const Vec2& c, double r,
              bool rotated) {
  const Vec2 d1 = rotated ? Vec2(r, r) : Vec2(r, 0);
  const Vec2 d2 = rotated ? Vec2(r, -r) : Vec2(0, r);
  for (const Vec2& d : {d1, d2}) {
    ids.push_back(static_cast<int>(pts.size()));
    pts.push_back(c - d);
    ids.push_back(static_cast<int>(pts.size()));
    pts.push_back(c + d);
  }
}

bool validSegment(const Domain& d, const Segment& s) {
  const int n = static_cast<int>(d.vertices.size());
  return s.a >= 0 && s.b >= 0 && s.a < n && s.b < n;
}

}  // namespace

namespace {
const Domain kNoDomain;
}  // namespace

BoundaryLayer::BoundaryLayer(QObject* parent)
    : ViewLayer(parent),
      domain_(&kNoDomain),
      segments_(PolyActor::Kind::Lines, colours::kBoundary, layer_depth::kBoundary),
      vertices_(PolyActor::Kind::Points, colours::kBoundaryVertex, layer_depth::kBoundaryVertices),
      targetSizes_(PolyActor::Kind::Lines, colours::kTargetSize, layer_depth::kBoundary),
      holes_(PolyActor::Kind::Lines, colours::kHole.darker(140), layer_depth::kBoundary),
      regions_(PolyActor::Kind::Lines, colours::kConstraint, layer_depth::kBoundary),
      issueSegments_(PolyActor::Kind::Lines, colours::kInvalid, layer_depth::kBoundary + 0.1),
      issueVertices_(PolyActor::Kind::Points, colours::kInvalid,
                     layer_depth::kBoundaryVertices + 0.1),
      warningSegments_(PolyActor::Kind::Lines, QColor(0xf0, 0xa2, 0x02),
                       layer_depth::kBoundary + 0.05),
      issuePoints_(PolyActor::Kind::Points, colours::kInvalid, layer_depth::kSelection + 0.2),
      selectedSegments_(PolyActor::Kind::Lines, colours::kSelection, layer_depth::kBoundary + 0.2),
      selectedVertices_(PolyActor::Kind::Points, colours::kSelection,
                        layer_depth::kSelection + 0.1),
      selectedHoles_(PolyActor::Kind::Lines, colours::kSelection, layer_depth::kSelection) {
  points_->SetDataTypeToDouble();
  for (PolyActor* a : {&segments_, &vertices_, &issueSegments_, &issueVertices_, &warningSegments_,
                       &selectedSegments_, &selectedVertices_})
    a->setSharedPoints(points_);
  segments_.setSize(2.0);
  vertices_.setSize(7.0);
  targetSizes_.setSize(1.0);
  holes_.setSize(2.0);
  regions_.setSize(1.5);
  issueSegments_.setSize(3.5);
  warningSegments_.setSize(3.0);
  issueVertices_.setSize(9.0);
  issuePoints_.setSize(9.0);
  selectedSegments_.setSize(4.0);
  selectedVertices_.setSize(11.0);
  selectedHoles_.setSize(3.0);

  rebuild();
}

void BoundaryLayer::setDomain(const Domain& domain) {
  domain_ = &domain;
  rebuild();
}

void BoundaryLayer::domainChanged() {
  rebuild();
}

void BoundaryLayer::targetSizesChanged() {
  rebuildTargetSizes();
  emit changed();
}

BoundaryLayer::~BoundaryLayer() = default;

std::vector<PolyActor*> BoundaryLayer::actors() const {
  auto* self = const_cast<BoundaryLayer*>(this);
  return {&self->segments_,         &self->vertices_,
          &self->targetSizes_,      &self->holes_,
          &self->regions_,          &self->issueSegments_,
          &self->issueVertices_,    &self->warningSegments_,
          &self->issuePoints_,      &self->selectedSegments_,
          &self->selectedVertices_, &self->selectedHoles_};
}

void BoundaryLayer::attach(VtkView& view) {
  for (PolyActor* a : actors()) a->addTo(view.renderer());
  applyVisibility();
}

void BoundaryLayer::detach(VtkView& view) {
  for (PolyActor* a : actors()) a->removeFrom(view.renderer());
}

BBox BoundaryLayer::bounds() const {
  BBox box = domain_->bounds();
  for (const Vec2& h : domain_->holes) box.extend(h);
  return box;
}

void BoundaryLayer::viewChanged(const VtkView& view) {
  const double wpp = view.worldPerPixel();
  const double dpr = view.devicePixelRatioF();
  if (dpr != dpr_) {
    dpr_ = dpr;
    for (PolyActor* a : actors()) a->setDevicePixelRatio(dpr);
  }
  if (wpp != worldPerPixel_) {
    const bool readable = verticesReadable();
    worldPerPixel_ = wpp;
    rebuildGlyphs();
    if (readable != verticesReadable()) applyVisibility();
  }
}

void BoundaryLayer::updatePoints() {
  const Domain& d = *domain_;
  points_->SetNumberOfPoints(static_cast<vtkIdType>(d.vertices.size()));
  for (size_t v = 0; v < d.vertices.size(); ++v) {
    const Vec2& p = d.vertices[v].position;
    points_->SetPoint(static_cast<vtkIdType>(v), p.x(), p.y(), 0.0);
  }
  points_->Modified();
  for (PolyActor* a : {&segments_, &vertices_, &issueSegments_, &issueVertices_, &warningSegments_,
                       &selectedSegments_, &selectedVertices_})
    a->pointsModified();
}

void BoundaryLayer::rebuild() {
  const Domain& d = *domain_;
  updatePoints();
  std::vector<int> lines;
  lines.reserve(2 * d.segments.size());
  double total = 0.0;
  for (const Segment& s : d.segments) {
    if (!validSegment(d, s)) continue;
    lines.push_back(s.a);
    lines.push_back(s.b);
    total += (d.point(s.a) - d.point(s.b)).norm();
  }
  meanSegmentLength_ = lines.empty() ? 0.0 : total / static_cast<double>(lines.size() / 2);
  segments_.setCells(lines);
  std::vector<int> verts(d.vertices.size());
  for (size_t v = 0; v < verts.size(); ++v) verts[v] = static_cast<int>(v);
  vertices_.setCells(verts);
  // Ids may have shifted: drop what no longer exists.
  DomainSelection kept;
  for (int v : selection_.vertices)
    if (v < static_cast<int>(d.vertices.size())) kept.vertices.insert(v);
  for (int s : selection_.segments)
    if (s < static_cast<int>(d.segments.size())) kept.segments.insert(s);
  for (int h : selection_.holes)
    if (h < static_cast<int>(d.holes.size())) kept.holes.insert(h);
  selection_ = kept;
  rebuildSelection();
  rebuildIssues();
  rebuildGlyphs();
  rebuildTargetSizes();
  applyVisibility();
  emit changed();
}

void BoundaryLayer::verticesMoved(const QVector<int>& moved) {
  const Domain& d = *domain_;
  for (int v : moved) {
    if (v < 0 || v >= static_cast<int>(d.vertices.size()) || v >= points_->GetNumberOfPoints())
      continue;
    const Vec2& p = d.point(v);
    points_->SetPoint(v, p.x(), p.y(), 0.0);
  }
  points_->Modified();
  for (PolyActor* a : {&segments_, &vertices_, &issueSegments_, &issueVertices_, &warningSegments_,
                       &selectedSegments_, &selectedVertices_})
    a->pointsModified();
  rebuildTargetSizes();
  emit changed();
}

void BoundaryLayer::setSelection(const DomainSelection& selection) {
  if (selection == selection_) return;
  selection_ = selection;
  rebuildSelection();
  applyVisibility();
  emit changed();
}

void BoundaryLayer::rebuildSelection() {
  const Domain& d = *domain_;
  std::vector<int> lines;
  for (int s : selection_.segments) {
    if (s < 0 || s >= static_cast<int>(d.segments.size())) continue;
    const Segment& seg = d.segments[static_cast<size_t>(s)];
    if (!validSegment(d, seg)) continue;
    lines.push_back(seg.a);
    lines.push_back(seg.b);
  }
  selectedSegments_.setCells(lines);
  selectedVertices_.setCells(selection_.vertexList());
  rebuildGlyphs();
}

void BoundaryLayer::setIssues(const std::vector<DomainIssue>& issues) {
  issues_ = issues;
  rebuildIssues();
  applyVisibility();
  emit changed();
}

void BoundaryLayer::rebuildIssues() {
  const Domain& d = *domain_;
  std::vector<int> errorLines, warningLines, errorVertices;
  std::vector<Vec2> points;
  std::vector<int> pointIds;
  for (const DomainIssue& issue : issues_) {
    const bool error = issue.severity == DomainIssue::Severity::Error;
    for (int s : issue.segments) {
      if (s < 0 || s >= static_cast<int>(d.segments.size())) continue;
      const Segment& seg = d.segments[static_cast<size_t>(s)];
      if (!validSegment(d, seg)) continue;
      auto& lines = error ? errorLines : warningLines;
      lines.push_back(seg.a);
      lines.push_back(seg.b);
    }
    if (error)
      for (int v : issue.vertices)
        if (v >= 0 && v < static_cast<int>(d.vertices.size())) errorVertices.push_back(v);
    if (error && issue.point.allFinite() && issue.kind != DomainIssue::Kind::EmptyDomain) {
      pointIds.push_back(static_cast<int>(points.size()));
      points.push_back(issue.point);
    }
  }
  issueSegments_.setCells(errorLines);
  warningSegments_.setCells(warningLines);
  issueVertices_.setCells(errorVertices);
  issuePoints_.setGeometry(points, pointIds);
}

void BoundaryLayer::rebuildGlyphs() {
  const Domain& d = *domain_;
  std::vector<Vec2> pts, selPts, regionPts;
  std::vector<int> ids, selIds, regionIds;
  const double r = kHoleGlyphPixels * worldPerPixel_;
  for (size_t h = 0; h < d.holes.size(); ++h) {
    const bool selected = selection_.holes.count(static_cast<int>(h)) > 0;
    addCross(selected ? selPts : pts, selected ? selIds : ids, d.holes[h], r, true);
  }
  for (const Region& region : d.regions)
    addCross(regionPts, regionIds, region.point, kRegionGlyphPixels * worldPerPixel_, false);
  holes_.setGeometry(pts, ids);
  selectedHoles_.setGeometry(selPts, selIds);
  regions_.setGeometry(regionPts, regionIds);
}

void BoundaryLayer::rebuildTargetSizes() {
  const Domain& d = *domain_;
  std::vector<Vec2> pts;
  std::vector<int> ids;
  for (const DomainVertex& v : d.vertices) {
    if (!(v.targetSize > 0) || !std::isfinite(v.targetSize)) continue;
    const int first = static_cast<int>(pts.size());
    const double radius = 0.5 * v.targetSize;
    for (int k = 0; k < kCircleSides; ++k) {
      const double a = 2.0 * std::numbers::pi * k / kCircleSides;
      pts.push_back(v.position + radius * Vec2(std::cos(a), std::sin(a)));
      ids.push_back(first + k);
      ids.push_back(first + (k + 1) % kCircleSides);
    }
  }
  targetSizes_.setGeometry(pts, ids);
  targetSizes_.setVisible(isVisible() && targetSizesVisible_);
}

void BoundaryLayer::setVerticesVisible(bool visible) {
  verticesVisible_ = visible;
  applyVisibility();
  emit changed();
}

void BoundaryLayer::setTargetSizesVisible(bool visible) {
  targetSizesVisible_ = visible;
  applyVisibility();
  emit changed();
}

bool BoundaryLayer::verticesReadable() const {
  return meanSegmentLength_ <= 0 ||
         meanSegmentLength_ / worldPerPixel_ >= kMinPixelsBetweenVertices;
}

void BoundaryLayer::applyVisibility() {
  const bool on = isVisible();
  for (PolyActor* a : actors()) a->setVisible(on);
  vertices_.setVisible(on && verticesVisible_ && verticesReadable());
  targetSizes_.setVisible(on && targetSizesVisible_);
}

}  // namespace fm::ui
