#include "ui/layers/mesh_layer.h"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkLookupTable.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderer.h>
#include <vtkShaderProperty.h>
#include <vtkTexture.h>
#include <vtkTypeInt32Array.h>
#include <vtkUnsignedCharArray.h>

#include <QLocale>
#include <QObject>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "core/quality/quality_stats.h"
#include "ui/layers/mesh_raster.h"
#include "ui/style/colours.h"
#include "ui/style/quality_colours.h"
#include "ui/view/parallel_ranges.h"
#include "ui/view/vtk_helpers.h"
#include "ui/view/vtk_view.h"

namespace fm::ui {

namespace {

// Edges closer than this on screen turn into a grey haze: they are hidden, as are the vertices
// below the second threshold.
constexpr double kMinPixelsForEdges = 5.0;
// Between these two spacings the edges fade in from a light grey to their full colour, so a
// dense mesh does not turn dark.
constexpr double kFullEdgePixels = 18.0;
const QColor kFaintEdge(0xa8, 0xb4, 0xc0);
constexpr double kMinPixelsForVertices = 10.0;
// The most of the view's width or height the partition legend may take beside or above the
// data, as the colour bar.
constexpr double kLegendMostOfView = ColourBar::kMostOfWidth;
constexpr int kMaxFreshTriangles = 4096;
// Triangles mapped to colours per task.
constexpr int kColourGrain = 32768;

float triangleValue(const TriMesh& mesh, int t, MeshLayer::Colouring colouring, Metric metric,
                    const PartitionPalette& palette) {
  if (colouring == MeshLayer::Colouring::Partition) {
    const int tag =
        mesh.tags.size() == mesh.triangles.size() ? mesh.tags[static_cast<size_t>(t)] : 0;
    return static_cast<float>(std::max(0, palette.indexOfTag(tag)));
  }
  const Triangle& tri = mesh.triangle(t);
  return static_cast<float>(
      evaluate(metric, mesh.point(tri[0]), mesh.point(tri[1]), mesh.point(tri[2])));
}

// Sets an array's tuple count and keeps its values. VTK's SetNumberOfTuples reallocates without
// copying when it grows, which would lose what a growing mesh already drew: grow with Resize
// (which copies) first, doubling, so a mesh growing by a few points per step is not copied each
// time.
void growKeeping(vtkDataArray* array, vtkIdType tuples) {
  const vtkIdType have = array->GetNumberOfTuples();
  if (tuples > have && tuples * array->GetNumberOfComponents() > array->GetSize())
    array->Resize(std::max(tuples, 2 * have));
  array->SetNumberOfTuples(tuples);
}

}  // namespace

MeshLayer::MeshLayer(QObject* parent) : ViewLayer(parent) {
  points_->SetDataTypeToDouble();
  faces_->SetPoints(points_);
  faces_->SetPolys(cells_);
  scalars_->SetName("quality");
  faces_->GetCellData()->SetScalars(scalars_);
  // The mapper takes the colours as they are: mapped on all cores, once for the faces and the
  // image.
  colours_->SetName("colours");
  colours_->SetNumberOfComponents(4);
  faces_->GetCellData()->AddArray(colours_);
  facesMapper_->SetInputData(faces_);
  facesMapper_->SetScalarModeToUseCellFieldData();
  facesMapper_->SelectColorArray("colours");
  facesMapper_->SetColorModeToDirectScalars();
  facesActor_->SetMapper(facesMapper_);
  vtkProperty* faceProperty = facesActor_->GetProperty();
  faceProperty->LightingOff();
  const auto edge = rgb(colours::kMeshEdge);
  faceProperty->SetEdgeColor(edge[0], edge[1], edge[2]);
  facesActor_->SetPosition(0, 0, layer_depth::kMesh);

  // Drawn exactly like the faces (the same property, colours and depth).
  freshPoints_->SetDataTypeToDouble();
  fresh_->SetPoints(freshPoints_);
  fresh_->SetPolys(freshCells_);
  freshColours_->SetNumberOfComponents(4);
  fresh_->GetCellData()->SetScalars(freshColours_);
  freshMapper_->SetInputData(fresh_);
  freshMapper_->SetScalarModeToUseCellData();
  freshMapper_->SetColorModeToDirectScalars();
  freshActor_->SetMapper(freshMapper_);
  freshActor_->SetProperty(faceProperty);
  freshActor_->SetPosition(0, 0, layer_depth::kMesh);
  // Once the faces are drawn with every triangle, the fresh ones are in that picture; so they
  // are once a quick frame has drawn them into the view's cached picture. The fresh actor then
  // hides after the frame, so that a still frame does not draw them twice.
  auto* drawn = vtkCallbackCommand::New();
  drawn->SetClientData(this);
  drawn->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    static_cast<MeshLayer*>(client)->freshDrawn();
  });
  drawObserver_ = facesMapper_->AddObserver(vtkCommand::StartEvent, drawn);
  drawn->Delete();
  auto* freshDrawn = vtkCallbackCommand::New();
  freshDrawn->SetClientData(this);
  freshDrawn->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    auto* self = static_cast<MeshLayer*>(client);
    if (self->view_ && self->view_->moving()) self->freshDrawn();
  });
  freshDrawObserver_ = freshMapper_->AddObserver(vtkCommand::StartEvent, freshDrawn);
  freshDrawn->Delete();

  vertices_->SetPoints(points_);
  vertices_->SetVerts(vertexCells_);
  verticesMapper_->SetInputData(vertices_);
  verticesMapper_->ScalarVisibilityOff();
  verticesActor_->SetMapper(verticesMapper_);
  verticesActor_->GetProperty()->LightingOff();
  verticesActor_->GetProperty()->RenderPointsAsSpheresOn();
  setColour(verticesActor_->GetProperty(), colours::kMeshVertex);
  verticesActor_->SetPosition(0, 0, layer_depth::kMeshEdges);

  highlightData_->SetPoints(points_);
  highlightData_->SetPolys(highlightCells_);
  highlightMapper_->SetInputData(highlightData_);
  highlightMapper_->ScalarVisibilityOff();
  highlightActor_->SetMapper(highlightMapper_);
  vtkProperty* hp = highlightActor_->GetProperty();
  hp->LightingOff();
  setColour(hp, colours::kHighlight);
  hp->EdgeVisibilityOn();
  const auto hedge = rgb(colours::kHighlight.darker(170));
  hp->SetEdgeColor(hedge[0], hedge[1], hedge[2]);
  highlightActor_->SetPosition(0, 0, layer_depth::kHighlight);

  // One texel per pixel, at the faces' depth: the quad's corners are the image's pixel corners.
  imageTexture_->SetInputData(image_);
  imageTexture_->InterpolateOff();
  imageTexture_->RepeatOff();
  imageTexture_->EdgeClampOn();
  imageTexture_->MipmapOff();
  imageCorners_->SetDataTypeToDouble();
  imageCorners_->SetNumberOfPoints(4);
  vtkNew<vtkFloatArray> tcoords;
  tcoords->SetNumberOfComponents(2);
  for (const auto& [u, v] : {std::pair{0.f, 0.f}, {1.f, 0.f}, {1.f, 1.f}, {0.f, 1.f}})
    tcoords->InsertNextTuple2(u, v);
  vtkNew<vtkCellArray> quad;
  const vtkIdType corners[4] = {0, 1, 2, 3};
  quad->InsertNextCell(4, corners);
  imageQuad_->SetPoints(imageCorners_);
  imageQuad_->SetPolys(quad);
  imageQuad_->GetPointData()->SetTCoords(tcoords);
  imageMapper_->SetInputData(imageQuad_);
  imageMapper_->ScalarVisibilityOff();
  imageActor_->SetMapper(imageMapper_);
  imageActor_->SetTexture(imageTexture_);
  imageActor_->GetProperty()->LightingOff();
  imageActor_->GetProperty()->SetColor(1.0, 1.0, 1.0);
  // Opaque, where a triangle falls: VTK would draw a translucent texture in its order-independent
  // translucency pass, blended with what else is translucent.
  imageActor_->ForceOpaqueOn();
  imageActor_->GetShaderProperty()->AddFragmentShaderReplacement(
      "//VTK::TCoord::Impl", true, "//VTK::TCoord::Impl\n  if (gl_FragData[0].a < 0.5) discard;\n",
      false);
  imageActor_->SetPosition(0, 0, layer_depth::kMesh);
  imageActor_->SetVisibility(false);

  updateLookupTable();
  updateLook();
}

