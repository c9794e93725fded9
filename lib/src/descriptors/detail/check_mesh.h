#pragma once
// Entry checks shared by the descriptor steps.

#include <cosk/core/errors.h>
#include <cosk/core/types.h>

#include <cmath>
#include <string>

namespace cosk::detail {

/// Throws InvalidInput (prefixed with `name`) unless the mesh has faces, finite vertices and
/// face indices in range.
inline void check_descriptor_input(const Mesh& mesh, const std::string& name, const char* step) {
  const std::string where = std::string(step) + ": ";
  if (mesh.F.rows() == 0 || mesh.V.rows() == 0)
    throw InvalidInput(with_context(name, where + "mesh has no faces"));
  if (!mesh.V.allFinite())
    throw InvalidInput(with_context(name, where + "non-finite vertex coordinates"));
  if (mesh.F.minCoeff() < 0 || mesh.F.maxCoeff() >= mesh.V.rows())
    throw InvalidInput(with_context(name, where + "face index out of range [0, " +
                                              std::to_string(mesh.V.rows()) + ")"));
}

}  // namespace cosk::detail
