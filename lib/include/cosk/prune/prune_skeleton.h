#pragma once
/// \file
/// Skeleton pruning: removes over-sampled joint nodes inside parts, keeping the topology.

#include <cosk/core/types.h>

namespace cosk {

/// Parameters of `prune_skeleton`.
struct SkeletonPruneParams {
  double fraction = 0.75;  ///< fraction of the prunable joint nodes to remove (rounded to nearest)
};

/// Skeleton pruning (Sec. 4.2, Eq. 7 of Xu et al., "Co-skeletons"). A joint node (degree 2)
/// is prunable when its two edges i, j carry the same label; its score is
/// V = (l_i + l_j) b_hat_ij, l = length / the input's longest edge, b_hat = (1 + cos beta) / 2,
/// beta the angle at the node (straight = pi, so straight, short runs go first). Nodes are
/// removed one at a time in ascending V (ties: lowest node index) until
/// round(fraction * #prunable joint nodes of the input) are gone or none is left: the two edges
/// merge into one straight edge between the outer nodes (same label, the union of their faces)
/// and the scores of the two neighbours are refreshed. A removal that would create a duplicate
/// edge (a cycle of three nodes) is refused, so cycles keep at least three nodes. Leaf and
/// branch nodes and all node positions are kept, so leaves, branches and cycles are the input's.
/// Surviving nodes keep their order and are renumbered compactly; each surviving edge is
/// numbered by the smallest input edge it contains. A removed node's vertices go to the nearer
/// (Euclidean, ties: lower index) of its two neighbours at removal time.
/// \param skeleton with `face_to_edge` (may be empty: stays empty) and `vertex_to_node` (idem)
/// \param edge_labels `#E` labels (after `prune_semantic`; -1 is treated as a label like others)
/// \return the pruned skeleton, its remapped vertex_to_node / face_to_edge, and its edge labels
/// \throws InvalidInput on a label count different from #E, bad edge indices, a duplicate edge,
///         out-of-range face_to_edge / vertex_to_node entries, or fraction outside [0, 1].
CoSkeleton prune_skeleton(const Skeleton& skeleton, const Eigen::VectorXi& edge_labels,
                          const SkeletonPruneParams& params = {});

}  // namespace cosk
