#include <cosk/core/errors.h>
#include <cosk/family/kmeans.h>

#include "family/detail/splitmix.h"

#include <tbb/blocked_range.h>
#include <cosk/core/parallel_for.h>

#include <limits>
#include <string>
#include <vector>

namespace cosk {
namespace {

struct Run {
  Eigen::VectorXi labels;
  Eigen::MatrixXd centroids;
  double inertia = std::numeric_limits<double>::infinity();
};

// Nearest centroid of every row (ties: lowest index) and its squared distance.
void assign(const Eigen::MatrixXd& X, const Eigen::MatrixXd& C, Eigen::VectorXi& labels,
            Eigen::VectorXd& dist2) {
  cosk::parallel_for(tbb::blocked_range<Eigen::Index>(0, X.rows(), 512),
                    [&](const tbb::blocked_range<Eigen::Index>& range) {
                      for (Eigen::Index i = range.begin(); i < range.end(); ++i) {
                        double best = std::numeric_limits<double>::infinity();
                        int arg = 0;
                        for (Eigen::Index c = 0; c < C.rows(); ++c) {
                          const double d = (X.row(i) - C.row(c)).squaredNorm();
                          if (d < best) {
                            best = d;
                            arg = static_cast<int>(c);
                          }
                        }
                        labels(i) = arg;
                        dist2(i) = best;
                      }
                    });
}

Eigen::MatrixXd seed_plus_plus(const Eigen::MatrixXd& X, int k, detail::SplitMix64& rng) {
  const Eigen::Index n = X.rows();
  Eigen::MatrixXd C(k, X.cols());
  C.row(0) = X.row(static_cast<Eigen::Index>(rng.below(static_cast<std::uint64_t>(n))));
  Eigen::VectorXd d2 = (X.rowwise() - C.row(0)).rowwise().squaredNorm();
  for (int c = 1; c < k; ++c) {
    double total = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) total += d2(i);
    Eigen::Index pick = n - 1;
    if (total > 0.0) {
      const double target = rng.uniform() * total;
      double acc = 0.0;
      for (Eigen::Index i = 0; i < n; ++i) {
        acc += d2(i);
        if (acc > target && d2(i) > 0.0) {
          pick = i;
          break;
        }
      }
    } else {
      pick = static_cast<Eigen::Index>(rng.below(static_cast<std::uint64_t>(n)));
    }
    C.row(c) = X.row(pick);
    d2 = d2.cwiseMin((X.rowwise() - C.row(c)).rowwise().squaredNorm());
  }
  return C;
}

Run lloyd(const Eigen::MatrixXd& X, Eigen::MatrixXd C, int max_iterations) {
  const Eigen::Index n = X.rows();
  const Eigen::Index k = C.rows();
  Run run;
  run.labels = Eigen::VectorXi::Constant(n, -1);
  Eigen::VectorXi labels(n);
  Eigen::VectorXd dist2(n);
  for (int it = 0; it < max_iterations; ++it) {
    assign(X, C, labels, dist2);
    // re-seed emptied clusters at the farthest rows (one per empty cluster, lowest index first)
    std::vector<Eigen::Index> count(static_cast<size_t>(k), 0);
    for (Eigen::Index i = 0; i < n; ++i) ++count[static_cast<size_t>(labels(i))];
    for (Eigen::Index c = 0; c < k; ++c) {
      if (count[static_cast<size_t>(c)] > 0) continue;
      Eigen::Index far = 0;
      dist2.maxCoeff(&far);
      if (dist2(far) <= 0.0) break;  // fewer distinct rows than clusters
      --count[static_cast<size_t>(labels(far))];
      labels(far) = static_cast<int>(c);
      dist2(far) = 0.0;
      count[static_cast<size_t>(c)] = 1;
    }
    const bool stable = (labels.array() == run.labels.array()).all();
    run.labels = labels;
    // fixed-order centroid update
    Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(k, X.cols());
    for (Eigen::Index i = 0; i < n; ++i) sum.row(labels(i)) += X.row(i);
    for (Eigen::Index c = 0; c < k; ++c)
      if (count[static_cast<size_t>(c)] > 0)
        C.row(c) = sum.row(c) / static_cast<double>(count[static_cast<size_t>(c)]);
    if (stable) break;
  }
  assign(X, C, labels, dist2);
  run.labels = labels;
  run.centroids = C;
  run.inertia = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) run.inertia += dist2(i);
  return run;
}

}  // namespace

KMeansResult kmeans(const Eigen::MatrixXd& X, const KMeansParams& params) {
  if (params.clusters < 1 || params.clusters > X.rows())
    throw InvalidInput("kmeans: clusters must be in [1, " + std::to_string(X.rows()) + "], got " +
                       std::to_string(params.clusters));
  if (params.restarts < 1 || params.max_iterations < 1)
    throw InvalidInput("kmeans: restarts and max_iterations must be >= 1");
  if (!X.allFinite()) throw InvalidInput("kmeans: the points contain a non-finite value");

  Eigen::MatrixXd P = X;
  if (params.normalize_rows) {
    for (Eigen::Index i = 0; i < P.rows(); ++i) {
      const double norm = P.row(i).norm();
      if (norm > 0.0) P.row(i) /= norm;
    }
  }
  detail::SplitMix64 stream(params.seed);
  Run best;
  for (int r = 0; r < params.restarts; ++r) {
    detail::SplitMix64 rng(stream.next());
    Run run = lloyd(P, seed_plus_plus(P, params.clusters, rng), params.max_iterations);
    if (run.inertia < best.inertia) best = std::move(run);
  }

  // clusters numbered by their smallest member row
  std::vector<int> rename(static_cast<size_t>(params.clusters), -1);
  int next = 0;
  for (Eigen::Index i = 0; i < best.labels.size(); ++i) {
    int& id = rename[static_cast<size_t>(best.labels(i))];
    if (id < 0) id = next++;
  }
  for (int& id : rename)
    if (id < 0) id = next++;  // clusters left empty (fewer distinct rows than k)
  KMeansResult out;
  out.labels.resize(best.labels.size());
  for (Eigen::Index i = 0; i < best.labels.size(); ++i)
    out.labels(i) = rename[static_cast<size_t>(best.labels(i))];
  out.centroids.resize(params.clusters, P.cols());
  for (int c = 0; c < params.clusters; ++c) out.centroids.row(rename[static_cast<size_t>(c)]) =
      best.centroids.row(c);
  out.inertia = best.inertia;
  return out;
}

}  // namespace cosk
