#pragma once
// Private combinatorics shared by validate_mesh and mesh_info: the undirected edges of a face
// list with their sides, and the fans around each vertex. Never installed.

#include <cosk/core/types.h>

#include <cstdint>
#include <string>
#include <vector>

namespace cosk::mesh_detail {

/// Side s = 3 f + c of face f is the edge opposite corner c, directed F(f,c+1) -> F(f,c+2).
struct Sides {
  std::vector<int> edge_of_side;  ///< `3F` edge id of every side
  std::vector<int> face_count;    ///< `#E` sides on each edge
  std::vector<int> first_side;    ///< `#E` lowest side on each edge
  std::vector<int> second_side;   ///< `#E` second lowest side (-1 if none)
  std::int64_t edges() const { return static_cast<std::int64_t>(face_count.size()); }
};

/// Groups the sides by undirected edge (edge ids in ascending (lo, hi) order).
Sides build_sides(const MatX3i& F);

/// Number of vertices whose incident faces form more than one fan (connected through edges
/// with exactly two faces).
std::int64_t non_manifold_vertex_count(const MatX3i& F, Eigen::Index vertex_count, const Sides& sides);

/// Throws InvalidInput (prefixed by `name`) for a non-finite coordinate or an index out of range.
void check_indices_and_coordinates(const Mesh& mesh, const std::string& name);

/// `#F` flags: the face repeats one of its indices.
std::vector<bool> repeated_index_faces(const MatX3i& F);

/// `#F` flags: the face's vertex set equals that of an earlier face.
std::vector<bool> duplicate_faces(const MatX3i& F);

/// Maps every vertex to the lowest-index vertex with exactly the same position.
std::vector<int> coincident_representatives(const MatX3d& V);

}  // namespace cosk::mesh_detail
