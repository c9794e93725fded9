#include <cosk/family/refine_clusters.h>

#include <cosk/core/errors.h>
#include <cosk/core/parallel_for.h>

#include <Eigen/Cholesky>
#include <tbb/blocked_range.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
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

/// The shape check shared by `histogram_means` and `histogram_quantiles`.
void check_histogram_rows(const char* who, const Eigen::MatrixXd& rows, int descriptors, int bins) {
  if (bins < 1 || descriptors < 1 || rows.cols() != static_cast<Eigen::Index>(descriptors) * bins)
    throw InvalidInput(std::string(who) + ": " + std::to_string(rows.cols()) + " columns, expected " +
                       std::to_string(descriptors) + " x " + std::to_string(bins) + " bins");
}

/// Every row's column of largest value (the first one on ties: the lower cluster index).
Eigen::VectorXi row_argmax(const Eigen::MatrixXd& scores) {
  Eigen::VectorXi out(scores.rows());
  for (Eigen::Index r = 0; r < scores.rows(); ++r) {
    Eigen::Index arg = 0;
    scores.row(r).maxCoeff(&arg);
    out(r) = static_cast<int>(arg);
  }
  return out;
}

/// Whether some cluster has fewer than `min_rows` rows.
bool some_cluster_below(const Eigen::VectorXi& labels, int clusters, Eigen::Index min_rows) {
  std::vector<Eigen::Index> count(static_cast<size_t>(clusters), 0);
  for (Eigen::Index r = 0; r < labels.size(); ++r) ++count[static_cast<size_t>(labels(r))];
  return std::any_of(count.begin(), count.end(), [&](Eigen::Index c) { return c < min_rows; });
}

/// The argument checks shared by `refine_clusters` and `mixture_em`.
void check_refine_inputs(const char* who, const Eigen::MatrixXd& features, const Eigen::VectorXi& labels,
                         int clusters, const RefineClustersParams& params,
                         const Eigen::MatrixXd& covariates) {
  const std::string name(who);
  const Eigen::Index n = features.rows();
  if (clusters < 1) throw InvalidInput(name + ": clusters must be >= 1");
  if (labels.size() != n)
    throw InvalidInput(name + ": " + std::to_string(labels.size()) + " labels for " +
                       std::to_string(n) + " rows");
  if (n > 0 && (labels.minCoeff() < 0 || labels.maxCoeff() >= clusters))
    throw InvalidInput(name + ": a label is outside [0, " + std::to_string(clusters) + ")");
  if (!features.allFinite()) throw InvalidInput(name + ": non-finite features");
  if (covariates.cols() > 0 && covariates.rows() != n)
    throw InvalidInput(name + ": " + std::to_string(covariates.rows()) + " covariate rows for " +
                       std::to_string(n) + " rows");
  if (!covariates.allFinite()) throw InvalidInput(name + ": non-finite covariates");
  if (params.max_iterations < 0 || !(params.regularisation > 0) ||
      !std::isfinite(params.regularisation) || params.mixture_iterations < 0 ||
      !(params.mixture_tolerance >= 0) || !(params.covariate_ridge >= 0) || !std::isfinite(params.covariate_ridge) ||
      !(params.covariance_pooling >= 0))  // NaN fails too; infinity: one shared covariance
    throw InvalidInput(name + ": iterations must be >= 0, regularisation > 0, tolerance, covariate_ridge and covariance_pooling >= 0");
}

/// A Gaussian component: mean (or, with covariates, regression coefficients), Cholesky factor
/// L of its covariance, log weight - log det / 2.
struct Component {
  Eigen::RowVectorXd mean;       ///< without covariates
  Eigen::MatrixXd coefficients;  ///< with covariates: `(1 + q) x p`, mean of row r = design.row(r) * B
  Eigen::MatrixXd lower;
  double constant = 0.0;
};

/// The rows minus their component's mean (`#rows x p`).
Eigen::MatrixXd residuals(const Component& k, const Eigen::MatrixXd& features, const Eigen::MatrixXd& design) {
  if (design.cols() == 0) return features.rowwise() - k.mean;
  return features - design * k.coefficients;
}

