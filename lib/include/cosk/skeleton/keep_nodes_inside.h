#pragma once
/// \file
/// Skeleton nodes that lie outside the shape are moved back inside (positions only).

#include <cosk/core/types.h>

namespace cosk {

/// Moves every node of `skeleton` that lies outside the closed mesh `mesh` to the first inside
/// point among: 4 evenly spaced points from the node toward the mean of the mesh vertices that
/// `vertex_to_node` maps to it (the centre of its part of the surface), then 4 toward each
/// neighbouring node in edge order. A node none of whose candidates is inside stays put.
///
/// Why: `resample_skeleton` places nodes along the old polyline, and on coarse meshes a chord
/// between two inside nodes can cut through a thin limb's surface (FourLeg 398, 2956 faces: 94 %
/// of the MCF nodes inside before resampling, 81 % after). Edges, `vertex_to_node` and
/// `face_to_edge` are unchanged; call it before `feature_transform`.
///
/// \param mesh the closed mesh the skeleton was extracted from (`#V x 3`, `#F x 3`)
/// \param skeleton nodes `#N x 3`, edges `#E x 2`, `vertex_to_node` `#V` (or empty: centroids
///        are then skipped)
/// \throws InvalidInput for bad face or edge indices, non-finite coordinates, or a
///         `vertex_to_node` of the wrong size or out of range
Skeleton keep_nodes_inside(const Mesh& mesh, Skeleton skeleton);

}  // namespace cosk
