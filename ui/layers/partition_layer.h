#pragma once

#include <memory>
#include <vector>

#include "core/partition/partition_tree.h"
#include "ui/view/poly_actor.h"
#include "ui/view/view_layer.h"

namespace fm::ui {

// The cut lines of a divide-and-conquer cut tree over the mesh: each inner node's cut across its
// box, the root's and its children's drawn heavier, so the order of the cuts reads at a glance.
// While a run is animated it shows its progress instead: only the cuts made so far, the newest
// one highlighted, the box of the node at work outlined and the front it starts from or hands up.
class PartitionLayer : public ViewLayer {
  Q_OBJECT

 public:
  struct Progress {
    int cuts = -1;            // cuts made so far, in event order (breadth first); -1: all
    int currentCut = -1;      // the node whose cut is highlighted, -1 for none
    BBox focus;               // the box of the node at work; empty: none
    std::vector<Vec2> front;  // edges as point pairs: the front it starts from or exposed
  };

  explicit PartitionLayer(QObject* parent = nullptr);

  // The cuts are clipped to `clip` when it is not empty (the mesh's box: the root's box is a
  // little larger than the domain). Shows every cut.
  void setTree(std::shared_ptr<const PartitionTree> tree, const BBox& clip = {});
  const PartitionTree* tree() const { return tree_.get(); }
  void setProgress(Progress progress);
  const Progress& progress() const { return progress_; }
  // Cut lines drawn, counted over all weights (the highlighted one included).
  int cutCount() const { return cuts_; }
  // The node whose cut is drawn highlighted, -1 for none.
  int highlightedCut() const { return highlighted_; }

  void attach(VtkView& view) override;
  void detach(VtkView& view) override;
  void viewChanged(const VtkView& view) override;

 protected:
  void applyVisibility() override;

 private:
  void rebuild();

  std::shared_ptr<const PartitionTree> tree_;
  BBox clip_;
  Progress progress_;
  PolyActor major_;  // depth 0 and 1
  PolyActor minor_;
  PolyActor current_;  // the newest cut
  PolyActor focus_;    // the box of the node at work
  PolyActor front_;
  int cuts_ = 0;
  int highlighted_ = -1;
};

}  // namespace fm::ui
