#include "ui/style/partition_colours.h"

#include <algorithm>

#include "ui/style/colours.h"

namespace fm::ui {

namespace {

// Merge zones from the root (darker) to the deepest merges (lighter): neutral, so they stay
// apart from the pastel leaves, and still light enough for the mesh edges on top.
const QColor kRootMerge{0x8e, 0x98, 0xa3};
const QColor kDeepMerge{0xd3, 0xd8, 0xdd};

QColor mix(const QColor& a, const QColor& b, double t) {
  return QColor::fromRgbF(static_cast<float>(a.redF() + t * (b.redF() - a.redF())),
                          static_cast<float>(a.greenF() + t * (b.greenF() - a.greenF())),
                          static_cast<float>(a.blueF() + t * (b.blueF() - a.blueF())));
}

}  // namespace

bool leafBoxesTouch(const BBox& a, const BBox& b, double tolerance) {
  const double overlapX = std::min(a.max.x(), b.max.x()) - std::max(a.min.x(), b.min.x());
  const double overlapY = std::min(a.max.y(), b.max.y()) - std::max(a.min.y(), b.min.y());
  return overlapX >= -tolerance && overlapY >= -tolerance;
}

PartitionPalette partitionPalette(const TriMesh& mesh, const PartitionTree* tree) {
  PartitionPalette palette;
  palette.colours.assign(colours::kCategories.begin(), colours::kCategories.end());
  palette.leafColours = static_cast<int>(palette.colours.size());

  if (!tree || tree->size() == 0) {
    std::vector<int> tags = mesh.tags.size() == mesh.triangles.size()
                                ? mesh.tags
                                : std::vector<int>(mesh.triangles.size(), 0);
    std::sort(tags.begin(), tags.end());
    palette.leaves = static_cast<int>(std::unique(tags.begin(), tags.end()) - tags.begin());
    return palette;
  }

  palette.fromTree = true;
  const int n = tree->size();
  int innerDepth = 0;
  for (const PartitionNode& node : tree->nodes)
    if (!node.leaf()) innerDepth = std::max(innerDepth, node.depth);
  for (int d = 0; d <= innerDepth; ++d)
    palette.colours.push_back(
        mix(kRootMerge, kDeepMerge, innerDepth > 0 ? static_cast<double>(d) / innerDepth : 0.0));

  palette.ofTag.assign(static_cast<size_t>(n) + 1, -1);
  for (const PartitionNode& node : tree->nodes)
    if (!node.leaf())
      palette.ofTag[static_cast<size_t>(node.id)] = palette.leafColours + node.depth;

  // Greedy over the leaves from the low to the high side of every cut, each taking the least used
  // colour its coloured neighbours do not have: neighbours differ and the palette is spread out.
  const std::vector<int> leaves = tree->leavesInOrder();
  const double tolerance = 1e-9 * std::max(1.0, tree->root().box.diagonal());
  std::vector<int> uses(static_cast<size_t>(palette.leafColours), 0);
  for (size_t i = 0; i < leaves.size(); ++i) {
    const PartitionNode& leaf = tree->node(leaves[i]);
    std::vector<bool> taken(static_cast<size_t>(palette.leafColours), false);
    for (size_t j = 0; j < i; ++j) {
      const PartitionNode& other = tree->node(leaves[j]);
      if (leafBoxesTouch(leaf.box, other.box, tolerance))
        taken[static_cast<size_t>(palette.ofTag[static_cast<size_t>(other.id)])] = true;
    }
    int best = -1;
    for (int c = 0; c < palette.leafColours; ++c)
      if (!taken[static_cast<size_t>(c)] &&
          (best < 0 || uses[static_cast<size_t>(c)] < uses[static_cast<size_t>(best)]))
        best = c;
    // More touching leaves than colours cannot happen for boxes cut in two; stay defined anyway.
    if (best < 0) best = static_cast<int>(i) % palette.leafColours;
    ++uses[static_cast<size_t>(best)];
    palette.ofTag[static_cast<size_t>(leaf.id)] = best;
  }

  palette.mergesAtDepth.assign(static_cast<size_t>(innerDepth) + 1, 0);
  palette.treeMergesAtDepth.assign(static_cast<size_t>(innerDepth) + 1, 0);
  for (const PartitionNode& node : tree->nodes) {
    if (node.leaf())
      ++palette.treeLeaves;
    else
      ++palette.treeMergesAtDepth[static_cast<size_t>(node.depth)];
  }
  palette.made.assign(static_cast<size_t>(n) + 1, 0);
  addMade(palette, mesh, tree, 0);
  return palette;
}

void addMade(PartitionPalette& palette, const TriMesh& mesh, const PartitionTree* tree,
             int firstTriangle) {
  if (!palette.fromTree || !tree || mesh.tags.size() != mesh.triangles.size()) return;
  const int n = tree->size();
  for (int t = std::max(0, firstTriangle); t < mesh.numTriangles(); ++t) {
    const int tag = mesh.tags[static_cast<size_t>(t)];
    if (tag < 1 || tag > n || palette.made[static_cast<size_t>(tag)]) continue;
    palette.made[static_cast<size_t>(tag)] = 1;
    const PartitionNode& node = tree->node(tag);
    if (node.leaf())
      ++palette.leaves;
    else
      ++palette.mergesAtDepth[static_cast<size_t>(node.depth)];
  }
}

}  // namespace fm::ui
