#include <cosk/family/refine_clusters.h>

#include <cosk/core/errors.h>
#include <cosk/core/parallel_for.h>

#include <Eigen/Cholesky>
#include <tbb/blocked_range.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace cosk {
namespace {

/// Labels renumbered in order of first appearance.
Eigen::VectorXi renumber_by_first_row(const Eigen::VectorXi& labels, int clusters) {
  std::vector<int> map(static_cast<size_t>(clusters), -1);
  int next = 0;
  Eigen::VectorXi out(labels.size());
  for (Eigen::Index r = 0; r < labels.size(); ++r) {
    int& m = map[static_cast<size_t>(labels(r))];
    if (m < 0) m = next++;
    out(r) = m;
  }
  return out;
}

}  // namespace

Eigen::MatrixXd histogram_means(const Eigen::MatrixXd& rows, int descriptors, int bins) {
  if (bins < 1 || descriptors < 1 || rows.cols() != static_cast<Eigen::Index>(descriptors) * bins)
    throw InvalidInput("histogram_means: " + std::to_string(rows.cols()) + " columns, expected " +
                       std::to_string(descriptors) + " x " + std::to_string(bins) + " bins");
  Eigen::MatrixXd means(rows.rows(), descriptors);
  for (Eigen::Index r = 0; r < rows.rows(); ++r)
    for (int k = 0; k < descriptors; ++k) {
      double mass = 0.0, sum = 0.0;
      for (int b = 0; b < bins; ++b) {
        const double h = rows(r, static_cast<Eigen::Index>(k) * bins + b);
        mass += h;
        sum += h * (b + 0.5) / bins;
      }
      means(r, k) = mass > 0 ? sum / mass : 0.0;
    }
  return means;
}

