#pragma once
/// \file
/// Descriptive counts and measures of a triangle mesh, valid or not (what `cosk info` prints).

#include <cosk/core/types.h>

#include <Eigen/Geometry>

#include <cstdint>

namespace cosk {

/// Counts and measures of a raw triangle mesh.
struct MeshInfo {
  std::int64_t vertices = 0;               ///< rows of V
  std::int64_t faces = 0;                  ///< rows of F
  std::int64_t edges = 0;                  ///< distinct undirected edges
  std::int64_t unused_vertices = 0;        ///< vertices no face references
  int components = 0;                      ///< connected components (faces sharing vertices)
  int euler_characteristic = 0;            ///< V - E + F over the referenced vertices
  int genus = -1;                          ///< sum of per-component genera (2 - chi) / 2 when the
                                           ///< mesh is closed and manifold, else -1
  bool closed = false;                     ///< no boundary and no non-manifold edges
  std::int64_t boundary_edges = 0;         ///< edges with one face
  std::int64_t non_manifold_edges = 0;     ///< edges with more than two faces
  std::int64_t non_manifold_vertices = 0;  ///< vertices whose faces form more than one fan
  std::int64_t degenerate_faces = 0;       ///< faces with a repeated index or zero area
  std::int64_t duplicate_faces = 0;        ///< faces repeating an earlier face's vertex set
  Eigen::AlignedBox3d bbox;                ///< bounding box of all vertices (empty if none)
  double area = 0.0;                       ///< total surface area (mesh units^2)
  double volume = 0.0;                     ///< signed enclosed volume (mesh units^3; meaningful
                                           ///< for closed oriented meshes)
};

/// Counts and measures of `mesh`, computed without repairing anything; O(F log F).
/// \param mesh  `#V x 3` positions, `#F x 3` indices
/// \throws InvalidInput when an index is out of range or a coordinate is not finite.
MeshInfo mesh_info(const Mesh& mesh);

}  // namespace cosk
