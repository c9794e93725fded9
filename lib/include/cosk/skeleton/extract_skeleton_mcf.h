#pragma once
/// \file
/// Curve skeleton by mean curvature flow (Tagliasacchi, Alhashim, Olson, Zhang 2012, "Mean
/// curvature skeletons", Computer Graphics Forum 31(5)).

#include <cosk/core/types.h>

#include <string>

namespace cosk {

/// Parameters of `extract_skeleton_mcf`. Defaults are CGAL's documented defaults. Lengths are
/// fractions of the input's bounding-box diagonal (the flow runs on a copy scaled to unit
/// diagonal, so the result is scale-invariant).
struct McfParams {
  double omega_h = 0.1;               ///< velocity (quality) weight, dimensionless
  double omega_p = 0.2;               ///< medial attraction weight, dimensionless
  double min_edge_length = 0.002;     ///< collapse threshold, fraction of the bbox diagonal
  double max_triangle_angle = 110.0;  ///< split edges opposite two angles above this, degrees
  double area_variation = 1e-4;       ///< stop when |area change| / original area is below this
  int max_iterations = 500;           ///< cap on contraction iterations, count
  bool medially_centred = true;       ///< attract vertices to their medial points (omega_p > 0)
  double separation_angle = 30.0;     ///< shrinking-ball denoising: stop when the next touching
                                      ///< sample is within this angle of the vertex, degrees
  double max_cosine = 0.999;          ///< corner cosines clamped to [-max, max] before cot, and
                                      ///< negative cotangents set to 0 (weights stay >= 0)
  bool keep_nodes_inside = true;      ///< move nodes that end outside the shape back in (below)
  /// On a fine input (median edge below 2 x `min_edge_length`), contraction steps before the
  /// degeneracy test starts, count; 0: from the first step, as CGAL (coarser inputs always).
  /// Why: on such a mesh the first steps take most edges below `min_edge_length` and the first
  /// remeshing collapses them at once; the short edges the link condition keeps leave faceless
  /// cycles that the disk test takes for collapsed tubes, and the vertices fixed there, before
  /// the surface has contracted, become spurious branches. Measured (`skeleton_quality --method
  /// mcf`, bench/ACCURACY.md "Skeletons of fine meshes"): Princeton Plier 201 (4 leaves)
  /// Loop-subdivided to 143k / 574k faces had 7 / 129 leaves on CGAL's path (CGAL's own MCF:
  /// 105 at 574k); with the coarsening first and 2 steps' delay, 4 / 4.
  int degeneracy_delay = 2;
  std::string name;                   ///< shape name used in error messages
};

/// Extracts a curve skeleton by mean curvature flow.
///
/// A fine input (median edge below 2 x `min_edge_length`) is first coarsened to the working
/// resolution (the edge collapses below, before any contraction), so that the first step does
/// not run on edges the first remeshing discards, and its degeneracy test waits
/// `degeneracy_delay` steps. Each iteration then solves the implicit step
/// min ||L V'||^2 + w_H^2 ||V' - V||^2 + w_P^2 ||V' - P||^2 (cotangent Laplacian L of the
/// current mesh with CGAL's clamped, non-negative weights; medial points P; vertices already
/// fixed are constants). The normal
/// equations (L^T L + D) V' = D b are solved in their equivalent quasi-definite augmented form
/// [[-I, L], [L^T, D]] with Eigen::SimplicialLDLT: same solution, 1-ring instead of 2-ring
/// sparsity, so less fill. Only original vertices with a medial point are attracted (vertices
/// created by splits are not), and only while that point is strictly inside the current
/// contracted surface (`points_inside_closed_mesh`), as in CGAL: a region that has thinned onto
/// its medial sheet is released and collapses to a curve instead of being held open. Then it remeshes: edges shorter than `min_edge_length`
/// collapse to their midpoint, edges opposite two angles above `max_triangle_angle` split at the
/// projection of the opposite vertex, and vertices whose geodesic disk of radius
/// `min_edge_length` is no longer a disk (Euler characteristic != 1) become fixed. It stops when
/// the area changes by less than `area_variation` of the original area, or after
/// `max_iterations`. The contracted mesh becomes a 1-D graph by collapsing its shortest edges
/// that still bound a triangle (Au et al. 2008); a node sits at the mean of the contracted
/// vertices merged into it. With `keep_nodes_inside`, a node outside the input (a thin limb's
/// curve cutting a bend on a coarse mesh) moves toward the mean medial point, then the centroid,
/// of the original vertices it represents, to the first such position inside the shape.
///
/// Medial points come from the shrinking-ball method (Ma, Bae, Kobbelt 2012) on the vertices
/// of the input with area-weighted normals, using a kd-tree (nanoflann):
/// O(n log n), no 3-D Delaunay needed, with Ma et al.'s separation-angle denoising so that
/// noisy normals on irregular Princeton meshes do not shrink balls to the surface. A vertex
/// whose ball does not converge gets no medial attraction.
/// Deterministic: every loop runs in index order, parallel parts write per-element results.
///
/// \param mesh a closed, oriented, 2-manifold triangle mesh (`validate_mesh` output),
///        `#V x 3` / `#F x 3`
/// \return skeleton with `nodes` (`#N x 3`, input coordinates), `edges` (`#E x 2`),
///         `vertex_to_node` (`#V`, total); `face_to_edge` is left empty (see `feature_transform`)
/// \throws InvalidInput empty mesh, indices out of range, non-manifold faces, bad params
/// \throws SolverError a factorisation failed or the flow degenerated (names `params.name`)
Skeleton extract_skeleton_mcf(const Mesh& mesh, const McfParams& params = {});

}  // namespace cosk