Eigen::VectorXi refine_clusters(const Eigen::MatrixXd& features, const Eigen::VectorXi& labels,
                                int clusters, const RefineClustersParams& params) {
  const Eigen::Index n = features.rows(), p = features.cols();
  if (clusters < 1) throw InvalidInput("refine_clusters: clusters must be >= 1");
  if (labels.size() != n)
    throw InvalidInput("refine_clusters: " + std::to_string(labels.size()) + " labels for " +
                       std::to_string(n) + " rows");
  if (n > 0 && (labels.minCoeff() < 0 || labels.maxCoeff() >= clusters))
    throw InvalidInput("refine_clusters: a label is outside [0, " + std::to_string(clusters) + ")");
  if (!features.allFinite()) throw InvalidInput("refine_clusters: non-finite features");
  if (params.max_iterations < 0 || !(params.regularisation > 0) ||
      !std::isfinite(params.regularisation))
    throw InvalidInput("refine_clusters: max_iterations must be >= 0 and regularisation > 0");

  Eigen::VectorXi current = labels;
  for (int it = 0; it < params.max_iterations; ++it) {
    // Fit: mean, covariance and prior of every cluster (sums in row order).
    std::vector<Eigen::Index> count(static_cast<size_t>(clusters), 0);
    for (Eigen::Index r = 0; r < n; ++r) ++count[static_cast<size_t>(current(r))];
    for (Eigen::Index c : count)
      if (c < p + 1) return renumber_by_first_row(current, clusters);
    Eigen::MatrixXd mean = Eigen::MatrixXd::Zero(clusters, p);
    for (Eigen::Index r = 0; r < n; ++r) mean.row(current(r)) += features.row(r);
    for (int c = 0; c < clusters; ++c) mean.row(c) /= static_cast<double>(count[static_cast<size_t>(c)]);
    std::vector<Eigen::MatrixXd> cov(static_cast<size_t>(clusters), Eigen::MatrixXd::Zero(p, p));
    for (Eigen::Index r = 0; r < n; ++r) {
      const Eigen::RowVectorXd d = features.row(r) - mean.row(current(r));
      cov[static_cast<size_t>(current(r))] += d.transpose() * d;
    }
    std::vector<Eigen::MatrixXd> lower(static_cast<size_t>(clusters));  // Cholesky factors L
    Eigen::VectorXd constant(clusters);  // log prior - log det / 2
    for (int c = 0; c < clusters; ++c) {
      Eigen::MatrixXd& S = cov[static_cast<size_t>(c)];
      S /= static_cast<double>(count[static_cast<size_t>(c)]);
      S.diagonal().array() += params.regularisation;
      lower[static_cast<size_t>(c)] = Eigen::LLT<Eigen::MatrixXd>(S).matrixL();
      constant(c) = std::log(static_cast<double>(count[static_cast<size_t>(c)]) / static_cast<double>(n)) -
                    lower[static_cast<size_t>(c)].diagonal().array().log().sum();
    }
    // Assign: every row to its most likely cluster (-|L^-1 (x - mean)|^2 / 2 + constant).
    Eigen::VectorXi next(n);
    cosk::parallel_for(tbb::blocked_range<Eigen::Index>(0, n), [&](const tbb::blocked_range<Eigen::Index>& range) {
      std::vector<double> z(static_cast<size_t>(p));
      for (Eigen::Index r = range.begin(); r < range.end(); ++r) {
        double best = -std::numeric_limits<double>::infinity();
        int arg = current(r);
        for (int c = 0; c < clusters; ++c) {
          const Eigen::MatrixXd& L = lower[static_cast<size_t>(c)];
          double norm2 = 0.0;
          for (Eigen::Index i = 0; i < p; ++i) {  // forward substitution L z = x - mean
            double v = features(r, i) - mean(c, i);
            for (Eigen::Index j = 0; j < i; ++j) v -= L(i, j) * z[static_cast<size_t>(j)];
            z[static_cast<size_t>(i)] = v / L(i, i);
            norm2 += z[static_cast<size_t>(i)] * z[static_cast<size_t>(i)];
          }
          const double ll = constant(c) - 0.5 * norm2;
          if (ll > best) {
            best = ll;
            arg = c;
          }
        }
        next(r) = arg;
      }
    });
    if (next == current) break;
    std::vector<Eigen::Index> next_count(static_cast<size_t>(clusters), 0);
    for (Eigen::Index r = 0; r < n; ++r) ++next_count[static_cast<size_t>(next(r))];
    bool starved = false;
    for (Eigen::Index c : next_count) starved = starved || c < p + 1;
    if (starved) break;  // keep every cluster: stop at the last partition
    current = std::move(next);
  }
  return renumber_by_first_row(current, clusters);
}

double classification_log_likelihood(const Eigen::MatrixXd& features, const Eigen::VectorXi& labels,
                                     int clusters, double regularisation) {
  if (labels.size() != features.rows() || clusters < 1 || !(regularisation > 0))
    throw InvalidInput("classification_log_likelihood: labels and rows differ, clusters < 1 or "
                       "regularisation <= 0");
  const Eigen::Index n = features.rows();
  double total = 0.0;
  for (int c = 0; c < clusters; ++c) {
    std::vector<Eigen::Index> rows;
    for (Eigen::Index r = 0; r < n; ++r)
      if (labels(r) == c) rows.push_back(r);
    if (rows.empty()) continue;
    const Eigen::MatrixXd x = features(rows, Eigen::all);
    const Eigen::RowVectorXd mean = x.colwise().mean();
    const Eigen::MatrixXd d = x.rowwise() - mean;
    Eigen::MatrixXd S = d.transpose() * d / static_cast<double>(rows.size());
    S.diagonal().array() += regularisation;
    const Eigen::LLT<Eigen::MatrixXd> llt(S);
    const Eigen::MatrixXd L = llt.matrixL();
    const double logdet = 2.0 * L.diagonal().array().log().sum();
    const Eigen::MatrixXd z = L.triangularView<Eigen::Lower>().solve(d.transpose());
    total += static_cast<double>(rows.size()) *
                 (std::log(static_cast<double>(rows.size()) / static_cast<double>(n)) - 0.5 * logdet) -
             0.5 * z.squaredNorm();
  }
  return total;
}

}  // namespace cosk