/// `[1 covariates]` (`#rows x (1 + q)`), or an empty matrix without covariates.
Eigen::MatrixXd design_matrix(const Eigen::MatrixXd& covariates, Eigen::Index rows) {
  if (covariates.cols() == 0) return {};
  Eigen::MatrixXd d(rows, 1 + covariates.cols());
  d.col(0).setOnes();
  d.rightCols(covariates.cols()) = covariates;
  return d;
}

/// log(weight * density) of every row (rows) under every component (columns), up to
/// -p/2 log(2 pi): constant - |L^-1 (x - mean)|^2 / 2. One blocked triangular solve per component
/// (no threads inside Eigen, so the values do not depend on the thread count).
Eigen::MatrixXd log_weighted_densities(const std::vector<Component>& components,
                                       const Eigen::MatrixXd& features, const Eigen::MatrixXd& design) {
  Eigen::MatrixXd out(features.rows(), static_cast<Eigen::Index>(components.size()));
  cosk::parallel_for(tbb::blocked_range<size_t>(0, components.size(), 1), [&](const tbb::blocked_range<size_t>& range) {
    for (size_t c = range.begin(); c < range.end(); ++c) {
      const Component& k = components[c];
      Eigen::MatrixXd z = residuals(k, features, design).transpose();  // p x n
      k.lower.triangularView<Eigen::Lower>().solveInPlace(z);
      out.col(static_cast<Eigen::Index>(c)) = (k.constant - 0.5 * z.colwise().squaredNorm().array()).transpose();
    }
  });
  return out;
}

/// Weighted least squares of `features` on `design` = [1 covariates] with weights `r` (sum
/// `w`), the slopes shrunk by `ridge` x w: solved on covariates centred at their weighted mean
/// (so the ridge leaves the intercept alone), returned for the uncentred design.
Eigen::MatrixXd regression_coefficients(const Eigen::MatrixXd& features, const Eigen::MatrixXd& design,
                                        const Eigen::VectorXd& r, double w, double ridge) {
  const Eigen::Index q = design.cols() - 1;
  const Eigen::RowVectorXd centre = (r.transpose() * design.rightCols(q)) / w;
  Eigen::MatrixXd centred(design.rows(), design.cols());
  centred.col(0).setOnes();
  centred.rightCols(q) = design.rightCols(q).rowwise() - centre;
  const Eigen::MatrixXd weighted = centred.array().colwise() * r.array();
  Eigen::MatrixXd normal = weighted.transpose() * centred;
  normal.diagonal().tail(q).array() += (1e-9 + ridge) * w;  // a covariate constant in the cluster: slope 0
  Eigen::MatrixXd b = normal.ldlt().solve(weighted.transpose() * features);
  b.row(0) -= centre * b.bottomRows(q);
  return b;
}

