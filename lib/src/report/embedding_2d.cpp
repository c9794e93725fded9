#include <cosk/report/embedding_2d.h>

#include <cosk/core/errors.h>

#include <Eigen/Eigenvalues>
#include <cosk/core/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace cosk {

namespace {

// Two leading principal components of the rows of X (`#N x 2`), signs fixed.
Eigen::MatrixX2d pca_2d(const Eigen::MatrixXd& X) {
  const Eigen::Index n = X.rows(), d = X.cols();
  Eigen::MatrixX2d out = Eigen::MatrixX2d::Zero(n, 2);
  if (n < 2 || d == 0) return out;
  const Eigen::RowVectorXd mean = X.colwise().mean();
  const Eigen::MatrixXd Xc = X.rowwise() - mean;
  const Eigen::MatrixXd C = Xc.transpose() * Xc / static_cast<double>(n - 1);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(C);
  if (eig.info() != Eigen::Success) return out;
  for (int k = 0; k < 2 && k < d; ++k) {
    Eigen::VectorXd v = eig.eigenvectors().col(d - 1 - k);  // ascending eigenvalues
    Eigen::Index arg = 0;
    v.cwiseAbs().maxCoeff(&arg);
    if (v(arg) < 0) v = -v;
    out.col(k) = Xc * v;
  }
  return out;
}

// Row i of the t-SNE input affinities: Gaussian with the bandwidth giving `perplexity`.
void conditional_row(const Eigen::MatrixXd& D2, Eigen::Index i, double perplexity, Eigen::MatrixXd& P) {
  const Eigen::Index n = D2.rows();
  const double target = std::log(perplexity);
  double beta = 1.0, lo = 0.0, hi = std::numeric_limits<double>::infinity();
  // Scale so that beta = 1 is sensible: distances relative to the row's mean distance.
  double mean = 0.0;
  for (Eigen::Index j = 0; j < n; ++j) mean += D2(i, j);
  mean = mean / static_cast<double>(std::max<Eigen::Index>(n - 1, 1));
  const double unit = mean > 0 ? mean : 1.0;
  for (int step = 0; step < 100; ++step) {
    double sum = 0.0, weighted = 0.0;
    for (Eigen::Index j = 0; j < n; ++j) {
      if (j == i) continue;
      const double p = std::exp(-beta * D2(i, j) / unit);
      P(i, j) = p;
      sum += p;
      weighted += p * D2(i, j) / unit;
    }
    if (sum <= 0) {  // every neighbour underflowed: widen
      hi = beta;
      beta = 0.5 * (lo + hi);
      continue;
    }
    const double entropy = std::log(sum) + beta * weighted / sum;
    const double diff = entropy - target;
    if (std::abs(diff) < 1e-5) break;
    if (diff > 0) {  // too flat: sharpen
      lo = beta;
      beta = std::isinf(hi) ? beta * 2 : 0.5 * (lo + hi);
    } else {
      hi = beta;
      beta = 0.5 * (lo + hi);
    }
  }
  double sum = 0.0;
  for (Eigen::Index j = 0; j < n; ++j) sum += j == i ? 0.0 : P(i, j);
  for (Eigen::Index j = 0; j < n; ++j) P(i, j) = j == i || sum <= 0 ? 0.0 : P(i, j) / sum;
}

Eigen::MatrixX2d tsne(const Eigen::MatrixXd& X, const Embedding2dParams& params) {
  const Eigen::Index n = X.rows();
  Eigen::MatrixXd D2(n, n);
  cosk::parallel_for(Eigen::Index(0), n, [&](Eigen::Index i) {
    for (Eigen::Index j = 0; j < n; ++j) D2(i, j) = (X.row(i) - X.row(j)).squaredNorm();
  });
  const double perplexity = std::clamp(params.perplexity, 1.0, std::max(1.0, (n - 1) / 3.0));
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(n, n);
  cosk::parallel_for(Eigen::Index(0), n, [&](Eigen::Index i) { conditional_row(D2, i, perplexity, P); });
  Eigen::MatrixXd Ps = (P + P.transpose()) / (2.0 * static_cast<double>(n));
  Ps = Ps.cwiseMax(1e-12);
  Ps.diagonal().setZero();

  // PCA start, scaled to a small spread, plus a tiny fixed jitter that separates duplicates.
  Eigen::MatrixX2d Y = pca_2d(X);
  const double spread = std::sqrt(Y.col(0).squaredNorm() / static_cast<double>(n));
  if (spread > 0) Y *= 1e-4 / spread;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double a = static_cast<double>(i) * 0.6180339887498949, b = static_cast<double>(i) * 0.7548776662466927;
    Y(i, 0) += 1e-6 * (a - std::floor(a) - 0.5);
    Y(i, 1) += 1e-6 * (b - std::floor(b) - 0.5);
  }
  Eigen::MatrixX2d update = Eigen::MatrixX2d::Zero(n, 2), gains = Eigen::MatrixX2d::Ones(n, 2);
  Eigen::MatrixXd num(n, n);
  Eigen::VectorXd row_sum(n);
  Eigen::MatrixX2d grad(n, 2);
  for (int it = 0; it < params.iterations; ++it) {
    const bool early = it < params.exaggeration_iterations;
    const double exag = early ? params.exaggeration : 1.0;
    const double momentum = early ? 0.5 : 0.8;
    cosk::parallel_for(Eigen::Index(0), n, [&](Eigen::Index i) {
      double s = 0.0;
      for (Eigen::Index j = 0; j < n; ++j) {
        const double dx = Y(i, 0) - Y(j, 0), dy = Y(i, 1) - Y(j, 1);
        const double q = j == i ? 0.0 : 1.0 / (1.0 + dx * dx + dy * dy);
        num(i, j) = q;
        s += q;
      }
      row_sum(i) = s;
    });
    double Z = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) Z += row_sum(i);  // fixed order
    Z = std::max(Z, 1e-300);
    cosk::parallel_for(Eigen::Index(0), n, [&](Eigen::Index i) {
      double gx = 0.0, gy = 0.0;
      for (Eigen::Index j = 0; j < n; ++j) {
        const double w = (exag * Ps(i, j) - num(i, j) / Z) * num(i, j);
        gx += w * (Y(i, 0) - Y(j, 0));
        gy += w * (Y(i, 1) - Y(j, 1));
      }
      grad(i, 0) = 4.0 * gx;
      grad(i, 1) = 4.0 * gy;
    });
    for (Eigen::Index i = 0; i < n; ++i)
      for (int c = 0; c < 2; ++c) {
        const bool same = (grad(i, c) > 0) == (update(i, c) > 0);
        gains(i, c) = std::max(same ? gains(i, c) * 0.8 : gains(i, c) + 0.2, 0.01);
        update(i, c) = momentum * update(i, c) - params.learning_rate * gains(i, c) * grad(i, c);
        Y(i, c) += update(i, c);
      }
    const Eigen::RowVector2d mean = Y.colwise().sum() / static_cast<double>(n);
    Y.rowwise() -= mean;
  }
  return Y;
}

}  // namespace

Embedding2d embedding_2d(const Eigen::MatrixXd& X, const Embedding2dParams& params) {
  if (!X.allFinite()) throw InvalidInput("embedding_2d: input has non-finite entries");
  if (params.max_points < 2 || !(params.perplexity > 0) || params.iterations < 0 ||
      params.exaggeration_iterations < 0 || !(params.exaggeration >= 1.0) || !(params.learning_rate > 0))
    throw InvalidInput("embedding_2d: parameters out of range");
  const Eigen::Index n = X.rows();
  Embedding2d out;
  const Eigen::Index keep = std::min<Eigen::Index>(n, params.max_points);
  for (Eigen::Index k = 0; k < keep; ++k)
    out.rows.push_back(static_cast<int>(keep == n ? k : k * n / keep));
  Eigen::MatrixXd S(keep, X.cols());
  for (Eigen::Index k = 0; k < keep; ++k) S.row(k) = X.row(out.rows[static_cast<size_t>(k)]);
  if (keep < 2) {
    out.points = Eigen::MatrixX2d::Zero(keep, 2);
    return out;
  }
  out.points = params.method == EmbeddingMethod::pca ? pca_2d(S) : tsne(S, params);
  return out;
}

}  // namespace cosk
