#pragma once
/// \file
/// Arc-length resampling of a skeleton graph to a target edge count, keeping its topology.

#include <cosk/core/types.h>

namespace cosk {

/// Parameters of `resample_skeleton`.
struct ResampleParams {
  int target_edges = 100;  ///< wanted total number of edges (the paper uses ~100), count >= 1
};

/// Resamples every branch of a skeleton by arc length so that the whole graph has about
/// `target_edges` edges (the co-skeletons paper samples every input skeleton to ~100 edges so
/// that skeletons of one family have comparable sampling density).
///
/// The graph is split into branches, polylines between nodes of degree != 2 (leaves and branch
/// nodes), and pure cycles of degree-2 nodes. Branch b of length l_b gets
/// max(min_b, round(target * l_b / total)) edges, where min_b is 1 for a plain branch, 2 for a
/// branch parallel to another one between the same two end nodes, and 3 for a branch that returns
/// to its start node or a pure cycle; so leaves, branch nodes and cycles are all preserved. New
/// nodes are placed at equal arc-length steps along the old polyline. Node order: end nodes
/// (leaves and branch nodes, ascending old index), then the interior nodes branch by branch.
/// `vertex_to_node` is remapped: an old interior node goes to the new node of its branch nearest
/// to it in arc length, an end node to itself. `face_to_edge` is cleared (run
/// `feature_transform` again).
///
/// \param skeleton a graph without self-loops or repeated edges (`#N x 3` nodes, `#E x 2` edges)
/// \return the resampled skeleton
/// \throws InvalidInput for target_edges < 1, bad edge indices, self-loops, repeated edges or
///         out-of-range `vertex_to_node` entries.
Skeleton resample_skeleton(const Skeleton& skeleton, const ResampleParams& params = {});

}  // namespace cosk
