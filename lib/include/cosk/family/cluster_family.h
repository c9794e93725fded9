#pragma once
/// \file
/// The family-wide barrier: consistent part labels for every skeleton edge of every shape.

#include <cosk/core/types.h>
#include <cosk/family/refine_clusters.h>
#include <cosk/family/compute_affinities.h>

#include <array>

#include <cstdint>
#include <vector>

namespace cosk {

/// How `cluster_family` scores two clusters for merging, from the aggregated affinity
/// W = sum_k alpha_k W_k and the cluster sizes n_a, n_b.
enum class MergeLinkage {
  average,     ///< W(a,b) / (n_a n_b): mean affinity of their pairs
  normalised,  ///< W(a,b) / sqrt(W(a,a) W(b,b)): association relative to their own cohesion
  single,      ///< max of W over their pairs (chains of similar edges merge)
};

/// What `refine_clusters` sees of an edge, per descriptor in use: of its histogram, the
enum class RefineFeatures {
  means,      ///< mean (`histogram_means`)
  quartiles,  ///< 25th, 50th and 75th percentiles (`histogram_quantiles`): keep the spread
};

/// Covariates of the refinement: a coordinate along which each cluster's mean may drift.
/// Along a limb the positional descriptors (AGD, GB) change steadily from its tip to the torso,
/// so plain Gaussians split a limb across its length and merge small parts instead; the tip
/// distance lets a cluster follow that trend. It is a coordinate of tree skeletons (limbs
/// hanging off a body); on skeletons with loops (chair frames) it is not, and there a leg and
/// the seat become one cluster with a trend. Measured (bench/ACCURACY.md, "Ground contacts and
/// the tip covariate together"), with the GB ground contacts: Plier 85.8 -> 92.0 %, synthetic
/// quadrupeds / humanoids (4 seeds) 78.1 -> 84.9 / 84.9 -> 93.6 %, COSEG chairs (18 of 22
/// skeletons with a cycle) 73.7 -> 48.0 % when forced.
enum class RefineCovariate {
  none,          ///< plain Gaussians
  tip_distance,  ///< `EdgeHistograms::tip_distance` (`edge_tip_distance`): limbs drift tip -> torso
  automatic,     ///< `tip_distance` when every shape has tip distances and at most
                 ///< `ClusterParams::tip_covariate_max_cyclic_share` of the skeletons have a cycle;
                 ///< else `none`
};

/// Parameters of `cluster_family`.
struct ClusterParams {
  int parts = 0;             ///< C, number of parts; 0 = suggest it from the eigengap
  int max_parts = 12;        ///< largest C the eigengap may suggest
  int max_iterations = 20;   ///< AASC iterations (embeddings) at most
  int kmeans_restarts = 10;  ///< k-means++ restarts
  std::uint64_t seed = 1;    ///< seed of k-means
  int dense_max_rows = 3000; ///< edges up to which affinities are dense; above, kNN-sparse
  int neighbours = 40;       ///< k of the kNN-sparsified affinities
  AffinityKernel kernel = AffinityKernel::squared;  ///< EMD -> affinity kernel (see its doc)
  int local_neighbour = 7;   ///< neighbour that sets sigma of the local_scaling kernel (count)
  double sigma_scale = 1.0;  ///< kernel width: sigma_k = sigma_scale x mean EMD (Eq. 1: 1)
  /// Over-clustering factor: when > 1, k-means makes round(factor * C) clusters in an embedding
  /// of that many eigenvectors, and the two most associated clusters are merged until C remain
  /// (see `merge_clusters`). 1 = the paper's plain k-means into C.
  double overcluster = 1.0;
  MergeLinkage linkage = MergeLinkage::average;  ///< association of two clusters when merging
  /// descriptors whose affinity takes part (SDF, CF, SC, AGD, GB); a left-out W_k is zero and
  /// AASC gives it no weight (for ablations); at least one must be on
  std::array<bool, descriptor_count> use_descriptor{true, true, true, true, true};
  /// Descriptors whose features the refinement sees (of those in use)
  std::array<bool, descriptor_count> refine_descriptor{true, true, true, true, true};
  /// Refine the k-means partition by `refine_clusters` (classification EM), then `mixture_em`,
  /// on per-edge features of the descriptors in use (`refine_features`) (not in the paper; see `refine_clusters`
  /// and `mixture_em` for why and bench/ACCURACY.md for the gain).
  bool refine = true;
  /// Iterations, covariance regularisation and pooling, mixture-EM iterations (0:
  /// classification EM only); the covariances are pooled with one mean cluster's weight
  /// (`RefineClustersParams::covariance_pooling`)
  RefineClustersParams refinement{.covariance_pooling = 1.0};
  /// The refinement's features (bench/ACCURACY.md: quartiles beat means on Plier, chairs and
  /// both synthetic families).
  RefineFeatures refine_features = RefineFeatures::quartiles;
  /// Further starts of the refinement: k-means (seeds seed+1, seed+2, ...) on the refinement's
  /// features; the refined partition of highest log-likelihood under the last stage's own
  /// objective (mixture, or classification when mixture EM is off) wins, the spectral one
  /// included (bench/ACCURACY.md: Plier 69.7 -> 80.3 % with 4 starts, 81.2 % with mixture EM).
  int refine_starts = 4;
  /// Covariate of the refinement's cluster means (`refine_clusters`); `tip_distance` needs the
  /// histograms' `tip_distance` (filled by `edge_histograms`). `FamilyClustering::tip_covariate`
  /// says what `automatic` chose.
  RefineCovariate refine_covariate = RefineCovariate::automatic;
  /// `automatic`: the largest share of the family's skeletons with a cycle
  /// (`EdgeHistograms::skeleton_cycles` > 0, or unknown: < 0) for which the tip distance is used
  /// (measured: limb families 0-10 % from spurious MCF loops, COSEG chairs 82 %, Princeton
  /// chairs 100 %)
  double tip_covariate_max_cyclic_share = 0.25;
};

/// Clusters all skeleton edges of a family into C parts (Sec. 3 of Xu et al., "Co-skeletons"):
/// `compute_affinities` (EMD + Gaussian, Eq. 1) over the non-empty edges of all shapes in
/// ShapeId order, `aasc` (Eqs. 2-4), then `kmeans` on the row-normalised embedding.
/// When `parts == 0`, C is the c in [2, max_parts] with the largest gap lambda_{c+1} - lambda_c
/// among the smallest eigenvalues of the normalised Laplacian of the uniformly weighted
/// affinity, and `parts_suggested` is set.
/// Edges flagged `empty` have no descriptor: they are not clustered, get label -1 and a zero
/// embedding row (`prune_semantic` gives them a neighbour's label).
/// \param shapes per shape, in ShapeId order, its edge histograms (all with the same bin count).
/// \return alpha, the `#E_total x C` embedding, per-shape labels in [0, C) (or -1), C, iterations.
/// \throws InvalidInput on inconsistent histograms, fewer than 2 non-empty edges, or C larger
///         than the number of non-empty edges minus one; SolverError when an eigen-solve fails.
FamilyClustering cluster_family(const std::vector<EdgeHistograms>& shapes,
                                const ClusterParams& params = {});

}  // namespace cosk
