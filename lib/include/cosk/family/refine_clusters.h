#pragma once
/// \file
/// Refinement of a family clustering: each cluster becomes a full-covariance Gaussian in a
/// space of per-edge descriptor features (histogram quartiles or means), and edges move to
/// their most likely cluster (classification EM, then mixture EM).

#include <cosk/core/types.h>

#include <vector>

namespace cosk {

/// Parameters of `refine_clusters`.
struct RefineClustersParams {
  int max_iterations = 50;       ///< classification-EM iterations at most, count
  double regularisation = 1e-3;  ///< added to each covariance diagonal (features in [0, 1])
  /// Iterations (E steps) of (soft) mixture EM after the classification EM, at most
  /// (`mixture_em`); 0 keeps the classification-EM partition. Measured: 2-61 on the families
  /// of bench/ACCURACY.md with the mean features; with the quartiles most starts stop after
  /// the first E step (the regularised M step lowers the likelihood at once), so the mixture
  /// step is then one soft reassignment of the classification-EM fit. The cap bounds the cost
  /// at 100k edges (about 0.5 s per iteration).
  int mixture_iterations = 100;
  /// Mixture EM stops when the mean log-likelihood per row gains less than this.
  double mixture_tolerance = 1e-6;
  /// With covariates: ridge on the regression slopes, relative to a cluster's weight (covariates
  /// in [0, 1]); with one covariate its slope is shrunk by var / (var + ridge), var the
  /// covariate's variance in the cluster. 0: plain least squares. 0.01 (bench/ACCURACY.md,
  /// ridge 0 / 0.01 / 0.03 / 0.1): Plier 93.1 / 92.0 / 85.5 / 84.9 %, the synthetic families'
  /// mean over four seeds 79.1 / 81.6 / 81.6 / -.
  double covariate_ridge = 0.01;
  /// Shrinkage of every cluster's covariance toward the pooled within-cluster covariance
  /// (regularised discriminant analysis, Friedman 1989): as if k = covariance_pooling x n / C
  /// rows of the pooled covariance were added to the cluster's own, (w S + k S_pool) / (w + k)
  /// for a cluster of weight w among n rows (for a cluster of mean weight, a share
  /// pooling / (1 + pooling) is pooled). 0: every cluster its own covariance, and a cluster
  /// needs p + 1 + q rows; > 0: the k pseudo-rows count toward them, down to 2 + q rows of its
  /// own (its regression's 1 + q coefficients and one residual); infinity: one covariance
  /// shared by all clusters (linear discriminant analysis).
  ///
  /// Why: a small part has fewer edges than the features have dimensions (the synthetic
  /// quadruped's head: 4 edges per shape against 15 quartile features), so without pooling it
  /// cannot be a cluster of its own, and a large part (the legs) takes its cluster instead.
  /// `cluster_family` uses 1 (`ClusterParams::refinement`); measured there (bench/ACCURACY.md,
  /// "Pooled covariances"), 0 / 1: synthetic quadrupeds of 4 shapes (seeds 3, 9) 71.6 / 84.4 %
  /// and 86.0 / 78.3 %, of 20 shapes 79.7 / 85.9 %; synthetic humanoids (6 shapes, 4 seeds)
  /// 93.6 / 96.0 %; Plier 92.0 / 93.3 %; COSEG chairs 72.9 / 70.1 %. 2 loses on the Princeton
  /// proxies (Ant 69.1 -> 50.5 %), 4 on Plier (82.1 %).
  double covariance_pooling = 0.0;
};

/// Per-edge mean value of each descriptor: `rows` holds one edge per row, `descriptors` blocks
/// of `bins` normalised histogram bins over [0, 1]; the result has one column per block, the
/// histogram's mean (bin centres). Rows of zeros give 0.
/// \throws InvalidInput when `rows.cols() != descriptors * bins` or bins < 1
Eigen::MatrixXd histogram_means(const Eigen::MatrixXd& rows, int descriptors, int bins);

/// Per-edge quantiles of each descriptor: for every block of `bins` normalised histogram bins over
/// [0, 1], the values at which its cumulative distribution reaches each of `probabilities`
/// (linear inside the bin). Columns: descriptor-major (descriptor 0's quantiles, then 1's, ...).
/// Rows of zeros give 0.
///
/// Why (for `refine_clusters`): an edge's faces spread over a range of each descriptor (a limb's
/// edge near the torso holds thin limb faces and thick torso faces); the quartiles keep that
/// spread, which the mean folds away. Measured (bench/ACCURACY.md): quartiles beat means on
/// every family with consistent labels.
/// \throws InvalidInput when `rows.cols() != descriptors * bins`, bins < 1 or a probability is
///         outside [0, 1]
Eigen::MatrixXd histogram_quantiles(const Eigen::MatrixXd& rows, int descriptors, int bins,
                                    const std::vector<double>& probabilities);

/// Classification EM (Celeux & Govaert 1992) from an initial partition: every cluster is fitted
/// a Gaussian with full covariance (+ `regularisation` I) and a prior equal to its share of the
/// rows, then every row takes the cluster of highest likelihood (ties: the lower index); repeat
/// until no row moves or `max_iterations`.
///
/// Why: along a limb the descriptors vary continuously (AGD and the distance to the base grow
/// toward the tip, the conformal factor falls), so a part is an elongated, curved cloud of
/// edges; the spectral embedding and k-means of the paper favour compact, balanced clusters and
/// cut such a cloud in two while merging small parts. A full covariance models the elongation
/// and is invariant to the features' scales. Measured (bench/ACCURACY.md): family-matched
/// accuracy up on every family tried.
///
/// A cluster never vanishes: when an update would leave a cluster with fewer rows than the
/// feature dimension + 1 + q (too few for a covariance and its regression; with
/// `covariance_pooling`, its pseudo-rows count toward that, down to 2 + q rows of its own),
/// refinement stops at the last partition.
/// Labels are renumbered by first row, as `kmeans` numbers them. Deterministic: the result does
/// not depend on the thread count.
///
/// With `covariates` (`#rows x q`, q >= 1; e.g. `edge_tip_distance`), every cluster's mean is
/// a linear function of them (weighted least squares), so a part whose descriptors drift along
/// a known coordinate is one cluster with a trend, not an elongated cloud; clusters then need
/// p + 1 + q rows (fewer with pooling, as above).
///
/// \param features `#rows x p` (e.g. `histogram_means`), finite
/// \param labels `#rows` initial cluster of each row, in [0, clusters)
/// \param covariates `#rows x q` finite, or empty (q = 0: plain Gaussians)
/// \throws InvalidInput on mismatched sizes, labels out of range, non-finite features,
///         clusters < 1 or bad params
Eigen::VectorXi refine_clusters(const Eigen::MatrixXd& features, const Eigen::VectorXi& labels,
                                int clusters, const RefineClustersParams& params = {},
                                const Eigen::MatrixXd& covariates = {});

/// A Gaussian mixture fitted by EM and the partition it gives.
struct MixtureFit {
  Eigen::VectorXi labels;       ///< every row's most probable component (renumbered by first row)
  double log_likelihood = 0.0;  ///< log-likelihood of the rows under the returned fit (see below)
  int iterations = 0;           ///< E steps up to the returned mixture (0: the start partition)
};

/// Gaussian-mixture EM (Dempster, Laird & Rubin 1977) started from a partition: components
/// (full covariance + `regularisation` I, weight = share) are fitted to `labels`, then E and M
/// steps alternate until an iteration gains less than `mixture_tolerance` per row or
/// `mixture_iterations` E steps; the mixture of highest likelihood seen is kept (the covariance
/// regularisation can make the likelihood dip) and every row takes its most probable component
/// (ties: lower index).
///
/// Why after `refine_clusters`: classification EM fits each Gaussian to a hard partition, which
/// biases overlapping components (their tails are cut off, so covariances shrink and
/// boundaries move toward the smaller cluster; Celeux & Govaert 1993). Mixture EM removes that
/// bias. Measured (bench/ACCURACY.md): Plier and the synthetic quadrupeds gain, no family with
/// consistent labels loses.
///
/// The start partition comes back (with `iterations` = 0) when `mixture_iterations` is 0 or the
/// fitted mixture would leave a component with fewer most-probable rows than a cluster needs
/// (`refine_clusters`; no cluster vanishes); its score is then the likelihood of the mixture
/// fitted to it, or, when a start cluster is itself empty or too small for a covariance,
/// -infinity: such a start is never preferred to one the refinement can fit. Deterministic: the
/// same values at any thread count.
/// \throws InvalidInput like `refine_clusters`
/// \throws SolverError when a fitted covariance is not positive definite (non-finite features
///         are rejected before, so only on overflow)
MixtureFit mixture_em(const Eigen::MatrixXd& features, const Eigen::VectorXi& labels, int clusters,
                      const RefineClustersParams& params = {},
                      const Eigen::MatrixXd& covariates = {});

/// The classification log-likelihood that `refine_clusters` increases: sum over rows of the log
/// density of the row's own cluster (full-covariance Gaussian fitted to the cluster +
/// `regularisation` I, or with covariates its regression, prior = its share of the rows), on
/// the same scale as `MixtureFit::log_likelihood` (the -p/2 log(2 pi) per row included); empty
/// clusters add nothing. Used to choose among refinements from several starts.
///
/// A non-empty cluster with fewer rows than its covariance and regression need (p + 1 + q, fewer
/// with pooling: see `refine_clusters`) gives -infinity: its covariance would be degenerate,
/// held up by the regularisation only, so the partition is not comparable with the ones the
/// refinement fits.
/// \throws InvalidInput like `refine_clusters`
double classification_log_likelihood(const Eigen::MatrixXd& features, const Eigen::VectorXi& labels,
                                     int clusters, const RefineClustersParams& params = {},
                                     const Eigen::MatrixXd& covariates = {});

}  // namespace cosk
