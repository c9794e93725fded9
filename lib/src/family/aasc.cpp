#include <cosk/core/errors.h>
#include <cosk/family/aasc.h>

#include "family/detail/huge_pages.h"
#include "family/detail/splitmix.h"

#include <Spectra/SymEigsSolver.h>
#include <tbb/blocked_range.h>
#include <cosk/core/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace cosk {
namespace {

constexpr int K = descriptor_count;
using Weights = std::array<double, K>;

// y = diag(s) W diag(s) x, row by row (each output entry computed independently). Dense: W is
// the aggregated matrix. Sparse: W = sum_k alpha_k W_k is never formed (it would be a second copy
// of the five kNN graphs); each row sums its alpha-weighted W_k rows, in k order.
class NormalisedAffinityOp {
 public:
  using Scalar = double;
  using Sparse = Eigen::SparseMatrix<double, Eigen::RowMajor>;

  NormalisedAffinityOp(const Eigen::MatrixXd* dense, const std::array<Sparse, K>* sparse,
                       const Weights& alpha, const Eigen::VectorXd& scale)
      : dense_(dense), sparse_(sparse), alpha_(alpha), scale_(scale), z_(scale.size()) {}

  [[nodiscard]] Eigen::Index rows() const { return scale_.size(); }
  [[nodiscard]] Eigen::Index cols() const { return scale_.size(); }

  void perform_op(const double* x_in, double* y_out) const {
    const Eigen::Index n = scale_.size();
    for (Eigen::Index i = 0; i < n; ++i) z_(i) = scale_(i) * x_in[i];
    cosk::parallel_for(tbb::blocked_range<Eigen::Index>(0, n, 256),
                      [&](const tbb::blocked_range<Eigen::Index>& range) {
                        for (Eigen::Index i = range.begin(); i < range.end(); ++i) {
                          double acc = 0.0;
                          if (dense_ != nullptr) {
                            acc = dense_->col(i).dot(z_);  // symmetric: column i = row i
                          } else {
                            for (int k = 0; k < K; ++k) {
                              if (!(alpha_[k] > 0.0)) continue;
                              double row = 0.0;
                              for (Sparse::InnerIterator it((*sparse_)[k], i); it; ++it)
                                row += it.value() * z_(it.col());
                              acc += alpha_[k] * row;
                            }
                          }
                          y_out[i] = scale_(i) * acc;
                        }
                      });
  }

