#pragma once
/// \file
/// Per-descriptor affinity matrices between all skeleton edges of a family (paper Eq. 1).

#include <cosk/core/types.h>

#include <Eigen/SparseCore>

#include <array>

namespace cosk {

/// The Gaussian kernel that turns an EMD d into an affinity (sigma = mean d, see below).
enum class AffinityKernel {
  /// exp(-d^2 / (2 sigma^2)): scale-free (W is unchanged when every d is multiplied by a
  /// constant). The default: measured better than `paper_linear` on Plier and synthetic
  /// families (bench/ACCURACY.md), because the EMDs are ~0.05 and `paper_linear` then makes
  /// W nearly the identity.
  squared,
  /// exp(-d / (2 sigma^2)): Eq. 1 of the paper as written. Depends on the units of d.
  paper_linear,
  /// exp(-d^2 / (sigma_a sigma_b)), sigma_a = d from a to its `local_neighbour`-th nearest
  /// edge (Zelnik-Manor & Perona, "Self-tuning spectral clustering", NIPS 2004): scale-free
  /// and adapted to the local density, so parts with many similar edges do not swallow others.
  local_scaling,
};

/// Parameters of `compute_affinities`.
struct AffinityParams {
  int dense_max_rows = 3000;  ///< rows (edges) up to which W_k is stored dense; above, kNN-sparse
  int neighbours = 40;        ///< k of the kNN sparsification (neighbours per row, before union)
  AffinityKernel kernel = AffinityKernel::squared;  ///< d -> affinity (unitless)
  int local_neighbour = 7;  ///< which neighbour sets sigma_a for `local_scaling` (count)
  double sigma_scale = 1.0;  ///< the kernel's sigma_k is this times the mean EMD (Eq. 1: 1)
};

/// The five affinity matrices W_1..W_5 of a family, one row/column per (non-empty) edge, in
/// family order. Exactly one of `dense` / `sparse` is filled, as `is_sparse` says.
struct Affinities {
  int rows = 0;            ///< m, number of edges
  bool is_sparse = false;  ///< true when the kNN-sparsified `sparse` matrices are filled
  std::array<Eigen::MatrixXd, descriptor_count> dense;  ///< `m x m` symmetric, zero diagonal
  std::array<Eigen::SparseMatrix<double, Eigen::RowMajor>, descriptor_count>
      sparse;  ///< `m x m` symmetric, zero diagonal, union of the k-nearest-neighbour graphs
  std::array<double, descriptor_count> sigma{};  ///< mean EMD over all pairs a != b, per descriptor
};

/// W_k(a,b) = exp(-d_k(a,b)^2 / (2 sigma_k^2)) (default `AffinityKernel::squared`; or
/// exp(-d_k(a,b) / (2 sigma_k^2)), Eq. 1 as written, with `paper_linear`) with d_k the 1-D EMD of the k-th descriptor
/// histograms of edges a and b (L1 distance of the cumulative histograms times the bin width
/// 1/bins, so d in [0, 1]) and sigma_k the mean of d_k over all pairs a != b (Eq. 1 of
/// Xu et al., "Co-skeletons"; when sigma_k = 0 every d_k is 0 and W_k = 1 off the
/// diagonal). sigma_k is computed exactly in O(m log m) per histogram bin by sorting, also when
/// the matrices are sparsified. The diagonal is 0 (no self-affinity, as in normalised spectral
/// clustering).
///
/// Up to `dense_max_rows` rows the matrices are dense (`5 m^2` doubles). Above, each W_k keeps,
/// for every row, its `neighbours` nearest rows under d_k (exact kNN with a nanoflann k-d tree
/// under the L1 metric on the scaled cumulative histograms) and is symmetrised by union
/// (w(a,b) kept when b is among a's neighbours or a among b's): about `2 k m` entries each.
///
/// \param histograms `m x (5 * bins)`, row = edge, column `k * bins + b`; every block of a row
///        is a normalised histogram (non-negative, sums to 1). Edges without faces must be left
///        out by the caller.
/// \throws InvalidInput when m < 2, the column count is not a positive multiple of 5, a value is
///         negative or not finite, a block does not sum to 1 (within 1e-6), or params are bad.
Affinities compute_affinities(const Eigen::MatrixXd& histograms, const AffinityParams& params = {});

}  // namespace cosk
