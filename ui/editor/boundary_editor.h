#pragma once

#include <QObject>
#include <optional>
#include <vector>

#include "core/domain/simplify.h"
#include "ui/document/domain_selection.h"
#include "ui/editor/domain_edits.h"
#include "ui/editor/domain_pick.h"
#include "ui/view/view_tool.h"

namespace fm::ui {

class Document;
class ToolOverlayLayer;
class VtkView;

// The boundary editing tools on a VtkView. Every change goes on the document's undo stack:
// drawing a loop or a constraint chain, inserting a vertex, moving (one undo step per drag),
// deleting, setting target sizes and markers, resampling.
class BoundaryEditor : public QObject, public ViewTool {
  Q_OBJECT

 public:
  // SelectTriangles picks mesh triangles, not the domain: its box and clicks go out as
  // trianglesBoxSelected / triangleClicked for the Quality dock to select.
  enum class Tool { Select, DrawOuter, DrawHole, DrawConstraint, InsertVertex, SelectTriangles };

  // Markers given to newly drawn chains, so boundary parts can be told apart in a solver.
  static constexpr int kOuterMarker = 1;
  static constexpr int kHoleMarker = 2;
  static constexpr int kConstraintMarker = 3;
  // How close (in logical pixels) the cursor must be to pick a vertex or segment.
  static constexpr double kPickPixels = 8.0;

  BoundaryEditor(Document& document, VtkView& view, ToolOverlayLayer& overlay,
                 QObject* parent = nullptr);

  void setTool(Tool tool);
  Tool tool() const { return tool_; }
  static QString toolHint(Tool tool);

  void setSnapToGrid(bool snap);
  bool snapToGrid() const { return snapToGrid_; }
  void setGridSpacing(double spacing);
  double gridSpacing() const { return gridSpacing_; }

  const DomainSelection& selection() const { return selection_; }
  void setSelection(const DomainSelection& selection);
  void selectAll();
  void clearSelection();

  // Edits of the selection; each is one undo step and does nothing on an empty selection.
  void deleteSelection();
  void deleteSelectedChains();
  void setTargetSizeOfSelection(double size);  // 0 clears
  void setMarkerOfSelection(int marker);
  // Resamples the chains the selection touches; returns an error message, or "" when done.
  QString resampleSelection(double spacing, double cornerAngleDegrees);
  // Simplifies (fm::simplifyDomain: Douglas-Peucker, topology kept, corners sharper than
  // keepAngle kept) the chains the selection touches, or every chain; one undo step. Returns an
  // error message (bad tolerance, nothing selected, an invalid domain, nothing removed), or ""
  // with the counts in *result.
  QString simplifyChains(double tolerance, double keepAngleDegrees, bool selectedOnly,
                         SimplifyResult* result = nullptr);
  // The vertices the selection covers (selected vertices and the ends of selected segments).
  std::vector<int> selectedVertexIds() const;

  bool isDrawing() const { return !chain_.empty(); }
  void finishChain();
  void cancelChain();

  // ViewTool
  void mousePress(const ViewMouseEvent& e) override;
  void mouseMove(const ViewMouseEvent& e) override;
  void mouseRelease(const ViewMouseEvent& e) override;
  void mouseDoubleClick(const ViewMouseEvent& e) override;
  bool keyPress(QKeyEvent* event) override;
  void leave() override;
  QCursor cursor() const override;

 signals:
  void selectionChanged();
  void toolChanged(fm::ui::BoundaryEditor::Tool tool);
  // The Select Triangles tool: a box dragged, a click (additive: Shift or Ctrl held).
  void trianglesBoxSelected(const fm::BBox& box, bool additive);
  void triangleClicked(const fm::Vec2& point, bool additive);
  // A line for the status bar about what the tool does now.
  void hint(const QString& text);

 private:
  double tolerance() const;
  DomainPick pick(const Vec2& world) const;
  DrawnPoint snapped(const Vec2& world, bool toVertices) const;
  Vec2 snappedToGrid(const Vec2& world) const;
  bool nearFirstChainPoint(const Vec2& world) const;
  void updateChainOverlay(const std::optional<Vec2>& cursor);
  void updateHover(const Vec2& world);
  void onDomainChanged();
  void selectionEdited();
  void beginDrag(const ViewMouseEvent& e, const Vec2& anchor);
  void dragTo(const ViewMouseEvent& e);

  Document& document_;
  VtkView& view_;
  ToolOverlayLayer& overlay_;
  Tool tool_ = Tool::Select;
  bool snapToGrid_ = false;
  double gridSpacing_ = 0.1;
  DomainSelection selection_;

  std::vector<DrawnPoint> chain_;

  // Select tool state.
  enum class Gesture { None, PendingDrag, Dragging, BoxSelect };
  Gesture gesture_ = Gesture::None;
  QPointF pressPos_;
  Vec2 pressWorld_{0, 0};
  Vec2 anchorStart_{0, 0};
  std::vector<int> dragVertices_;
  std::vector<int> dragHoles_;
  std::vector<Vec2> dragStart_;
  int dragId_ = 0;
  bool dragMoved_ = false;
  bool additive_ = false;
};

}  // namespace fm::ui