 private:
  const Eigen::MatrixXd* dense_;
  const std::array<Sparse, K>* sparse_;
  Weights alpha_;
  Eigen::VectorXd scale_;
  mutable Eigen::VectorXd z_;
};

struct Embedding {
  Eigen::MatrixXd U;  // orthonormal eigenvectors of D^-1/2 W D^-1/2
  Eigen::MatrixXd F;  // D^-1/2 U
  Eigen::VectorXd laplacian_eigenvalues;
};

Embedding embed(const Affinities& A, const Weights& alpha,
                const std::array<Eigen::VectorXd, K>& degrees, const Eigen::MatrixXd* warm,
                const AascParams& params, Eigen::MatrixXd& dense_W) {
  const Eigen::Index m = A.rows;
  Eigen::VectorXd degree = Eigen::VectorXd::Zero(m);
  for (int k = 0; k < K; ++k) degree += alpha[k] * degrees[k];
  const double regulariser = 1e-12 * std::max(degree.mean(), 1e-300);
  const Eigen::VectorXd scale = (degree.array() + regulariser).rsqrt().matrix();

  if (!A.is_sparse) {
    if (dense_W.rows() != m) {  // the buffer is reused across iterations
      dense_W.resize(m, m);
      detail::advise_huge_pages(dense_W.data(), static_cast<size_t>(dense_W.size()) * sizeof(double));
    }
    // column by column (one pass over the buffer instead of six), in k order as before
    cosk::parallel_for(tbb::blocked_range<Eigen::Index>(0, m, 32),
                       [&](const tbb::blocked_range<Eigen::Index>& range) {
                         for (Eigen::Index j = range.begin(); j < range.end(); ++j) {
                           auto col = dense_W.col(j);
                           col.setZero();
                           for (int k = 0; k < K; ++k)
                             if (alpha[k] > 0.0) col += alpha[k] * A.dense[k].col(j);
                         }
                       });
  }
  NormalisedAffinityOp op(A.is_sparse ? nullptr : &dense_W, A.is_sparse ? &A.sparse : nullptr,
                          alpha, scale);

  const int nev = params.clusters;
  const int ncv = static_cast<int>(std::min<Eigen::Index>(m, std::max(2 * nev + 10, 30)));
  Spectra::SymEigsSolver<NormalisedAffinityOp> solver(op, nev, ncv);
  Eigen::VectorXd start(m);
  detail::SplitMix64 rng(0x5eed5eedULL);
  for (Eigen::Index i = 0; i < m; ++i) start(i) = rng.uniform() - 0.5;
  if (warm != nullptr) {
    // warm start in the previous subspace, with a little of the fixed vector so the Krylov space
    // is not exactly invariant
    start *= 0.01 / std::sqrt(static_cast<double>(m));
    for (Eigen::Index c = 0; c < warm->cols(); ++c) start += warm->col(c);
  }
  solver.init(start.data());
  solver.compute(Spectra::SortRule::LargestAlge, params.eigen_max_restarts, params.eigen_tolerance,
                 Spectra::SortRule::LargestAlge);
  if (solver.info() != Spectra::CompInfo::Successful)
    throw SolverError("aasc: Lanczos eigen-solve of the aggregated affinity (" +
                      std::to_string(m) + " edges, " + std::to_string(nev) +
                      " eigenvectors) did not converge");

  Embedding out;
  out.U = solver.eigenvectors();
  const Eigen::VectorXd mu = solver.eigenvalues();  // descending
  out.laplacian_eigenvalues = (1.0 - mu.array()).matrix();
  for (Eigen::Index c = 0; c < out.U.cols(); ++c) {
    Eigen::Index arg = 0;
    out.U.col(c).cwiseAbs().maxCoeff(&arg);  // first index of the largest magnitude
    if (out.U(arg, c) < 0.0) out.U.col(c) *= -1.0;
  }
  out.F = scale.asDiagonal() * out.U;
  return out;
}

// sum_k beta_k^2 c_k for a candidate, +inf when it violates beta >= 0, sum beta = 1 or
// sum beta^2 s = 1.
double candidate_objective(const Weights& beta, const Weights& c, const Weights& s) {
  double sum = 0.0, constraint = 0.0, objective = 0.0;
  for (int k = 0; k < K; ++k) {
    if (!(beta[k] >= -1e-12) || !std::isfinite(beta[k]))
      return std::numeric_limits<double>::infinity();
    sum += beta[k];
    constraint += beta[k] * beta[k] * s[k];
    objective += beta[k] * beta[k] * c[k];
  }
  if (std::abs(sum - 1.0) > 1e-8 || std::abs(constraint - 1.0) > 1e-8)
    return std::numeric_limits<double>::infinity();
  return objective;
}

// Roots of g(mu) = sum s_k / t_k^2 - (sum 1/t_k)^2, t_k = c_k - mu s_k, on the two intervals
// where all t_k share a sign (otherwise some beta_k = lambda / t_k is negative).
std::vector<double> lagrange_roots(const std::vector<int>& support, const Weights& c,
                                   const Weights& s) {
  double r_min = std::numeric_limits<double>::infinity();
  double r_max = -r_min;
  for (int k : support) {
    r_min = std::min(r_min, c[k] / s[k]);
    r_max = std::max(r_max, c[k] / s[k]);
  }
  const auto g = [&](double mu) {
    double a = 0.0, b = 0.0;
    for (int k : support) {
      const double t = c[k] - mu * s[k];
      a += s[k] / (t * t);
      b += 1.0 / t;
    }
    return (a - b * b) * mu * mu / (1.0 + mu * mu);  // same roots, bounded at infinity
  };
  std::vector<double> roots;
  for (int side = 0; side < 2; ++side) {
    // mu = r_min - e^u (side 0) or r_max + e^u (side 1)
    const auto mu_of = [&](double u) { return side == 0 ? r_min - std::exp(u) : r_max + std::exp(u); };
    constexpr int samples = 800;
    constexpr double u_lo = -30.0, u_hi = 30.0;
    double u_prev = u_lo, g_prev = g(mu_of(u_lo));
    for (int i = 1; i <= samples; ++i) {
      const double u = u_lo + (u_hi - u_lo) * i / samples;
      const double gu = g(mu_of(u));
      if (std::isfinite(g_prev) && std::isfinite(gu) && ((g_prev <= 0.0) != (gu <= 0.0))) {
        double lo = u_prev, hi = u, glo = g_prev;
        for (int it = 0; it < 200 && hi - lo > 1e-15 * (1.0 + std::abs(lo)); ++it) {
          const double mid = 0.5 * (lo + hi);
          const double gm = g(mu_of(mid));
          if ((gm <= 0.0) == (glo <= 0.0)) {
            lo = mid;
            glo = gm;
          } else {
            hi = mid;
          }
        }
        roots.push_back(mu_of(0.5 * (lo + hi)));
      }
      u_prev = u;
      g_prev = gu;
    }
  }
  return roots;
}

// The alpha-step: best feasible beta = sqrt(alpha) for fixed c, s (see aasc.h).
Weights best_beta(const Weights& c, const Weights& s, const Weights& current) {
  Weights best = current;
  double best_value = candidate_objective(current, c, s);
  const auto consider = [&](Weights beta) {
    const double v = candidate_objective(beta, c, s);
    if (v < best_value - 1e-12 * std::max(1.0, std::abs(best_value))) {
      for (double& b : beta) b = std::max(b, 0.0);  // round-off below zero
      best_value = v;
      best = beta;
    }
  };
  for (int mask = 1; mask < (1 << K); ++mask) {
    std::vector<int> support;
    bool usable = true;
    for (int k = 0; k < K; ++k) {
      if ((mask >> k) & 1) {
        support.push_back(k);
        if (!(s[k] > 0.0)) usable = false;
      }
    }
    if (!usable) continue;
    Weights beta{};
    if (support.size() == 1) {
      beta[support[0]] = 1.0;
      consider(beta);
    } else if (support.size() == 2) {
      // beta_i + beta_j = 1, beta_i^2 s_i + beta_j^2 s_j = 1: a quadratic in beta_i
      const int i = support[0], j = support[1];
      const double qa = s[i] + s[j], qb = -2.0 * s[j], qc = s[j] - 1.0;
      const double disc = qb * qb - 4.0 * qa * qc;
      if (disc < 0.0) continue;
      for (double sign : {-1.0, 1.0}) {
        beta = {};
        beta[i] = (-qb + sign * std::sqrt(disc)) / (2.0 * qa);
        beta[j] = 1.0 - beta[i];
        consider(beta);
      }
    } else {
      for (double mu : lagrange_roots(support, c, s)) {
        double inv_sum = 0.0;
        for (int k : support) inv_sum += 1.0 / (c[k] - mu * s[k]);
        beta = {};
        for (int k : support) beta[k] = 1.0 / ((c[k] - mu * s[k]) * inv_sum);
        consider(beta);
      }
    }
  }
  return best;
}

}  // namespace