MeshLayer::~MeshLayer() {
  facesMapper_->RemoveObserver(drawObserver_);
  freshMapper_->RemoveObserver(freshDrawObserver_);
  if (renderer_) renderer_->RemoveObserver(renderObserver_);
}

void MeshLayer::freshDrawn() {
  freshFrom_ = shownTriangles_;
  freshChanged_.clear();
  // Not while VTK draws the frame.
  QMetaObject::invokeMethod(
      this, [this] { updateLook(); }, Qt::QueuedConnection);
}

void MeshLayer::attach(VtkView& view) {
  view_ = &view;
  vtkRenderer* r = view.renderer();
  r->AddActor(facesActor_);
  r->AddActor(imageActor_);
  r->AddActor(freshActor_);
  // The image is drawn once per frame at most, however many changes the frame shows.
  renderer_ = r;
  auto* starting = vtkCallbackCommand::New();
  starting->SetClientData(this);
  starting->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    auto* self = static_cast<MeshLayer*>(client);
    if (self->drawsImage_ && self->imageStale_) self->drawImage();
  });
  renderObserver_ = r->AddObserver(vtkCommand::StartEvent, starting);
  starting->Delete();
  invalidateImage();
  view.setPropRole(facesActor_, PropRole::Growing);
  view.setPropRole(freshActor_, PropRole::Fresh);
  r->AddActor(verticesActor_);
  r->AddActor(highlightActor_);
  colourBar_.addTo(r);
  legend_.addTo(r);
  applyVisibility();
}

