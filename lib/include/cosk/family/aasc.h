#pragma once
/// \file
/// Affinity aggregation spectral clustering: the spectral embedding of a family's edges.

#include <cosk/core/types.h>
#include <cosk/family/compute_affinities.h>

#include <array>

namespace cosk {

/// Parameters of `aasc`.
struct AascParams {
  int clusters = 4;             ///< C, number of eigenvectors of the embedding
  int max_iterations = 20;      ///< embeddings computed at most (1 = embedding of uniform alpha)
  double tolerance = 1e-6;      ///< chordal distance between successive subspaces that stops it
  double eigen_tolerance = 1e-10;  ///< relative accuracy of the Lanczos eigen-solve
  int eigen_max_restarts = 3000;   ///< Lanczos restarts before the solve counts as failed
};

/// Result of `aasc`.
struct AascResult {
  std::array<double, descriptor_count> alpha{};  ///< weight of each W_k; sum_k sqrt(alpha_k) = 1
  Eigen::MatrixXd F;             ///< `m x C` generalised eigenvectors of (L_alpha, D_alpha), F'DF = I
  Eigen::VectorXd eigenvalues;   ///< `C` smallest eigenvalues of the normalised Laplacian, ascending
  double objective = 0.0;        ///< trace(F' L_alpha F) / C at the returned alpha and F
  int iterations = 0;            ///< embeddings computed
};

/// Affinity aggregation spectral clustering (Huang, Chuang & Chen, "Affinity aggregation for
/// spectral clustering", CVPR 2012; Eqs. 2-4 of Xu et al., "Co-skeletons"). W_alpha =
/// sum_k alpha_k W_k, D_alpha its degree matrix. Starting from alpha_k = 1/25 it alternates
/// (a) F = the C smallest generalised eigenvectors of L_alpha = D_alpha - W_alpha with
///     F' D_alpha F = I (computed with Spectra's Lanczos solver as the C largest eigenvectors of
///     D^-1/2 W D^-1/2, fixed start vector, each eigenvector's largest-magnitude entry positive),
/// (b) alpha for fixed F: minimise sum_k alpha_k c_k, c_k = trace(F' L_k F), subject to
///     sum_k alpha_k s_k = 1 (s_k = trace(F' D_k F), both divided by trace(F' D_alpha F) so the
///     current alpha is feasible) and sum_k sqrt(alpha_k) = 1, alpha >= 0. With beta = sqrt(alpha)
///     the Lagrange conditions give beta_k = lambda / (c_k - mu s_k); for every support set of
///     descriptors every root mu of the remaining 1-D equation is found, candidates with negative
///     weights are rejected, the objective is evaluated for every feasible candidate (and for the
///     current alpha) and the best one is kept (the authors' MATLAB keeps the first root).
/// until F stops changing (chordal subspace distance below `tolerance`), alpha stops changing,
/// or `max_iterations` embeddings were computed. The returned F belongs to the returned alpha.
/// Degrees are regularised by 1e-12 x their mean so isolated rows do not divide by zero.
/// \throws InvalidInput when clusters < 1 or clusters >= m, or max_iterations < 1.
/// \throws SolverError when the eigen-solve does not converge.
AascResult aasc(const Affinities& affinities, const AascParams& params = {});

}  // namespace cosk
