#pragma once
/// \file
/// The feature transform: every mesh face mapped to the one skeleton edge that explains it.

#include <cosk/core/types.h>

namespace cosk {

/// Fills `face_to_edge` (the feature transform FT of the co-skeletons paper, "Skeleton
/// description"): face f goes to the skeleton edge nearest to its centroid (point-segment
/// distance) among the edges incident to the nodes `vertex_to_node` gives its three vertices;
/// ties go to the lower edge index. So every face is mapped, and always to an edge touching the
/// node of one of its own vertices.
///
/// \param mesh `#V x 3` positions and `#F x 3` faces (the mesh the skeleton was computed from)
/// \param skeleton nodes `#N x 3`, edges `#E x 2` (E >= 1), `vertex_to_node` `#V`
/// \return `skeleton` with `face_to_edge` `#F` set, every entry in [0, #E)
/// \throws InvalidInput when the skeleton has no edge, `vertex_to_node` does not have #V entries
///         in [0, #N), a face index is out of range, an edge is invalid, or a face's three nodes
///         have no incident edge.
Skeleton feature_transform(const Mesh& mesh, const Skeleton& skeleton);

}  // namespace cosk
