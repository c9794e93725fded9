#pragma once
/// \file
/// Inside/outside classification of points against a closed triangle mesh.

#include <cosk/core/types.h>

#include <vector>

namespace cosk {

/// Whether each point lies inside the mesh, by the generalized winding number (Jacobson et al.
/// 2013, "Robust inside-outside segmentation using generalized winding numbers"): the sum of the
/// signed solid angles of all faces seen from the point, divided by 4 pi, is > 1/2 inside.
/// Exact for closed oriented meshes, graceful on small holes. O(#P * #F), parallel over points
/// (each point is decided alone: thread-count independent).
///
/// \param mesh `#V x 3`, `#F x 3`, outward orientation
/// \param points `#P x 3` query positions
/// \return `#P` flags, true inside
/// \throws InvalidInput when a face index is out of range.
std::vector<bool> points_inside_mesh(const Mesh& mesh, const MatX3d& points);

}  // namespace cosk
