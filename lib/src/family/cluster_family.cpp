#include <cosk/core/errors.h>
#include <cosk/family/aasc.h>
#include <cosk/family/cluster_family.h>
#include <cosk/family/compute_affinities.h>
#include <cosk/family/kmeans.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace cosk {
namespace {

// W = sum_k alpha_k W_k, aggregated once for the merging (dense or sparse, as A is).
struct AggregatedAffinity {
  Eigen::MatrixXd dense;
  Eigen::SparseMatrix<double, Eigen::RowMajor> sparse;
  bool is_sparse = false;
};

AggregatedAffinity aggregate(const Affinities& A, const std::array<double, descriptor_count>& alpha) {
  AggregatedAffinity W;
  W.is_sparse = A.is_sparse;
  if (A.is_sparse) W.sparse.resize(A.rows, A.rows);
  else W.dense = Eigen::MatrixXd::Zero(A.rows, A.rows);
  for (int k = 0; k < descriptor_count; ++k) {
    if (!(alpha[k] > 0.0)) continue;
    if (A.is_sparse) W.sparse += alpha[k] * A.sparse[k];
    else W.dense += alpha[k] * A.dense[k];
  }
  return W;
}

// Association of every pair of clusters under `linkage`. O(nonzeros of W) per call.
Eigen::MatrixXd cluster_association(const AggregatedAffinity& W, const Eigen::VectorXi& labels,
                                    int clusters, MergeLinkage linkage) {
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(clusters, clusters);
  const auto visit = [&](auto&& f) {
    if (W.is_sparse) {
      for (Eigen::Index i = 0; i < W.sparse.outerSize(); ++i)
        for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(W.sparse, i); it; ++it)
          f(labels(i), labels(it.col()), it.value());
    } else {
      for (Eigen::Index j = 0; j < W.dense.cols(); ++j)
        for (Eigen::Index i = 0; i < W.dense.rows(); ++i) f(labels(i), labels(j), W.dense(i, j));
    }
  };
  if (linkage == MergeLinkage::single) {
    visit([&](int a, int b, double w) { S(a, b) = std::max(S(a, b), w); });
    return S;
  }
  visit([&](int a, int b, double w) { S(a, b) += w; });
  Eigen::VectorXd n = Eigen::VectorXd::Zero(clusters);
  for (Eigen::Index i = 0; i < labels.size(); ++i) n(labels(i)) += 1.0;
  Eigen::MatrixXd out(clusters, clusters);
  for (int a = 0; a < clusters; ++a)
    for (int b = 0; b < clusters; ++b)
      out(a, b) = linkage == MergeLinkage::average
                      ? S(a, b) / std::max(1.0, n(a) * n(b))
                      : S(a, b) / std::sqrt(std::max(S(a, a), 1e-300) * std::max(S(b, b), 1e-300));
  return out;
}

// Greedy agglomeration of `from` clusters into `to`: merge the most associated pair, recompute.
Eigen::VectorXi merge_clusters(const Affinities& A, const std::array<double, descriptor_count>& alpha,
                               Eigen::VectorXi labels, int from, int to, MergeLinkage linkage) {
  const AggregatedAffinity W = aggregate(A, alpha);
  for (int count = from; count > to; --count) {
    const Eigen::MatrixXd S = cluster_association(W, labels, count, linkage);
    int best_a = 0, best_b = 1;
    double best = -1.0;
    for (int a = 0; a < count; ++a)
      for (int b = a + 1; b < count; ++b)
        if (S(a, b) > best) {
          best = S(a, b);
          best_a = a;
          best_b = b;
        }
    for (Eigen::Index i = 0; i < labels.size(); ++i) {
      if (labels(i) == best_b) labels(i) = best_a;
      if (labels(i) > best_b) --labels(i);
    }
  }
  // number clusters by first member row, as kmeans does
  std::vector<int> renumber(static_cast<size_t>(to), -1);
  int next = 0;
  for (Eigen::Index i = 0; i < labels.size(); ++i) {
    int& r = renumber[static_cast<size_t>(labels(i))];
    if (r < 0) r = next++;
    labels(i) = r;
  }
  return labels;
}

