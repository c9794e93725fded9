#pragma once
/// \file
/// Semantic pruning: cleans the part labels of a skeleton's edges using its connectivity.

#include <cosk/core/types.h>

namespace cosk {

/// Parameters of `prune_semantic`.
struct SemanticPruneParams {
  double lambda = 1.5;    ///< weight of an edge's own normalised length in K (Eq. 5), unitless
  double fraction = 0.1;  ///< fraction of the shape's edges processed (rounded to nearest)
};

/// Semantic pruning (Sec. 4.1, Eqs. 5-6 of Xu et al., "Co-skeletons"). For edge i with
/// neighbours N_i (edges sharing a node with it), K_i = lambda l_i + sum_j b_ij l_j gamma(i,j):
/// l = length / the shape's longest edge, gamma = +1 for equal labels and -1 otherwise,
/// b_ij = exp(-b_hat^2 / 2), b_hat = (1 + cos beta_ij) / 2, beta_ij the angle at the shared node
/// between the directions pointing away from it (a straight continuation is beta = pi).
/// First, edges labelled -1 (no faces) take, in rounds, the label of their highest-K labelled
/// neighbour (ties: lowest index); a component without any label keeps -1. Then the unprocessed
/// edge of lowest K (ties: lowest index) is processed, round(fraction * #E) times: it takes the
/// score and label of its highest-K neighbour (ties: a neighbour with its own label, then the
/// lowest index); then its score and its neighbours' scores are refreshed with Eq. 5 under the
/// new labels, so the inherited score does not spread a label past a part boundary. Nothing is
/// removed.
/// \param skeleton nodes and edges (vertex_to_node, face_to_edge unused)
/// \param edge_labels `#E` labels >= 0, or -1 for unknown
/// \return `#E` cleaned labels
/// \throws InvalidInput on a label count different from #E, labels < -1, bad edge indices,
///         non-finite nodes, lambda < 0 or fraction outside [0, 1].
Eigen::VectorXi prune_semantic(const Skeleton& skeleton, const Eigen::VectorXi& edge_labels,
                               const SemanticPruneParams& params = {});

}  // namespace cosk