void MeshLayer::detach(VtkView& view) {
  view_ = nullptr;
  vtkRenderer* r = view.renderer();
  r->RemoveObserver(renderObserver_);
  renderer_ = nullptr;
  r->RemoveActor(facesActor_);
  r->RemoveActor(imageActor_);
  r->RemoveActor(freshActor_);
  view.forgetProp(facesActor_);
  view.forgetProp(freshActor_);
  r->RemoveActor(verticesActor_);
  r->RemoveActor(highlightActor_);
  colourBar_.removeFrom(r);
  legend_.removeFrom(r);
}

BBox MeshLayer::bounds() const {
  return bounds_;
}

bool MeshLayer::legendFitsBeside() const {
  const QRectF box = legend_.box();
  const double m = ColourLegend::kMargin;
  return box.width() + 2 * m <= kLegendMostOfView * viewWidth_ &&
         box.height() + 2 * m <= viewHeight_;
}

bool MeshLayer::legendFitsAbove() const {
  const QRectF box = legend_.box();
  const double m = ColourLegend::kMargin;
  return box.height() + 2 * m <= kLegendMostOfView * viewHeight_ &&
         box.width() + 2 * m <= viewWidth_;
}

QMargins MeshLayer::fitMargins() const {
  if (legend_.isVisible()) {
    // The legend sits in the top right corner: keep the data beside it or below it, whichever
    // leaves the data larger.
    const QRectF box = legend_.box();
    const double m = ColourLegend::kMargin;
    const QMargins right(0, 0, static_cast<int>(std::ceil(box.width() + 2 * m)), 0);
    const QMargins top(0, static_cast<int>(std::ceil(box.height() + 2 * m)), 0, 0);
    if (!legendFitsAbove()) return right;
    if (!legendFitsBeside()) return top;
    const Vec2 size = bounds_.size();
    if (!(size.x() > 0 && size.y() > 0)) return right;
    auto scale = [&](const QMargins& margins) {
      return std::min((viewWidth_ - margins.left() - margins.right()) / size.x(),
                      (viewHeight_ - margins.top() - margins.bottom()) / size.y());
    };
    return scale(top) > scale(right) ? top : right;
  }
  if (!colourBar_.isShown()) return {};
  return {0, 0, static_cast<int>(std::ceil(colourBar_.box().width() + 2 * ColourBar::kMargin)), 0};
}

void MeshLayer::setMesh(std::shared_ptr<const TriMesh> mesh) {
  mesh_ = std::move(mesh);
  source_ = mesh_.get();
  highlight_.clear();
  rebuild();
}

void MeshLayer::rebuildFrom(const TriMesh& mesh) {
  mesh_.reset();
  source_ = &mesh;
  highlight_.clear();
  rebuild();
}

void MeshLayer::rebuild() {
  shownPoints_ = 0;
  shownTriangles_ = 0;
  bounds_ = BBox();
  area_ = 0.0;
  points_->SetNumberOfPoints(0);
  connectivity_->SetNumberOfValues(0);
  vertexIds_->SetNumberOfValues(0);
  scalars_->SetNumberOfValues(0);
  colours_->SetNumberOfTuples(0);
  updatePalette();
  freshFrom_ = std::numeric_limits<int>::max();
  freshChanged_.clear();
  if (source_) appendRange(*source_, 0, 0);
  freshFrom_ = shownTriangles_;
  updateFresh();
  cells_->SetData(3, connectivity_);
  vertexCells_->SetData(1, vertexIds_);
  rebuildHighlight();
  invalidateImage();
  updateLook();
  emit changed();
}

void MeshLayer::appendFrom(const TriMesh& mesh) {
  if (&mesh != source_) {
    rebuildFrom(mesh);
    return;
  }
  if (mesh.numPoints() < shownPoints_ || mesh.numTriangles() < shownTriangles_) {
    rebuild();
    return;
  }
  const int firstTriangle = shownTriangles_;
  appendRange(mesh, shownPoints_, shownTriangles_);
  // What a jump forward or a long run of steps gained is drawn by the faces: past a few
  // thousand triangles, that is cheaper than the fresh actor. The image is drawn again whole.
  const bool redrawFaces =
      drawsImage_ ||
      shownTriangles_ - freshFrom_ + static_cast<int>(freshChanged_.size()) > kMaxFreshTriangles;
  if (redrawFaces) {
    freshFrom_ = shownTriangles_;
    freshChanged_.clear();
  }
  updateFresh();
  cells_->SetData(3, connectivity_);
  vertexCells_->SetData(1, vertexIds_);
  invalidateImage();
  if (palette_.fromTree && shownTriangles_ > firstTriangle) {
    addMade(palette_, mesh, partition_.get(), firstTriangle);
    updateLegend();
  }
  updateLook();
  if (redrawFaces)
    emit changed();
  else
    emit grown();
}