// Whether the refinement models the tip-distance trend (RefineCovariate::automatic: when the
// family's skeletons are trees, with a tolerance for spurious loops; an unknown cycle count
// counts as a loop, so histograms from a custom step without it get plain Gaussians).
bool use_tip_covariate(const std::vector<EdgeHistograms>& shapes, const ClusterParams& params) {
  switch (params.refine_covariate) {
    case RefineCovariate::none: return false;
    case RefineCovariate::tip_distance: return true;
    case RefineCovariate::automatic: break;
  }
  std::size_t cyclic = 0;
  for (const EdgeHistograms& h : shapes) {
    if (h.tip_distance.size() != h.H.rows()) return false;
    if (h.skeleton_cycles != 0) ++cyclic;
  }
  return static_cast<double>(cyclic) <=
         params.tip_covariate_max_cyclic_share * static_cast<double>(shapes.size());
}

}  // namespace

FamilyClustering cluster_family(const std::vector<EdgeHistograms>& shapes,
                                const ClusterParams& params) {
  if (shapes.empty()) throw InvalidInput("cluster_family: no shapes");
  if (params.parts < 0 || params.max_parts < 2)
    throw InvalidInput("cluster_family: parts must be >= 0 and max_parts >= 2");
  if (!(params.tip_covariate_max_cyclic_share >= 0 && params.tip_covariate_max_cyclic_share <= 1))
    throw InvalidInput("cluster_family: tip_covariate_max_cyclic_share must be in [0, 1]");
  const int bins = shapes.front().bins;
  Eigen::Index total = 0, used = 0;
  for (size_t s = 0; s < shapes.size(); ++s) {
    const EdgeHistograms& h = shapes[s];
    const std::string name = "cluster_family: shape " + std::to_string(s);
    if (h.bins != bins || h.bins < 1 || h.H.cols() != descriptor_count * bins)
      throw InvalidInput(name + ": histograms with " + std::to_string(h.H.cols()) +
                         " columns, expected 5 x " + std::to_string(bins) + " bins");
    if (h.empty.size() != static_cast<size_t>(h.H.rows()))
      throw InvalidInput(name + ": empty flags for " + std::to_string(h.empty.size()) +
                         " edges, histograms for " + std::to_string(h.H.rows()));
    if (params.refine && params.refine_covariate != RefineCovariate::none &&
        h.tip_distance.size() != h.H.rows() &&
        !(params.refine_covariate == RefineCovariate::automatic && h.tip_distance.size() == 0))
      throw InvalidInput(name + ": tip distances for " + std::to_string(h.tip_distance.size()) +
                         " edges, histograms for " + std::to_string(h.H.rows()) +
                         " (the refinement's covariate)");
    total += h.H.rows();
    for (bool e : h.empty) used += e ? 0 : 1;
  }

  Eigen::MatrixXd rows(used, descriptor_count * bins);
  Eigen::Index r = 0;
  for (const EdgeHistograms& h : shapes)
    for (Eigen::Index e = 0; e < h.H.rows(); ++e)
      if (!h.empty[static_cast<size_t>(e)]) rows.row(r++) = h.H.row(e);

  if (std::none_of(params.use_descriptor.begin(), params.use_descriptor.end(),
                   [](bool u) { return u; }))
    throw InvalidInput("cluster_family: every descriptor is left out");
  Affinities A = compute_affinities(rows, {.dense_max_rows = params.dense_max_rows,
                                           .neighbours = params.neighbours,
                                           .kernel = params.kernel,
                                           .local_neighbour = params.local_neighbour,
                                           .sigma_scale = params.sigma_scale});
  for (int k = 0; k < descriptor_count; ++k) {
    if (params.use_descriptor[static_cast<size_t>(k)]) continue;
    if (A.is_sparse)
      A.sparse[static_cast<size_t>(k)] =
          Eigen::SparseMatrix<double, Eigen::RowMajor>(A.rows, A.rows);
    else
      A.dense[static_cast<size_t>(k)].setZero();
  }

  FamilyClustering out;
  int C = params.parts;
  if (C == 0) {
    const int count = static_cast<int>(std::min<Eigen::Index>(params.max_parts + 1, used - 1));
    if (count < 3)
      throw InvalidInput("cluster_family: too few edges (" + std::to_string(used) +
                         ") to suggest a number of parts");
    const AascResult probe = aasc(A, {.clusters = count, .max_iterations = 1});
    double best_gap = -1.0;
    for (int c = 2; c < count; ++c) {
      const double gap = probe.eigenvalues(c) - probe.eigenvalues(c - 1);
      if (gap > best_gap) {
        best_gap = gap;
        C = c;
      }
    }
    out.parts_suggested = true;
  }
  if (C >= used)
    throw InvalidInput("cluster_family: " + std::to_string(C) + " parts but only " +
                       std::to_string(used) + " non-empty edges");

  const int over = std::clamp(static_cast<int>(std::lround(params.overcluster * C)), C,
                              static_cast<int>(used - 1));
  const AascResult embedding = aasc(A, {.clusters = C, .max_iterations = params.max_iterations});
  KMeansResult km = kmeans(embedding.F, {.clusters = over,
                                         .restarts = params.kmeans_restarts,
                                         .seed = params.seed});
  if (over > C) {
    km.labels = merge_clusters(A, embedding.alpha, km.labels, over, C, params.linkage);
  }
  const bool tip_covariate = params.refine && use_tip_covariate(shapes, params);
  if (params.refine) {
    const std::vector<double> quartiles{0.25, 0.5, 0.75};
    const bool spread = params.refine_features == RefineFeatures::quartiles;
    const Eigen::Index per = spread ? static_cast<Eigen::Index>(quartiles.size()) : 1;
    const Eigen::MatrixXd all = spread ? histogram_quantiles(rows, descriptor_count, bins, quartiles)
                                       : histogram_means(rows, descriptor_count, bins);
    std::vector<Eigen::Index> in_use;  // the columns of the descriptors in use
    for (int k = 0; k < descriptor_count; ++k)
      if (params.use_descriptor[static_cast<size_t>(k)] && params.refine_descriptor[static_cast<size_t>(k)])
        for (Eigen::Index j = 0; j < per; ++j) in_use.push_back(k * per + j);
    const Eigen::MatrixXd features = all(Eigen::all, in_use);
    Eigen::MatrixXd covariates;  // rows in the order of `rows`
    if (tip_covariate) {
      covariates.resize(used, 1);
      Eigen::Index row = 0;
      for (const EdgeHistograms& h : shapes)
        for (Eigen::Index e = 0; e < h.H.rows(); ++e)
          if (!h.empty[static_cast<size_t>(e)]) covariates(row++, 0) = h.tip_distance(e);
    }
    // Classification EM, then (by default) mixture EM; the start whose result scores highest
    // on the last stage's own objective wins.
    const auto refine_from = [&](const Eigen::VectorXi& start) -> std::pair<Eigen::VectorXi, double> {
      Eigen::VectorXi labels = refine_clusters(features, start, C, params.refinement, covariates);
      if (params.refinement.mixture_iterations == 0)
        return {labels, classification_log_likelihood(features, labels, C, params.refinement, covariates)};
      MixtureFit mixture = mixture_em(features, labels, C, params.refinement, covariates);
      return {std::move(mixture.labels), mixture.log_likelihood};
    };
    auto [labels, best] = refine_from(km.labels);
    km.labels = std::move(labels);
    for (int s = 0; s < params.refine_starts; ++s) {
      const KMeansResult start = kmeans(features, {.clusters = C, .restarts = 1, .seed = params.seed + 1 + static_cast<std::uint64_t>(s)});
      auto [candidate, ll] = refine_from(start.labels);
      if (ll > best) {
        best = ll;
        km.labels = std::move(candidate);
      }
    }
  }

  out.alpha = embedding.alpha;
  out.parts = C;
  out.tip_covariate = tip_covariate;
  out.iterations = embedding.iterations;
  out.embedding = Eigen::MatrixXd::Zero(total, C);
  out.edge_labels.reserve(shapes.size());
  Eigen::Index row = 0, global = 0;
  for (const EdgeHistograms& h : shapes) {
    Eigen::VectorXi labels = Eigen::VectorXi::Constant(h.H.rows(), -1);
    for (Eigen::Index e = 0; e < h.H.rows(); ++e, ++global) {
      if (h.empty[static_cast<size_t>(e)]) continue;
      labels(e) = km.labels(row);
      out.embedding.row(global) = embedding.F.row(row);
      ++row;
    }
    out.edge_labels.push_back(std::move(labels));
  }
  return out;
}

}  // namespace cosk
