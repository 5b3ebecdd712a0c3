#pragma once

#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <memory>
#include <vector>

#include "core/mesh/tri_mesh.h"
#include "core/partition/partition_tree.h"
#include "core/quality/triangle_quality.h"
#include "ui/style/partition_colours.h"
#include "ui/view/colour_bar.h"
#include "ui/view/colour_legend.h"
#include "ui/view/view_layer.h"

class vtkActor;
class vtkCellArray;
class vtkFloatArray;
class vtkImageData;
class vtkLookupTable;
class vtkPoints;
class vtkPolyData;
class vtkPolyDataMapper;
class vtkRenderer;
class vtkTexture;
class vtkTypeInt32Array;
class vtkUnsignedCharArray;

namespace fm::ui {

// The triangles of a mesh, filled (by quality, by partition, or flat) with their edges, optionally
// its vertices, a colour bar (quality) or legend (partition), and a highlighted subset (a
// histogram bin, a picked triangle).
// The fill colours are computed once per triangle (on all cores) and given to VTK as they are.
// A mesh whose triangles are smaller than a pixel or two on screen is drawn as an image instead
// (one texel per pixel of the view, rasterised on the CPU when the view or the mesh's colours
// change): a million triangles cost llvmpipe a long frame for pixels it colours anyway, and the
// image keeps every triangle visible, the worst one of a pixel winning when coloured by quality.
// The VTK arrays are filled straight from the TriMesh; appendFrom() adds only what a growing mesh
// gained, and updateFrom() rewrites only what an improvement changed, so a stepping operation can
// redraw every step without a rebuild. What changed since it was last drawn is also drawn by a
// small actor of its own (PropRole::Fresh), so a view drawing its quick frames from a cached
// image draws only that: the new triangles, and the changed ones over the region they covered
// before (a moved vertex, a flip and a collapse keep the outline of the triangles they change).
class MeshLayer : public ViewLayer {
  Q_OBJECT

 public:
  // Partition: by the divide-and-conquer node that made each triangle (its tag; see
  // PartitionPalette), or by tag when the mesh has no cut tree.
  enum class Colouring { Quality, Flat, Partition };

  explicit MeshLayer(QObject* parent = nullptr);
  ~MeshLayer() override;

  void setMesh(std::shared_ptr<const TriMesh> mesh);
  // Draws a mesh the caller keeps alive (an operation's mesh while it steps). When it is the mesh
  // drawn before and it only gained points and triangles at the end, only those are added;
  // otherwise everything is rebuilt.
  void appendFrom(const TriMesh& mesh);
  // Draws a mesh the caller keeps alive, all of it again (after an operation jumped).
  void rebuildFrom(const TriMesh& mesh);
  // Redraws what changed in the mesh drawn since it was drawn: the points listed moved and the
  // triangles listed have new corners or a new shape (a moved point's triangles must be among
  // them). A mesh that lost points or triangles at the end, its ids kept dense, is cut to its
  // counts. It may be held by another object now (an operation handing its mesh on), which the
  // caller keeps alive as with appendFrom; a mesh that grew is rebuilt.
  void updateFrom(const TriMesh& mesh, const std::vector<int>& points,
                  const std::vector<int>& triangles);
  const TriMesh* mesh() const { return source_; }
  // What is drawn (points and triangles), for tests that compare it with a mesh.
  vtkPolyData* drawnFaces() const { return faces_; }
  // Whether the triangles are drawn as an image (they are smaller than kMaxPixelsForImage device
  // pixels on screen), and that image as the last frame drew it: RGBA, one texel per device pixel
  // over the mesh's part of the view (its origin the lower left corner of its first pixel, its
  // spacing a pixel's side), clear where no triangle falls.
  static constexpr double kMaxPixelsForImage = 2.0;
  bool drawsImage() const { return drawsImage_; }
  vtkImageData* drawnImage() const { return image_; }

  // The cut tree the mesh was made with (null: none); set it before the mesh it belongs to.
  void setPartition(std::shared_ptr<const PartitionTree> partition);
  const PartitionPalette& partitionPalette() const { return palette_; }
  // The legend counts the nodes made so far out of the tree's ("Leaves: 5/16"): for a run
  // being animated.
  void setCountingOutOfTree(bool on);
  const ColourLegend& legend() const { return legend_; }
  const ColourBar& colourBar() const { return colourBar_; }
  // The fill colour of a triangle as drawn now (the lookup table's), invalid without one.
  QColor triangleColour(int triangle) const;

  void setColouring(Colouring colouring);
  Colouring colouring() const { return colouring_; }
  // `values`, when the caller has them, are the metric's values of the mesh drawn, one per
  // triangle (the Quality dock's): the layer does not compute them again.
  void setMetric(Metric metric, const std::vector<double>* values = nullptr);
  Metric metric() const { return metric_; }
  // A stale mesh (made from another domain than the one shown) is drawn in grey.
  void setStale(bool stale);

  void setEdgesVisible(bool visible);
  bool edgesVisible() const { return edgesWanted_; }
  void setVerticesVisible(bool visible);
  bool verticesVisible() const { return verticesWanted_; }
  void setColourBarVisible(bool visible);
  bool colourBarVisible() const { return colourBarWanted_; }