void MeshLayer::cutToCounts(const TriMesh& mesh) {
  // The arrays keep their first values when they shrink.
  const int np = mesh.numPoints(), nt = mesh.numTriangles();
  if (np < shownPoints_) {
    points_->SetNumberOfPoints(np);
    vertexIds_->SetNumberOfValues(np);
    vertexCells_->SetData(1, vertexIds_);
    shownPoints_ = np;
  }
  if (nt < shownTriangles_) {
    connectivity_->SetNumberOfValues(3 * static_cast<vtkIdType>(nt));
    scalars_->SetNumberOfValues(nt);
    colours_->SetNumberOfTuples(nt);
    cells_->SetData(3, connectivity_);
    shownTriangles_ = nt;
  }
}

void MeshLayer::updateFrom(const TriMesh& mesh, const std::vector<int>& points,
                           const std::vector<int>& triangles) {
  if (!source_ || mesh.numPoints() > shownPoints_ || mesh.numTriangles() > shownTriangles_) {
    rebuildFrom(mesh);
    return;
  }
  if (&mesh != source_) {
    mesh_.reset();
    source_ = &mesh;
  }
  cutToCounts(mesh);
  for (int v : points) {
    if (v < 0 || v >= shownPoints_) continue;
    const Vec2& p = mesh.point(v);
    points_->SetPoint(v, p.x(), p.y(), 0.0);
    bounds_.extend(p);
  }
  int* ids = shownTriangles_ > 0 ? connectivity_->GetPointer(0) : nullptr;
  float* values = shownTriangles_ > 0 ? scalars_->GetPointer(0) : nullptr;
  for (int t : triangles) {
    if (t < 0 || t >= shownTriangles_) continue;
    const Triangle& tri = mesh.triangle(t);
    ids[3 * t] = tri[0];
    ids[3 * t + 1] = tri[1];
    ids[3 * t + 2] = tri[2];
    values[t] = triangleValue(mesh, t, colouring_, metric_, palette_);
    freshChanged_.push_back(t);
  }
  updateColours(triangles);
  if (!points.empty()) points_->Modified();
  if (!triangles.empty()) {
    connectivity_->Modified();
    cells_->Modified();
    scalars_->Modified();
  }
  std::sort(freshChanged_.begin(), freshChanged_.end());
  freshChanged_.erase(std::unique(freshChanged_.begin(), freshChanged_.end()), freshChanged_.end());
  std::erase_if(freshChanged_, [this](int t) { return t >= shownTriangles_; });
  // As for appendFrom: past a few thousand triangles, drawing the faces once is cheaper.
  const bool redrawFaces = drawsImage_ || shownTriangles_ - std::min(freshFrom_, shownTriangles_) +
                                                  static_cast<int>(freshChanged_.size()) >
                                              kMaxFreshTriangles;
  if (redrawFaces) {
    freshFrom_ = shownTriangles_;
    freshChanged_.clear();
  }
  updateFresh();
  if (!highlight_.empty()) rebuildHighlight();
  invalidateImage();
  updateLook();
  if (redrawFaces)
    emit changed();
  else
    emit grown();
}

void MeshLayer::updateFresh() {
  const int first = std::min(freshFrom_, shownTriangles_);
  // The changed triangles before the appended range, then the range.
  std::vector<int> fresh;
  for (int t : freshChanged_)
    if (t < first) fresh.push_back(t);
  const int count = static_cast<int>(fresh.size()) + shownTriangles_ - first;
  for (int t = first; t < shownTriangles_; ++t) fresh.push_back(t);
  freshPoints_->SetNumberOfPoints(3 * static_cast<vtkIdType>(count));
  vtkNew<vtkTypeInt32Array> ids;
  ids->SetNumberOfValues(3 * static_cast<vtkIdType>(count));
  freshColours_->SetNumberOfTuples(count);
  const unsigned char* colours = shownTriangles_ > 0 ? colours_->GetPointer(0) : nullptr;
  unsigned char* freshColours = count > 0 ? freshColours_->GetPointer(0) : nullptr;
  for (int k = 0; k < count; ++k) {
    const int t = fresh[static_cast<size_t>(k)];
    const Triangle& tri = source_->triangle(t);
    for (int c = 0; c < 3; ++c) {
      const Vec2& p = source_->point(tri[static_cast<size_t>(c)]);
      freshPoints_->SetPoint(3 * k + c, p.x(), p.y(), 0.0);
      ids->SetValue(3 * k + c, 3 * k + c);
    }
    std::memcpy(freshColours + 4 * k, colours + 4 * static_cast<size_t>(t), 4);
  }
  freshCells_->SetData(3, ids);
  freshPoints_->Modified();
  freshColours_->Modified();
  fresh_->Modified();
}

