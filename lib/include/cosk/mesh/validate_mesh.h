#pragma once
/// \file
/// Turning an arbitrary triangle mesh into the clean closed surface every later step assumes.

#include <cosk/core/types.h>

#include <cstdint>
#include <string>

namespace cosk {

/// What `validate_mesh` may repair instead of rejecting.
struct ValidateParams {
  std::int64_t max_faces = 10'000'000;    ///< faces (count) accepted on input; more throws
  bool merge_coincident_vertices = true;  ///< weld vertices whose positions are exactly equal
  bool keep_largest_component = false;    ///< keep the component with most faces (ties: the one
                                          ///< with the lowest face) instead of rejecting several
  int max_hole_edges = 0;                 ///< fill boundary loops of at most this many edges
                                          ///< (count); 0 rejects every open mesh
};

/// Returns a clean copy of `mesh`: closed, 2-manifold (edges with exactly two faces, one fan of
/// faces around every vertex), one connected component, consistently oriented with outward
/// normals (positive volume), no unused vertices. The input is never modified.
///
/// Repaired, in this order (each silently; `mesh_info` reports the counts on the raw mesh):
///  1. exactly coincident vertices are merged (`merge_coincident_vertices`);
///  2. faces with a repeated vertex index are dropped (they cover no area and only make the
///     edge incidences wrong);
///  3. duplicate faces (the same three vertices, in either orientation) are dropped, the first
///     in file order is kept;
///  4. with `keep_largest_component`, every other connected component is dropped;
///  5. inconsistent face orientations are made consistent (breadth-first from the lowest face);
///  6. with `max_hole_edges > 0`, boundary loops of at most that many edges are closed: a
///     triangle for a 3-edge loop, else a fan around a new vertex at the loop's centroid;
///  7. when the enclosed volume is negative all faces are flipped;
///  8. unused vertices are dropped; the kept vertices keep their relative order.
/// Faces of zero area whose three indices differ are kept (dropping them would open the
/// surface); later steps must tolerate them. Face order is kept apart from the dropped faces
/// (filled holes' faces are appended).
///
/// \param mesh    `#V x 3` positions, `#F x 3` indices
/// \param name    file or shape name that prefixes every error message
/// \param params  repairs allowed
/// \return the cleaned mesh
/// \throws InvalidInput naming `name` and the defect, with counts, for: no vertices or faces,
///   more than `max_faces` faces, NaN/inf coordinates, indices out of range, all faces
///   degenerate (repeated indices or zero area), several components ("2 components"),
///   non-manifold edges ("non-manifold: 3 edges shared by more than 2 faces"), non-manifold
///   vertices, a non-orientable surface, open boundaries ("open mesh, 12 boundary edges in 2
///   holes"), a surface enclosing no volume.
Mesh validate_mesh(const Mesh& mesh, const std::string& name, const ValidateParams& params = {});

}  // namespace cosk