/// Components fitted to responsibilities `R` (#rows x clusters), or nothing when a component's
/// weight is below `min_weight` rows. With covariates (`design` non-empty) every component's
/// mean is a weighted least-squares regression on them. With `pseudo_rows` = k > 0 every
/// covariance is shrunk toward the pooled within-cluster covariance, as if k rows of it were
/// added: (1 - l) S_c + l S_pool with l = k / (w_c + k) (finite for any k, infinity included).
std::optional<std::vector<Component>> fit_components(const Eigen::MatrixXd& features,
                                                     const Eigen::MatrixXd& design,
                                                     const Eigen::MatrixXd& R,
                                                     const RefineClustersParams& params,
                                                     double min_weight, double pseudo_rows) {
  const Eigen::Index n = features.rows();
  const Eigen::VectorXd weight = R.colwise().sum().transpose();
  for (Eigen::Index c = 0; c < R.cols(); ++c)
    if (!(weight(c) >= min_weight)) return std::nullopt;
  std::vector<Component> out(static_cast<size_t>(R.cols()));
  std::vector<Eigen::MatrixXd> scatter(out.size());
  // components are independent: one task each, the same values at any thread count
  cosk::parallel_for(tbb::blocked_range<size_t>(0, out.size(), 1), [&](const tbb::blocked_range<size_t>& range) {
    for (size_t c = range.begin(); c < range.end(); ++c) {
      const auto col = static_cast<Eigen::Index>(c);
      const double w = weight(col);
      Component& g = out[c];
      if (design.cols() == 0) {
        g.mean = (R.col(col).transpose() * features) / w;
      } else {
        g.coefficients = regression_coefficients(features, design, R.col(col), w, params.covariate_ridge);
      }
      const Eigen::MatrixXd centred = residuals(g, features, design);
      scatter[c] = centred.transpose() * (centred.array().colwise() * R.col(col).array()).matrix();
    }
  });
  Eigen::MatrixXd pooled = Eigen::MatrixXd::Zero(features.cols(), features.cols());
  if (pseudo_rows > 0) {
    for (const Eigen::MatrixXd& S : scatter) pooled += S;  // in component order: deterministic
    pooled /= weight.sum();
  }
  std::vector<char> failed(out.size(), 0);
  cosk::parallel_for(tbb::blocked_range<size_t>(0, out.size(), 1), [&](const tbb::blocked_range<size_t>& range) {
    for (size_t c = range.begin(); c < range.end(); ++c) {
      const double w = weight(static_cast<Eigen::Index>(c));
      const double pooled_share = pseudo_rows > 0 ? 1.0 / (1.0 + w / pseudo_rows) : 0.0;
      Eigen::MatrixXd S = (1.0 - pooled_share) * (scatter[c] / w) + pooled_share * pooled;
      S.diagonal().array() += params.regularisation;
      const Eigen::LLT<Eigen::MatrixXd> llt(S);
      if (llt.info() != Eigen::Success || !S.allFinite()) {
        failed[c] = 1;
        continue;
      }
      out[c].lower = llt.matrixL();
      out[c].constant = std::log(w / static_cast<double>(n)) - out[c].lower.diagonal().array().log().sum();
    }
  });
  for (char f : failed)
    if (f) throw SolverError("refine_clusters: a cluster covariance is not positive definite");
  return out;
}

/// -p/2 log(2 pi) of a p-dimensional Gaussian density, per row.
double half_log_2pi(Eigen::Index p) {
  return 0.5 * static_cast<double>(p) * std::log(2.0 * 3.14159265358979323846);
}

/// Pseudo-rows of the pooled covariance per cluster: `covariance_pooling` x the mean cluster
/// weight n / C.
double pooling_rows(const RefineClustersParams& params, Eigen::Index rows, int clusters) {
  return params.covariance_pooling * static_cast<double>(rows) / static_cast<double>(clusters);
}

/// Rows a cluster needs: with its pseudo-rows k of the pooled covariance, p + 1 + q in all for a
/// covariance and its regression, and at least 2 + q of its own (the regression's 1 + q
/// coefficients and one residual). Without pooling: p + 1 + q.
Eigen::Index min_cluster_rows(const Eigen::MatrixXd& features, const Eigen::MatrixXd& covariates,
                              const RefineClustersParams& params, Eigen::Index rows, int clusters) {
  const Eigen::Index q = covariates.cols(), full = features.cols() + 1 + q;
  const double k = std::min(pooling_rows(params, rows, clusters), static_cast<double>(full));
  return std::max<Eigen::Index>(2 + q, full - static_cast<Eigen::Index>(std::floor(k)));
}

}  // namespace