void MeshLayer::appendRange(const TriMesh& mesh, int firstPoint, int firstTriangle) {
  const int np = mesh.numPoints();
  const int nt = mesh.numTriangles();
  growKeeping(points_->GetData(), np);
  growKeeping(vertexIds_, np);
  // Straight into the arrays (points_ holds doubles).
  double* xyz = np > 0 ? static_cast<double*>(points_->GetVoidPointer(0)) : nullptr;
  int* vertexIds = np > 0 ? vertexIds_->GetPointer(0) : nullptr;
  for (int i = firstPoint; i < np; ++i) {
    const Vec2& p = mesh.point(i);
    xyz[3 * i] = p.x();
    xyz[3 * i + 1] = p.y();
    xyz[3 * i + 2] = 0.0;
    vertexIds[i] = i;
    bounds_.extend(p);
  }
  growKeeping(connectivity_, 3 * static_cast<vtkIdType>(nt));
  int* ids = connectivity_->GetPointer(0);
  for (int t = firstTriangle; t < nt; ++t) {
    const Triangle& tri = mesh.triangle(t);
    ids[3 * t] = tri[0];
    ids[3 * t + 1] = tri[1];
    ids[3 * t + 2] = tri[2];
    area_ += std::abs(signedArea(mesh.point(tri[0]), mesh.point(tri[1]), mesh.point(tri[2])));
  }
  shownPoints_ = np;
  shownTriangles_ = nt;
  points_->Modified();
  connectivity_->Modified();
  vertexIds_->Modified();
  updateScalars(firstTriangle);
}

void MeshLayer::updateScalars(int firstTriangle, const std::vector<double>* known) {
  growKeeping(scalars_, shownTriangles_);
  growKeeping(colours_, shownTriangles_);
  if (source_ && shownTriangles_ > firstTriangle) {
    float* values = scalars_->GetPointer(0);
    if (firstTriangle == 0 && colouring_ == Colouring::Quality &&
        source_->numTriangles() == shownTriangles_) {
      if (known && known->size() == static_cast<size_t>(shownTriangles_)) {
        std::copy(known->begin(), known->end(), values);
      } else {
        // A whole mesh's quality (a million triangles: tens of ms on one core) on all cores.
        const std::vector<double> quality = qualityValues(*source_, metric_);
        std::copy(quality.begin(), quality.end(), values);
      }
    } else {
      for (int t = firstTriangle; t < shownTriangles_; ++t)
        values[t] = triangleValue(*source_, t, colouring_, metric_, palette_);
    }
  }
  scalars_->Modified();
  updateColours(firstTriangle);
  if (firstTriangle < freshFrom_) updateFresh();
  invalidateImage();
}

void MeshLayer::updateColours(int firstTriangle) {
  // Flat faces show no colours (switching to a colouring maps them all).
  if (colouring_ == Colouring::Flat || shownTriangles_ <= firstTriangle) return;
  // As the mapper would, but on all cores: mapping is read-only once the table is built.
  lookupTable_->Build();
  float* values = scalars_->GetPointer(0);
  unsigned char* colours = colours_->GetPointer(0);
  const int first = std::max(0, firstTriangle);
  parallelRanges(shownTriangles_ - first, kColourGrain, [&](int begin, int end) {
    lookupTable_->MapScalarsThroughTable2(values + first + begin,
                                          colours + 4 * static_cast<size_t>(first + begin),
                                          VTK_FLOAT, end - begin, 1, VTK_RGBA);
  });
  colours_->Modified();
}

void MeshLayer::updateColours(const std::vector<int>& triangles) {
  if (colouring_ == Colouring::Flat || triangles.empty()) return;
  lookupTable_->Build();
  float* values = scalars_->GetPointer(0);
  unsigned char* colours = colours_->GetPointer(0);
  for (int t : triangles)
    if (t >= 0 && t < shownTriangles_)
      lookupTable_->MapScalarsThroughTable2(values + t, colours + 4 * static_cast<size_t>(t),
                                            VTK_FLOAT, 1, 1, VTK_RGBA);
  colours_->Modified();
}

void MeshLayer::updateLookupTable() {
  double low = 0.0;
  double high = 1.0;
  if (colouring_ == Colouring::Partition) {
    const int n = static_cast<int>(palette_.colours.size());
    lookupTable_->SetNumberOfTableValues(n);
    for (int i = 0; i < n; ++i) {
      const QColor& c = palette_.colours[static_cast<size_t>(i)];
      lookupTable_->SetTableValue(i, c.redF(), c.greenF(), c.blueF(), 1.0);
    }
    // Index i maps to the middle of entry i.
    lookupTable_->SetTableRange(-0.5, n - 0.5);
    return;
  }
  std::tie(low, high) = metricRange(metric_);
  fillQualityLookupTable(lookupTable_, metric_);
  const bool degrees = metric_ == Metric::MinAngle || metric_ == Metric::MaxAngle;
  colourBar_.setScale(lookupTable_, low, high, degrees ? 0 : 2, metricShortLabel(metric_));
}

