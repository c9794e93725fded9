#pragma once
/// \file
/// A 2-D embedding of many points for a scatter plot (paper Fig. 5: the skeleton edges of a
/// family in the spectral space, coloured by cluster).

#include <Eigen/Core>

#include <vector>

namespace cosk {

enum class EmbeddingMethod {
  tsne,  ///< exact t-SNE (van der Maaten and Hinton, JMLR 2008), PCA-initialised
  pca,   ///< the two leading principal components
};

struct Embedding2dParams {
  EmbeddingMethod method = EmbeddingMethod::tsne;  ///< embedding algorithm
  int max_points = 1000;        ///< rows kept (evenly strided subsample above it), count
  double perplexity = 30.0;     ///< t-SNE effective neighbour count (clamped to (#rows - 1) / 3)
  int iterations = 600;         ///< t-SNE gradient steps
  int exaggeration_iterations = 200;  ///< first steps with P multiplied by `exaggeration`
  double exaggeration = 12.0;   ///< early exaggeration factor
  double learning_rate = 200.0; ///< t-SNE step size (in the units of the output)
};

struct Embedding2d {
  Eigen::MatrixX2d points;  ///< `#K x 2` coordinates of the kept rows
  std::vector<int> rows;    ///< `#K` index of each kept row in the input, ascending
};

/// Embeds the rows of `X` (`#N x d`) in 2-D. Deterministic and the same at every thread count:
/// the subsample is a fixed stride, t-SNE starts from the PCA coordinates (signs fixed so the
/// largest-magnitude loading of each axis is positive) and every reduction runs in a fixed
/// order; there is no randomness, hence no seed.
/// \returns the kept rows and their 2-D coordinates (t-SNE: centred; PCA: in the units of X).
///          Fewer than 2 rows: the rows at the origin.
/// \throws InvalidInput when X has a non-finite entry or the params are out of range.
Embedding2d embedding_2d(const Eigen::MatrixXd& X, const Embedding2dParams& params = {});

}  // namespace cosk
