#pragma once

#include <QString>

#include "core/operation/step_event.h"
#include "core/partition/partition_tree.h"

namespace fm::ui {

// One divide-and-conquer event in plain words, with its numbers: "Cut 3: x = 0.42 splits node 3
// into 6 and 7", "Leaf 7: 18,240 triangles, 96 edges exposed at its walls", "Merge 2: 1,020
// triangles closing the wall between 4 and 5".
QString explainPartitionEvent(const PartitionEvent& event, const PartitionTree& tree);

// The cut's number among the cuts (1 for the root's), in event order; 0 for a leaf.
int cutNumber(const PartitionTree& tree, int node);

}  // namespace fm::ui