void MeshLayer::setPartition(std::shared_ptr<const PartitionTree> partition) {
  if (partition == partition_) return;
  partition_ = std::move(partition);
  updatePalette();
  updateScalars(0);
  updateLook();
  emit changed();
}

void MeshLayer::setCountingOutOfTree(bool on) {
  if (on == countingOutOfTree_) return;
  countingOutOfTree_ = on;
  updateLegend();
  updateLook();
  emit changed();
}

void MeshLayer::updatePalette() {
  palette_ = source_ ? fm::ui::partitionPalette(*source_, partition_.get())
                     : fm::ui::partitionPalette(TriMesh{}, nullptr);
  if (colouring_ == Colouring::Partition) updateLookupTable();
  updateLegend();
}

void MeshLayer::updateLegend() {
  std::vector<ColourLegend::Row> rows;
  const QLocale locale;
  const int shown = std::min(palette_.leafColours, 4);
  std::vector<QColor> leafSwatch(palette_.colours.begin(), palette_.colours.begin() + shown);
  if (!palette_.fromTree) {
    rows.push_back({leafSwatch, QObject::tr("%n tag(s)", nullptr, palette_.leaves)});
    legend_.setContent(QObject::tr("Tag"), std::move(rows));
    return;
  }
  // While a run is animated its nodes are counted as they are made, out of the tree's.
  auto count = [&](int made, int all) {
    return countingOutOfTree_
               ? QObject::tr("%1/%2").arg(locale.toString(made), locale.toString(all))
               : locale.toString(made);
  };
  rows.push_back(
      {leafSwatch, QObject::tr("Leaves: %1").arg(count(palette_.leaves, palette_.treeLeaves))});
  // Deep trees (millions of triangles) would make a long list: the deepest merges share a row.
  constexpr int kMaxMergeRows = 8;
  const int depths = static_cast<int>(palette_.mergesAtDepth.size());
  for (int d = 0; d < depths; ++d) {
    const bool last = d == kMaxMergeRows - 1 && depths > kMaxMergeRows;
    int made = 0, all = 0;
    for (int e = d; e < (last ? depths : d + 1); ++e) {
      made += palette_.mergesAtDepth[static_cast<size_t>(e)];
      all += palette_.treeMergesAtDepth[static_cast<size_t>(e)];
    }
    const QColor& tone = palette_.colours[static_cast<size_t>(palette_.leafColours + d)];
    const QString depth = last ? QObject::tr("depth %1–%2").arg(d).arg(depths - 1)
                               : (d == 0 ? QObject::tr("root") : QObject::tr("depth %1").arg(d));
    rows.push_back({{tone}, QObject::tr("Merge, %1: %2").arg(depth, count(made, all))});
    if (last) break;
  }
  legend_.setContent(QObject::tr("Partition"), std::move(rows));
}

QColor MeshLayer::triangleColour(int triangle) const {
  if (!source_ || triangle < 0 || triangle >= shownTriangles_ || colouring_ == Colouring::Flat ||
      stale_)
    return {};
  double rgbValue[3];
  lookupTable_->GetColor(scalars_->GetValue(triangle), rgbValue);
  return QColor::fromRgbF(static_cast<float>(rgbValue[0]), static_cast<float>(rgbValue[1]),
                          static_cast<float>(rgbValue[2]));
}

void MeshLayer::setColouring(Colouring colouring) {
  if (colouring == colouring_) return;
  colouring_ = colouring;
  updateLookupTable();
  updateScalars(0);
  updateLook();
  emit changed();
}

void MeshLayer::setMetric(Metric metric, const std::vector<double>* values) {
  if (metric == metric_) return;
  metric_ = metric;
  updateLookupTable();
  if (colouring_ == Colouring::Quality) updateScalars(0, values);
  updateLook();
  emit changed();
}

void MeshLayer::setStale(bool stale) {
  if (stale == stale_) return;
  stale_ = stale;
  invalidateImage();
  updateLook();
  emit changed();
}

void MeshLayer::setEdgesVisible(bool visible) {
  edgesWanted_ = visible;
  updateLook();
  emit changed();
}

void MeshLayer::setVerticesVisible(bool visible) {
  verticesWanted_ = visible;
  updateLook();
  emit changed();
}

void MeshLayer::setColourBarVisible(bool visible) {
  colourBarWanted_ = visible;
  updateLook();
  emit changed();
}

