#pragma once

#include <memory>

#include "core/partition/partition_tree.h"
#include "ui/poly_actor.h"
#include "ui/view_layer.h"

namespace fm::ui {

// The cut lines of a divide-and-conquer cut tree over the mesh: each inner node's cut across its
// box, the root's and its children's drawn heavier, so the order of the cuts reads at a glance.
class PartitionLayer : public ViewLayer {
  Q_OBJECT

 public:
  explicit PartitionLayer(QObject* parent = nullptr);

  // The cuts are clipped to `clip` when it is not empty (the mesh's box: the root's box is a
  // little larger than the domain).
  void setTree(std::shared_ptr<const PartitionTree> tree, const BBox& clip = {});
  const PartitionTree* tree() const { return tree_.get(); }
  // Cut lines drawn, counted over both weights.
  int cutCount() const { return cuts_; }

  void attach(VtkView& view) override;
  void detach(VtkView& view) override;
  void viewChanged(const VtkView& view) override;

 protected:
  void applyVisibility() override;

 private:
  std::shared_ptr<const PartitionTree> tree_;
  PolyActor major_;  // depth 0 and 1
  PolyActor minor_;
  int cuts_ = 0;
};

}  // namespace fm::ui
