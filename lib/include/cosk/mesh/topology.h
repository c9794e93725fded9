#pragma once
/// \file
/// Combinatorial structure of a triangle mesh: unique edges, edge-face incidence, face
/// adjacency, connected components, Euler characteristic.

#include <cosk/core/types.h>

#include <vector>

namespace cosk {

/// Unique undirected edges of a triangle mesh and their incident faces.
struct EdgeTopology {
  MatX2i edges;                           ///< `#Ed x 2` vertex pairs, `edges(e,0) < edges(e,1)`,
                                          ///< sorted lexicographically
  std::vector<std::vector<int>> faces;    ///< `#Ed` incident faces of each edge, ascending
  MatX3i face_edges;                      ///< `#F x 3` edge of the side opposite corner c:
                                          ///< side (F(f,c+1), F(f,c+2))
};

/// Builds the unique edges and their face incidence. Deterministic (sorted).
EdgeTopology edge_topology(const Mesh& mesh);

/// `#F` lists of faces sharing an edge with each face (manifold meshes: exactly 3), ascending.
std::vector<std::vector<int>> face_adjacency(const Mesh& mesh);

/// `#V` lists of vertices sharing an edge with each vertex, ascending.
std::vector<std::vector<int>> vertex_adjacency(const Mesh& mesh);

/// Connected components over shared vertices: `#F` component id per face, ids numbered in order
/// of their lowest face. Returns the count through the vector's max + 1.
Eigen::VectorXi face_components(const Mesh& mesh);

/// Number of connected components (over faces sharing vertices); 0 for no faces.
int component_count(const Mesh& mesh);

/// V - E + F over the vertices referenced by faces.
int euler_characteristic(const Mesh& mesh);

}  // namespace cosk
