#pragma once
/// \file
/// Curve skeleton by mesh contraction (Au et al. 2008).

#include <cosk/core/types.h>

#include <string>

namespace cosk {

/// Parameters of `extract_skeleton_contraction`. Lengths refer to the mesh scaled to unit surface
/// area (the step normalises internally, so results are invariant to rigid motion and scale).
struct ContractionParams {
  double laplacian_weight = 1e-2;      ///< W_L0 = this / sqrt(mean face area) (see below), unitless
  double laplacian_scale = 2.0;        ///< s_L, W_L grows by this factor per iteration
  double max_laplacian_weight = 2048;  ///< cap on W_L, unitless
  double attraction_weight = 1.0;      ///< W_H0, positional attraction at the start, unitless
  double max_attraction_weight = 1e4;  ///< cap on W_H,i = W_H0 sqrt(A0_i / A_i), unitless
  double area_ratio_stop = 1e-6;       ///< stop when area / original area falls below, ratio
  int max_iterations = 20;             ///< contraction iterations at most, count
  double cotangent_clamp = 1e3;        ///< cotangents clamped to [-c, c] on degenerate triangles
  double shape_weight = 1.0;           ///< w_a of the connectivity surgery, unitless
  double sampling_weight = 0.1;        ///< w_b of the connectivity surgery, unitless
  int densify_nodes = 300;             ///< split long edges toward about this many nodes before
                                       ///< refinement (0: off), count
  bool refine_embedding = true;        ///< re-centre nodes in their mesh region (Au §6)
  bool keep_nodes_inside = true;       ///< pull refined nodes that left the mesh back toward
                                       ///< their contracted position (winding-number test)
  double spur_ball_factor = 2.5;       ///< drop leaf branches whose leaf is closer to its
                                       ///< junction than this times the junction's distance to
                                       ///< the surface (0: keep all), ratio
  std::string name;                    ///< shape name used in error messages (may be empty)
};

/// Extracts a curve skeleton by mesh contraction (Au, Tai, Chu, Cohen-Or, Lee 2008, "Skeleton
/// extraction by mesh contraction", ACM TOG 27(3)).
///
/// 1. Contraction (§4): iterate the implicit Laplacian smoothing [W_L L; W_H] V' = [0; W_H V],
///    solved through its normal equations (W_L^2 L^T L + W_H^2) V' = W_H^2 V with a sparse
///    Cholesky (LDLT) factorisation; L is the cotangent Laplacian, recomputed every iteration with
///    clamped cotangents; W_L *= s_L (capped), W_H,i = W_H0 sqrt(A0_i / A_i) from the one-ring
///    areas. Stops when the area ratio drops below `area_ratio_stop` or after `max_iterations`.
/// 2. Connectivity surgery (§5): `collapse_to_graph` on the contracted mesh.
/// 3. Densification (not in Au et al.): edges longer than total length / `densify_nodes` are
///    split; each new node takes the vertices of the edge's end nodes whose contracted positions
///    project onto its part of the edge, so the refinement centres it in its own mesh region
///    instead of leaving long chords that cut through concave parts. Every node keeps at least
///    one vertex.
/// 4. Embedding refinement (§6): each node moves by the area-weighted mean displacement
///    (original - contracted position) of the vertices mapped to it, i.e. toward the centre of
///    its local mesh region; a node that this moves out of the mesh is pulled back toward its
///    contracted position (`keep_nodes_inside`).
/// 5. Spur removal (`spur_ball_factor`): a leaf branch whose leaf lies within about the
///    junction's maximal ball (distance to the junction < factor * the junction's distance to
///    the nearest surface vertex) is contraction noise, e.g. a forked end cap; its nodes are
///    merged into the junction (their vertices follow), shortest first. Junctions keep degree
///    >= 2, so the graph stays connected with the same cycles.
/// Not resampled: call `resample_skeleton` next.
///
/// Weights: Au et al. give W_L0 = 1e-3 sqrt(A) (A the mean face area) for their Laplacian; with
/// the unnormalised cotangent Laplacian used here that start barely moves the mesh in 20
/// iterations (measured: area ratio 0.996 after 20 on a capsule), so W_L0 = c / sqrt(A), the
/// same start for an area-normalised Laplacian; c = 1e-2 contracts PSB meshes in ~8-12
/// iterations. The flow also stops early when an iteration no longer shrinks the surface (on
/// nearly degenerate meshes the clamped cotangents make it expand and fold); the last shrinking
/// iterate is used.
///
/// \param mesh a closed, connected mesh (`#V x 3`, `#F x 3`), e.g. after validation
/// \return the skeleton in the mesh's coordinates, `vertex_to_node` `#V`, `face_to_edge` empty
/// \throws InvalidInput for an empty mesh, bad indices, non-finite positions, a degenerate
///         (zero-size or zero-area) mesh, several components or invalid params;
///         SolverError (naming `params.name`) when a factorisation or solve fails.
Skeleton extract_skeleton_contraction(const Mesh& mesh, const ContractionParams& params = {});

}  // namespace cosk
