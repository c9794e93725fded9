#pragma once
/// \file
/// Connectivity surgery: a contracted (degenerate, near zero-volume) mesh becomes a 1-D graph.

#include <cosk/core/types.h>

#include <string>

namespace cosk {

/// Parameters of `collapse_to_graph`.
struct CollapseParams {
  double shape_weight = 1.0;     ///< w_a, weight of the shape (line-quadric) cost, unitless
  double sampling_weight = 0.1;  ///< w_b, weight of the sampling (edge-length) cost, unitless
  bool protect_cycles = true;    ///< keep handles: refuse collapses that close a loop of
                                 ///< face-less edges or lose a handle's cycle (see below)
  std::string name;              ///< shape name used in error messages (may be empty)
};

/// Turns a contracted mesh into a curve skeleton by repeated half-edge collapse (Au et al. 2008,
/// "Skeleton extraction by mesh contraction", §5).
///
/// The half-edge i->j of lowest cost `w_a F_a + w_b F_b` is collapsed until no face remains, where
/// F_a = v_j^T (Q_i + Q_j) v_j is the sum of squared distances of v_j to the lines of the edges
/// merged so far into i and j (a quadric per vertex, initialised from its incident mesh edges),
/// and F_b = |v_i - v_j| * sum_k |v_i - v_k| over the neighbours k of i. Only edges with at least
/// one incident face are collapsed; edges left without faces are the skeleton's edges. A half-edge
/// collapse never disconnects the complex, so the graph is connected for a connected input.
/// Cycles: a collapse can only lose 1-cycles, never create them. Collapsing i->j contracts every
/// loop i-j-k through a common neighbour k without a face ijk. With `protect_cycles`:
/// - a collapse that would close a loop i-j-k of finished (face-less) skeleton edges is refused;
/// - on a closed input surface of genus g (every edge in two faces), the rank of the complex's
///   first homology mod 2 starts at 2g and may drop by at most g in all: the g loops around the
///   tubes of the handles must vanish, the g along them are the skeleton's cycles. Whether a
///   collapse lowers the rank is decided exactly: a contracted loop lowers it unless it bounds a
///   set of faces (mod 2), found by a search grouping the faces around the loop, peeling faces
///   that sit alone on an edge, and a small linear system over Z2 on the remaining patches. A
///   loop that pinches off a part of the surface bounds and costs nothing; a loop around a
///   handle does not and is kept once the budget is spent, however short the contraction made it.
/// Faces that only refused collapses could remove are cleared by passes with the handle budget
/// alone, each after removing faces that keep every collapse refused without changing the
/// cycles (a face with an edge no other face shares, with that edge; or a face on a closed
/// 2-cycle); an unguarded pass clears anything left. Genus-0 inputs skip the homology tests.
/// Deterministic: the queue orders by (cost, i, j); stale entries are discarded lazily.
///
/// \param contracted `#V x 3` contracted positions with the original mesh's faces (`#F x 3`);
///        every vertex must belong to a face and the faces must form one connected component.
/// \return nodes: the contracted positions of the surviving vertices (ascending original index);
///         edges `#E x 2` (smaller index first, sorted); `vertex_to_node` `#V`, every vertex
///         mapped to the node it was merged into; `face_to_edge` empty.
/// \throws InvalidInput for an empty mesh, out-of-range face indices, unreferenced vertices,
///         non-finite positions or several components.
Skeleton collapse_to_graph(const Mesh& contracted, const CollapseParams& params = {});

}  // namespace cosk
