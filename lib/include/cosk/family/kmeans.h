#pragma once
/// \file
/// k-means clustering of the rows of a matrix (the spectral embedding of a family's edges).

#include <Eigen/Core>

#include <cstdint>

namespace cosk {

/// Parameters of `kmeans`.
struct KMeansParams {
  int clusters = 4;            ///< k, number of clusters
  int restarts = 10;           ///< independent k-means++ seedings; the lowest inertia is kept
  int max_iterations = 300;    ///< Lloyd iterations per restart
  std::uint64_t seed = 1;      ///< seed of the (portable splitmix64) random stream
  bool normalize_rows = true;  ///< scale every row to unit length first (Ng, Jordan & Weiss 2001)
};

/// Result of `kmeans`.
struct KMeansResult {
  Eigen::VectorXi labels;     ///< `#rows` cluster in [0, k); clusters numbered by smallest member row
  Eigen::MatrixXd centroids;  ///< `k x cols`, in label order, in the (normalised) row space
  double inertia = 0.0;       ///< sum of squared distances of rows to their centroid
};

/// Lloyd's k-means (Lloyd 1982) with k-means++ seeding (Arthur & Vassilvitskii 2007), `restarts`
/// seedings from one splitmix64 stream started at `seed`, keeping the lowest inertia (ties: the
/// earliest restart). An emptied cluster is re-seeded at the row farthest from its centroid.
/// Labels are renumbered so cluster 0 holds row 0, the next new cluster met in row order is 1,
/// and so on. The result depends only on the input and `seed`, not on the thread count.
/// \param X `#rows x cols` points (rows); zero rows stay zero when normalising.
/// \throws InvalidInput when clusters < 1 or > #rows, restarts < 1, max_iterations < 1, or X
///         has a non-finite value.
KMeansResult kmeans(const Eigen::MatrixXd& X, const KMeansParams& params = {});

}  // namespace cosk