Eigen::MatrixXd histogram_means(const Eigen::MatrixXd& rows, int descriptors, int bins) {
  check_histogram_rows("histogram_means", rows, descriptors, bins);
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

Eigen::MatrixXd histogram_quantiles(const Eigen::MatrixXd& rows, int descriptors, int bins,
                                    const std::vector<double>& probabilities) {
  check_histogram_rows("histogram_quantiles", rows, descriptors, bins);
  for (double q : probabilities)
    if (!(q >= 0.0 && q <= 1.0))
      throw InvalidInput("histogram_quantiles: probability " + std::to_string(q) + " outside [0, 1]");
  const Eigen::Index per = static_cast<Eigen::Index>(probabilities.size());
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(rows.rows(), descriptors * per);
  std::vector<double> cdf(static_cast<size_t>(bins));
  for (Eigen::Index r = 0; r < rows.rows(); ++r)
    for (int k = 0; k < descriptors; ++k) {
      double mass = 0.0;
      for (int b = 0; b < bins; ++b)
        cdf[static_cast<size_t>(b)] = (mass += rows(r, static_cast<Eigen::Index>(k) * bins + b));
      if (!(mass > 0)) continue;
      for (Eigen::Index j = 0; j < per; ++j) {
        const double target = probabilities[static_cast<size_t>(j)] * mass;
        int b = 0;
        while (b + 1 < bins && cdf[static_cast<size_t>(b)] < target) ++b;
        const double before = b > 0 ? cdf[static_cast<size_t>(b - 1)] : 0.0;
        const double in_bin = cdf[static_cast<size_t>(b)] - before;
        const double fraction = in_bin > 0 ? std::clamp((target - before) / in_bin, 0.0, 1.0) : 0.5;
        out(r, k * per + j) = (b + fraction) / bins;
      }
    }
  return out;
}

Eigen::VectorXi refine_clusters(const Eigen::MatrixXd& features, const Eigen::VectorXi& labels,
                                int clusters, const RefineClustersParams& params,
                                const Eigen::MatrixXd& covariates) {
  const Eigen::Index n = features.rows();
  check_refine_inputs("refine_clusters", features, labels, clusters, params, covariates);
  const Eigen::MatrixXd design = design_matrix(covariates, n);
  const Eigen::Index min_rows = min_cluster_rows(features, covariates, params, n, clusters);
  const double pseudo_rows = pooling_rows(params, n, clusters);

  Eigen::VectorXi current = labels;
  for (int it = 0; it < params.max_iterations; ++it) {
    // Fit: mean (or regression), covariance and prior of every cluster.
    Eigen::MatrixXd one_hot = Eigen::MatrixXd::Zero(n, clusters);
    for (Eigen::Index r = 0; r < n; ++r) one_hot(r, current(r)) = 1.0;
    const auto components =
        fit_components(features, design, one_hot, params, static_cast<double>(min_rows), pseudo_rows);
    if (!components) return renumber_by_first_row(current, clusters);
    // Assign: every row to its most likely cluster (ties: the lower index).
    Eigen::VectorXi next = row_argmax(log_weighted_densities(*components, features, design));
    if (next == current) break;
    if (some_cluster_below(next, clusters, min_rows)) break;  // keep every cluster: stop at the last partition
    current = std::move(next);
  }
  return renumber_by_first_row(current, clusters);
}

MixtureFit mixture_em(const Eigen::MatrixXd& features, const Eigen::VectorXi& labels, int clusters,
                      const RefineClustersParams& params, const Eigen::MatrixXd& covariates) {
  check_refine_inputs("mixture_em", features, labels, clusters, params, covariates);
  const Eigen::Index n = features.rows(), p = features.cols();
  const Eigen::MatrixXd design = design_matrix(covariates, n);
  const Eigen::Index min_rows = min_cluster_rows(features, covariates, params, n, clusters);
  const double min_weight = static_cast<double>(min_rows);
  const double pseudo_rows = pooling_rows(params, n, clusters);
  const double log_2pi_term = half_log_2pi(p);

  MixtureFit start{.labels = renumber_by_first_row(labels, clusters)};
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(n, clusters);  // responsibilities, one-hot at the start
  for (Eigen::Index r = 0; r < n; ++r) R(r, labels(r)) = 1.0;
  auto components = fit_components(features, design, R, params, min_weight, pseudo_rows);
  if (!components) {  // a start cluster empty or too small for a covariance: never preferred
    start.log_likelihood = -std::numeric_limits<double>::infinity();
    return start;
  }
  // E step: responsibilities (by log-sum-exp) into `resp`; returns the mixture log-likelihood.
  Eigen::VectorXd row_ll(n);
  const auto e_step = [&](const std::vector<Component>& mixture, Eigen::MatrixXd& resp) {
    resp = log_weighted_densities(mixture, features, design);
    for (Eigen::Index r = 0; r < n; ++r) {
      const double top = resp.row(r).maxCoeff();
      const double lse = top + std::log((resp.row(r).array() - top).exp().sum());
      resp.row(r) = (resp.row(r).array() - lse).exp();
      row_ll(r) = lse - log_2pi_term;
    }
    return row_ll.sum();  // Eigen's sum: a fixed order for a given n
  };
  start.log_likelihood = e_step(*components, R);  // the mixture fitted to the start partition
  if (params.mixture_iterations == 0) return start;

  // The covariance regularisation makes the M step a little off the maximum, so the likelihood
  // can dip: keep the best mixture seen, stop when an iteration gains less than the tolerance.
  Eigen::MatrixXd best_R = R;
  double best = start.log_likelihood, previous = start.log_likelihood;
  int best_iteration = 1;
  for (int it = 2; it <= params.mixture_iterations; ++it) {
    components = fit_components(features, design, R, params, min_weight, pseudo_rows);
    if (!components) break;  // a component is fading away: keep the best valid mixture
    Eigen::MatrixXd next;
    const double total = e_step(*components, next);
    if (total > best) {
      best = total;
      best_R = next;
      best_iteration = it;
    }
    if ((total - previous) / static_cast<double>(std::max<Eigen::Index>(n, 1)) < params.mixture_tolerance) break;
    previous = total;
    R = std::move(next);
  }

  const Eigen::VectorXi map = row_argmax(best_R);
  if (some_cluster_below(map, clusters, min_rows)) return start;  // a cluster would vanish: keep the start and its score
  return {.labels = renumber_by_first_row(map, clusters), .log_likelihood = best, .iterations = best_iteration};
}

double classification_log_likelihood(const Eigen::MatrixXd& features, const Eigen::VectorXi& labels,
                                     int clusters, const RefineClustersParams& params,
                                     const Eigen::MatrixXd& covariates) {
  check_refine_inputs("classification_log_likelihood", features, labels, clusters, params, covariates);
  const Eigen::Index n = features.rows();
  // the non-empty clusters, one-hot; each is fitted as in the refinement and its rows scored
  std::vector<Eigen::Index> column(static_cast<size_t>(clusters), -1), size(static_cast<size_t>(clusters), 0);
  Eigen::Index used = 0;
  for (Eigen::Index r = 0; r < n; ++r) {
    ++size[static_cast<size_t>(labels(r))];
    if (Eigen::Index& c = column[static_cast<size_t>(labels(r))]; c < 0) c = used++;
  }
  const Eigen::Index min_rows = min_cluster_rows(features, covariates, params, n, clusters);
  if (std::any_of(size.begin(), size.end(), [&](Eigen::Index k) { return k > 0 && k < min_rows; }))
    return -std::numeric_limits<double>::infinity();
  if (n == 0) return 0.0;
  Eigen::MatrixXd one_hot = Eigen::MatrixXd::Zero(n, used);
  for (Eigen::Index r = 0; r < n; ++r) one_hot(r, column[static_cast<size_t>(labels(r))]) = 1.0;
  const Eigen::MatrixXd design = design_matrix(covariates, n);
  const auto components =
      fit_components(features, design, one_hot, params, 1.0, pooling_rows(params, n, clusters));
  const Eigen::MatrixXd ll = log_weighted_densities(*components, features, design);
  double total = 0.0;
  for (Eigen::Index r = 0; r < n; ++r) total += ll(r, column[static_cast<size_t>(labels(r))]);
  return total - static_cast<double>(n) * half_log_2pi(features.cols());
}

}  // namespace cosk
