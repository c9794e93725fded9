#pragma once
/// \file
/// `validate_mesh` that also says where every output face and vertex came from, so results
/// computed on the clean mesh (face labels) can be written back in the input's face order.

#include <cosk/core/types.h>
#include <cosk/mesh/validate_mesh.h>

#include <string>

namespace cosk {

/// A validated mesh and its correspondence to the input.
struct ValidatedMesh {
  Mesh mesh;                     ///< the clean mesh, exactly what `validate_mesh` returns
  Eigen::VectorXi face_source;   ///< `#F_out` input face of each output face; -1 for faces
                                 ///< added by hole filling
  Eigen::VectorXi vertex_source; ///< `#V_out` input vertex of each output vertex (after merging
                                 ///< coincident vertices: the lowest-index one); -1 for added
                                 ///< hole-centre vertices
};

/// Same checks and repairs as `validate_mesh` (see there), also returning the face and vertex
/// correspondence. Output faces keep the relative order of their input faces; an input face
/// that was dropped (repeated index, duplicate, other component) has no output face: give it the
/// value of a neighbour, or of the kept face with the same vertices.
/// \param mesh    `#V x 3` positions, `#F x 3` indices
/// \param name    file or shape name that prefixes every error message
/// \param params  repairs allowed
/// \throws InvalidInput as `validate_mesh`.
ValidatedMesh validate_mesh_mapped(const Mesh& mesh, const std::string& name,
                                   const ValidateParams& params = {});

}  // namespace cosk