  void setHighlight(const std::vector<int>& triangles);
  const std::vector<int>& highlight() const { return highlight_; }

  void attach(VtkView& view) override;
  void detach(VtkView& view) override;
  void viewChanged(const VtkView& view) override;
  BBox bounds() const override;
  QMargins fitMargins() const override;

 protected:
  void applyVisibility() override;

 private:
  void rebuild();
  void updateFresh();
  // The fresh triangles are in the picture drawn now.
  void freshDrawn();
  void appendRange(const TriMesh& mesh, int firstPoint, int firstTriangle);
  // Cuts the arrays to a mesh that lost points or triangles at the end.
  void cutToCounts(const TriMesh& mesh);
  // `known`: the whole mesh's values by the metric, when the caller has them.
  void updateScalars(int firstTriangle, const std::vector<double>* known = nullptr);
  // The fill colours of the triangles from firstTriangle on, or of those listed, from their
  // values.
  void updateColours(int firstTriangle);
  void updateColours(const std::vector<int>& triangles);
  void updateLookupTable();
  void updatePalette();
  void updateLegend();
  // Whether the legend leaves the data most of the view, beside it or above it.
  bool legendFitsBeside() const;
  bool legendFitsAbove() const;
  void updateLook();
  void updateEdgeColour();
  void rebuildHighlight();
  double meanEdgeLength() const;
  // The triangles are small enough on screen to be drawn as an image.
  bool imageWanted() const;
  // The image is redrawn before the next frame.
  void invalidateImage() { imageStale_ = true; }
  void drawImage();

  VtkView* view_ = nullptr;              // the view attached to
  std::shared_ptr<const TriMesh> mesh_;  // keeps a mesh given by setMesh alive
  const TriMesh* source_ = nullptr;      // the mesh drawn
  int shownPoints_ = 0;
  int shownTriangles_ = 0;
  BBox bounds_;
  double area_ = 0.0;

  vtkNew<vtkPoints> points_;
  vtkNew<vtkTypeInt32Array> connectivity_;
  vtkNew<vtkCellArray> cells_;
  vtkNew<vtkFloatArray> scalars_;
  vtkNew<vtkUnsignedCharArray> colours_;  // RGBA per triangle, from scalars_
  vtkNew<vtkPolyData> faces_;
  vtkNew<vtkPolyDataMapper> facesMapper_;
  vtkNew<vtkActor> facesActor_;

  // The triangles from freshFrom_ on and those in freshChanged_: what the fresh actor or the
  // faces actor have not drawn yet.
  int freshFrom_ = 0;
  std::vector<int> freshChanged_;
  vtkNew<vtkPoints> freshPoints_;
  vtkNew<vtkCellArray> freshCells_;
  vtkNew<vtkUnsignedCharArray> freshColours_;
  vtkNew<vtkPolyData> fresh_;
  vtkNew<vtkPolyDataMapper> freshMapper_;
  vtkNew<vtkActor> freshActor_;
  unsigned long drawObserver_ = 0;
  unsigned long freshDrawObserver_ = 0;

  vtkNew<vtkTypeInt32Array> vertexIds_;
  vtkNew<vtkCellArray> vertexCells_;
  vtkNew<vtkPolyData> vertices_;
  vtkNew<vtkPolyDataMapper> verticesMapper_;
  vtkNew<vtkActor> verticesActor_;

  vtkNew<vtkCellArray> highlightCells_;
  vtkNew<vtkPolyData> highlightData_;
  vtkNew<vtkPolyDataMapper> highlightMapper_;
  vtkNew<vtkActor> highlightActor_;
  std::vector<int> highlight_;

  // A quad at the faces' depth over the image's pixels, textured with it; opaque (what is clear
  // in the image is not drawn), so that it is drawn and covered as the faces would be.
  vtkNew<vtkImageData> image_;
  vtkNew<vtkTexture> imageTexture_;
  vtkNew<vtkPoints> imageCorners_;
  vtkNew<vtkPolyData> imageQuad_;
  vtkNew<vtkPolyDataMapper> imageMapper_;
  vtkNew<vtkActor> imageActor_;
  vtkSmartPointer<vtkRenderer> renderer_;  // of the view attached to, kept for its observer
  unsigned long renderObserver_ = 0;
  bool drawsImage_ = false;
  bool imageStale_ = true;

  vtkNew<vtkLookupTable> lookupTable_;
  ColourBar colourBar_;
  std::shared_ptr<const PartitionTree> partition_;
  PartitionPalette palette_;
  ColourLegend legend_;

  Colouring colouring_ = Colouring::Quality;
  Metric metric_ = Metric::RadiusRatio;
  bool stale_ = false;
  bool countingOutOfTree_ = false;
  bool edgesWanted_ = true;
  bool verticesWanted_ = false;
  bool colourBarWanted_ = true;
  double pixelsPerEdge_ = 1e9;
  double devicePixelRatio_ = 1.0;
  double viewWidth_ = 0.0;  // logical pixels
  double viewHeight_ = 0.0;
};

}  // namespace fm::ui
