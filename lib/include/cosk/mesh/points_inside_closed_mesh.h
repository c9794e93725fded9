#pragma once
/// \file
/// Fast, exact inside/outside classification of points against a closed oriented triangle mesh.

#include <cosk/core/types.h>

#include <vector>

namespace cosk {

/// Whether each point lies inside a closed oriented mesh: its winding number, counted along the
/// ray from the point in +x as the signed crossings of the faces in front of it, is positive.
///
/// For a closed mesh this integer is the generalized winding number of `points_inside_mesh`
/// (the same answer, also where the mesh intersects itself), but it costs O(#F + #P * k)
/// instead of O(#F * #P): faces are binned by their (y, z) box in a uniform grid and a point
/// visits only the k faces of its cell (the grid coarsens when large faces would fill more than
/// 16 cells per face on average, so memory stays O(#F)). Ties (the ray through an edge or a vertex) are broken by
/// a symbolic perturbation of the point, the same for every face, so each crossing counts
/// exactly once (predicates are exact on (y, z) snapped to a 2^29 grid). A point on the surface
/// (within 1e-12 of the box along its ray) is not inside. Parallel over points, thread-count
/// independent.
/// Unlike `points_inside_mesh` it does not tolerate holes (use that one on open meshes).
///
/// \param mesh `#V x 3`, `#F x 3`, closed, outward orientation (may self-intersect)
/// \param points `#P x 3` query positions
/// \return `#P` flags, true inside
/// \throws InvalidInput when a face index is out of range or a vertex coordinate is not finite.
std::vector<bool> points_inside_closed_mesh(const Mesh& mesh, const MatX3d& points);

}  // namespace cosk