void MeshLayer::setHighlight(const std::vector<int>& triangles) {
  highlight_ = triangles;
  rebuildHighlight();
  updateLook();
  emit changed();
}

void MeshLayer::rebuildHighlight() {
  vtkNew<vtkTypeInt32Array> ids;
  ids->SetNumberOfValues(3 * static_cast<vtkIdType>(highlight_.size()));
  vtkIdType k = 0;
  if (source_)
    for (int t : highlight_) {
      if (t < 0 || t >= shownTriangles_) continue;
      const Triangle& tri = source_->triangle(t);
      for (int c = 0; c < 3; ++c) ids->SetValue(k++, tri[static_cast<size_t>(c)]);
    }
  ids->SetNumberOfValues(k);
  highlightCells_->SetData(3, ids);
  highlightData_->Modified();
}

double MeshLayer::meanEdgeLength() const {
  if (shownTriangles_ == 0 || area_ <= 0) return 0.0;
  // The edge of an equilateral triangle of the mean area.
  return std::sqrt(4.0 * area_ / (std::sqrt(3.0) * shownTriangles_));
}

void MeshLayer::viewChanged(const VtkView& view) {
  devicePixelRatio_ = view.devicePixelRatioF();
  viewWidth_ = view.width();
  viewHeight_ = view.height();
  const bool barFitted = colourBar_.fits();
  const bool legendFitted = legendFitsBeside() || legendFitsAbove();
  colourBar_.layOut(viewWidth_, viewHeight_, devicePixelRatio_);
  legend_.layOut(viewWidth_, viewHeight_, devicePixelRatio_);
  const double edge = meanEdgeLength();
  const double pixels = edge > 0 ? edge / view.worldPerPixel() : 1e9;
  const bool crossed =
      (pixels >= kMinPixelsForEdges) != (pixelsPerEdge_ >= kMinPixelsForEdges) ||
      (pixels >= kMinPixelsForVertices) != (pixelsPerEdge_ >= kMinPixelsForVertices);
  pixelsPerEdge_ = pixels;
  updateEdgeColour();
  // The image covers the view's pixels: any camera or size change draws it again.
  invalidateImage();
  // A view too small for the legends beside the data does not show them.
  if (crossed || barFitted != colourBar_.fits() ||
      legendFitted != (legendFitsBeside() || legendFitsAbove()) || imageWanted() != drawsImage_)
    updateLook();
}

bool MeshLayer::imageWanted() const {
  const double edge = meanEdgeLength();
  if (!view_ || !(edge > 0)) return false;
  return edge / view_->worldPerPixel() * view_->devicePixelRatioF() < kMaxPixelsForImage;
}

void MeshLayer::drawImage() {
  imageStale_ = false;
  if (!view_) return;
  // The view's device pixels, as its camera shows them (VtkView::applyCamera).
  const double dpr = view_->devicePixelRatioF();
  const int width = std::max(1, static_cast<int>(std::lround(view_->width() * dpr)));
  const int height = std::max(1, static_cast<int>(std::lround(view_->height() * dpr)));
  const double size = std::max(1, view_->height()) * view_->worldPerPixel() / height;
  const Vec2 corner = view_->viewCenter() - 0.5 * size * Vec2(width, height);
  // Only those over the mesh.
  auto pixelsOver = [size](double low, double high, double from, int count) {
    const double first = std::clamp(std::floor((low - from) / size), 0.0, double(count));
    const double last = std::clamp(std::ceil((high - from) / size), 0.0, double(count));
    return std::pair{static_cast<int>(first), static_cast<int>(std::max(first, last))};
  };
  const auto [i0, i1] = pixelsOver(bounds_.min.x(), bounds_.max.x(), corner.x(), width);
  const auto [j0, j1] = pixelsOver(bounds_.min.y(), bounds_.max.y(), corner.y(), height);
  PixelGrid grid;
  grid.origin = corner + size * Vec2(i0, j0);
  grid.size = size;
  grid.width = i1 - i0;
  grid.height = j1 - j0;

  // By quality, the worst triangle of a pixel shows: a bad one stays visible at any zoom.
  const bool byColours = !stale_ && colouring_ != Colouring::Flat;
  std::vector<std::uint32_t> ranks;
  if (byColours && colouring_ == Colouring::Quality) {
    ranks.resize(static_cast<size_t>(shownTriangles_));
    const float* values = scalars_->GetPointer(0);
    const bool higher = higherIsBetter(metric_);
    parallelRanges(shownTriangles_, kColourGrain, [&](int begin, int end) {
      for (int t = begin; t < end; ++t)
        ranks[static_cast<size_t>(t)] = worstFirstRank(values[t], higher);
    });
  }
  const auto* xyz = static_cast<const double*>(points_->GetVoidPointer(0));
  const std::vector<int> shown = rasteriseTriangles(
      {xyz, 3 * static_cast<size_t>(shownPoints_)},
      {connectivity_->GetPointer(0), 3 * static_cast<size_t>(shownTriangles_)}, grid, ranks);

  // A mesh out of sight still needs an image: one clear texel.
  const bool empty = grid.count() == 0;
  image_->SetDimensions(empty ? 1 : grid.width, empty ? 1 : grid.height, 1);
  image_->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
  image_->SetSpacing(size, size, 1.0);
  image_->SetOrigin(grid.origin.x(), grid.origin.y(), 0.0);
  const double x0 = grid.origin.x(), x1 = x0 + grid.width * size;
  const double y0 = grid.origin.y(), y1 = y0 + grid.height * size;
  imageCorners_->SetPoint(0, x0, y0, 0.0);
  imageCorners_->SetPoint(1, x1, y0, 0.0);
  imageCorners_->SetPoint(2, x1, y1, 0.0);
  imageCorners_->SetPoint(3, x0, y1, 0.0);
  imageCorners_->Modified();
  auto* rgba = static_cast<unsigned char*>(image_->GetScalarPointer());
  const QColor& flat = stale_ ? colours::kMeshStale : colours::kMeshFlat;
  const unsigned char flatRgba[4] = {static_cast<unsigned char>(flat.red()),
                                     static_cast<unsigned char>(flat.green()),
                                     static_cast<unsigned char>(flat.blue()), 255};
  const unsigned char clear[4] = {0, 0, 0, 0};
  const unsigned char* colours = byColours ? colours_->GetPointer(0) : nullptr;
  if (empty) std::memcpy(rgba, clear, 4);
  parallelRanges(grid.count(), 1 << 16, [&](int begin, int end) {
    for (int p = begin; p < end; ++p) {
      const int t = shown[static_cast<size_t>(p)];
      const unsigned char* c = t < 0       ? clear
                               : byColours ? colours + 4 * static_cast<size_t>(t)
                                           : flatRgba;
      std::memcpy(rgba + 4 * static_cast<size_t>(p), c, 4);
    }
  });
  image_->Modified();
}