AascResult aasc(const Affinities& affinities, const AascParams& params) {
  const int m = affinities.rows;
  if (params.clusters < 1 || params.clusters >= m)
    throw InvalidInput("aasc: clusters must be in [1, " + std::to_string(m - 1) + "], got " +
                       std::to_string(params.clusters));
  if (params.max_iterations < 1)
    throw InvalidInput("aasc: max_iterations must be >= 1");
  for (int k = 0; k < K; ++k) {
    const Eigen::Index r = affinities.is_sparse ? affinities.sparse[k].rows()
                                                : affinities.dense[k].rows();
    if (r != m) throw InvalidInput("aasc: affinity matrix " + std::string(descriptor_names[k]) +
                                   " has " + std::to_string(r) + " rows, expected " +
                                   std::to_string(m));
  }

  std::array<Eigen::VectorXd, K> degrees;
  for (int k = 0; k < K; ++k)
    degrees[k] = affinities.is_sparse ? Eigen::VectorXd(affinities.sparse[k] *
                                                        Eigen::VectorXd::Ones(m))
                                      : Eigen::VectorXd(affinities.dense[k].rowwise().sum());

  Weights beta;
  beta.fill(1.0 / K);
  const auto alpha_of = [](const Weights& b) {
    Weights a;
    for (int k = 0; k < K; ++k) a[k] = b[k] * b[k];
    return a;
  };

  AascResult result;
  Embedding current;
  Eigen::MatrixXd dense_W;
  bool have = false;
  for (int it = 1; it <= params.max_iterations; ++it) {
    Embedding next = embed(affinities, alpha_of(beta), degrees, have ? &current.U : nullptr, params,
                           dense_W);
    result.iterations = it;
    bool converged = false;
    if (have) {
      const double overlap = (current.U.transpose() * next.U).squaredNorm();
      converged = std::sqrt(std::max(0.0, params.clusters - overlap)) < params.tolerance;
    }
    current = std::move(next);
    have = true;
    if (converged || it == params.max_iterations) break;

    // alpha-step for fixed F
    Weights c{}, s{};
    double total = 0.0;
    const Eigen::VectorXd row_norm2 = current.F.rowwise().squaredNorm();
    const Weights alpha = alpha_of(beta);
    for (int k = 0; k < K; ++k) {
      Eigen::MatrixXd WF(m, params.clusters);
      if (affinities.is_sparse) {
        for (int col = 0; col < params.clusters; ++col)  // matrix-vector: no packing of W
          WF.col(col).noalias() = affinities.sparse[k] * current.F.col(col);
      } else {
        // W_k is symmetric: row a of W_k F is column a of W_k times F, so W_k is read once (not
        // once per column of F), and each row is computed alone, whatever the thread count
        const Eigen::MatrixXd& W = affinities.dense[k];
        cosk::parallel_for(tbb::blocked_range<Eigen::Index>(0, m, 32),
                           [&](const tbb::blocked_range<Eigen::Index>& range) {
                             for (Eigen::Index a = range.begin(); a < range.end(); ++a)
                               WF.row(a).noalias() = W.col(a).transpose() * current.F;
                           });
      }
      s[k] = degrees[k].dot(row_norm2);
      c[k] = s[k] - current.F.cwiseProduct(WF).sum();
      total += alpha[k] * s[k];
    }
    if (!(total > 0.0)) break;
    for (int k = 0; k < K; ++k) {
      s[k] /= total;
      c[k] /= total;
    }
    const Weights updated = best_beta(c, s, beta);
    double change = 0.0;
    for (int k = 0; k < K; ++k) change = std::max(change, std::abs(updated[k] - beta[k]));
    if (change < 1e-12) break;
    beta = updated;
  }
  result.alpha = alpha_of(beta);
  result.F = std::move(current.F);
  result.eigenvalues = current.laplacian_eigenvalues;
  result.objective = result.eigenvalues.mean();
  return result;
}

}  // namespace cosk