void MeshLayer::updateEdgeColour() {
  const double t = std::clamp(
      (pixelsPerEdge_ - kMinPixelsForEdges) / (kFullEdgePixels - kMinPixelsForEdges), 0.0, 1.0);
  const QColor& full = colours::kMeshEdge;
  const double r = kFaintEdge.redF() + t * (full.redF() - kFaintEdge.redF());
  const double g = kFaintEdge.greenF() + t * (full.greenF() - kFaintEdge.greenF());
  const double b = kFaintEdge.blueF() + t * (full.blueF() - kFaintEdge.blueF());
  facesActor_->GetProperty()->SetEdgeColor(r, g, b);
}

void MeshLayer::updateLook() {
  const bool any = shownTriangles_ > 0;
  const float dpr = static_cast<float>(devicePixelRatio_);
  vtkProperty* fp = facesActor_->GetProperty();
  const bool byScalars = !stale_ && colouring_ != Colouring::Flat;
  facesMapper_->SetScalarVisibility(byScalars);
  freshMapper_->SetScalarVisibility(byScalars);
  setColour(fp, stale_ ? colours::kMeshStale : colours::kMeshFlat);
  fp->SetEdgeVisibility(edgesWanted_ && pixelsPerEdge_ >= kMinPixelsForEdges);
  fp->SetLineWidth(dpr);
  verticesActor_->GetProperty()->SetPointSize(4.0f * dpr);
  highlightActor_->GetProperty()->SetLineWidth(1.5f * dpr);
  const bool visible = isVisible() && any;
  const bool image = visible && imageWanted();
  if (image && !drawsImage_) invalidateImage();
  drawsImage_ = image;
  // The image holds every triangle drawn so far: nothing is fresh.
  if (image) {
    freshFrom_ = shownTriangles_;
    freshChanged_.clear();
  }
  facesActor_->SetVisibility(visible && !image);
  imageActor_->SetVisibility(image);
  freshActor_->SetVisibility(visible && (freshFrom_ < shownTriangles_ || !freshChanged_.empty()));
  verticesActor_->SetVisibility(visible && verticesWanted_ &&
                                pixelsPerEdge_ >= kMinPixelsForVertices);
  highlightActor_->SetVisibility(visible && !highlight_.empty());
  colourBar_.setVisible(visible && colourBarWanted_ && byScalars &&
                        colouring_ == Colouring::Quality);
  // An animated run lists its nodes from the start, before any has made a triangle.
  legend_.setVisible(isVisible() && (any || countingOutOfTree_) && colourBarWanted_ && byScalars &&
                     colouring_ == Colouring::Partition &&
                     (legendFitsBeside() || legendFitsAbove()));
}

void MeshLayer::applyVisibility() {
  updateLook();
}

}  // namespace fm::ui
