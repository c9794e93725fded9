#include <cosk/core/errors.h>
#include <cosk/prune/prune_semantic.h>

#include "prune/detail/skeleton_graph.h"

#include <cmath>
#include <limits>
#include <vector>

namespace cosk {
namespace {

struct Neighbour {
  int edge;
  double b;  // exp(-b_hat^2 / 2)
};

std::vector<std::vector<Neighbour>> edge_neighbours(const Skeleton& s) {
  const auto incident = detail::incident_edges(s);
  std::vector<std::vector<Neighbour>> out(static_cast<size_t>(s.edges.rows()));
  for (Eigen::Index i = 0; i < s.edges.rows(); ++i) {
    for (int end = 0; end < 2; ++end) {
      const int shared = s.edges(i, end);
      const int far_i = s.edges(i, 1 - end);
      for (int j : incident[static_cast<size_t>(shared)]) {
        if (j == i) continue;
        const int far_j = s.edges(j, 0) == shared ? s.edges(j, 1) : s.edges(j, 0);
        const double bh = detail::b_hat(s.nodes, shared, far_i, far_j);
        out[static_cast<size_t>(i)].push_back({j, std::exp(-0.5 * bh * bh)});
      }
    }
  }
  return out;
}

}  // namespace

Eigen::VectorXi prune_semantic(const Skeleton& skeleton, const Eigen::VectorXi& edge_labels,
                               const SemanticPruneParams& params) {
  detail::check_skeleton(skeleton, edge_labels, "prune_semantic");
  if (!(params.lambda >= 0.0) || !(params.fraction >= 0.0 && params.fraction <= 1.0))
    throw InvalidInput("prune_semantic: lambda must be >= 0 and fraction in [0, 1]");
  const int E = static_cast<int>(skeleton.edges.rows());
  const auto neighbours = edge_neighbours(skeleton);
  const std::vector<double> l = detail::normalised_lengths(skeleton);
  Eigen::VectorXi c = edge_labels;

  // Eq. 5; an unknown (-1) neighbour of a known edge neither agrees nor disagrees
  const auto score = [&](int i) {
    double k = params.lambda * l[static_cast<size_t>(i)];
    for (const Neighbour& n : neighbours[static_cast<size_t>(i)]) {
      if (c(i) >= 0 && c(n.edge) < 0) continue;
      k += n.b * l[static_cast<size_t>(n.edge)] * (c(i) == c(n.edge) ? 1.0 : -1.0);
    }
    return k;
  };

  // fill unknown labels from known neighbours, one ring per round
  for (bool changed = true; changed;) {
    changed = false;
    std::vector<double> K(static_cast<size_t>(E));
    for (int i = 0; i < E; ++i) K[static_cast<size_t>(i)] = score(i);
    Eigen::VectorXi next = c;
    for (int i = 0; i < E; ++i) {
      if (c(i) >= 0) continue;
      int best = -1;
      for (const Neighbour& n : neighbours[static_cast<size_t>(i)])
        if (c(n.edge) >= 0 &&
            (best < 0 || K[static_cast<size_t>(n.edge)] > K[static_cast<size_t>(best)] ||
             (K[static_cast<size_t>(n.edge)] == K[static_cast<size_t>(best)] && n.edge < best)))
          best = n.edge;
      if (best >= 0) {
        next(i) = c(best);
        changed = true;
      }
    }
    c = next;
  }

  std::vector<double> K(static_cast<size_t>(E));
  for (int i = 0; i < E; ++i) K[static_cast<size_t>(i)] = score(i);
  std::vector<bool> processed(static_cast<size_t>(E), false);
  const long steps = std::lround(params.fraction * E);
  for (long step = 0; step < steps; ++step) {
    int i = -1;
    for (int e = 0; e < E; ++e)
      if (!processed[static_cast<size_t>(e)] &&
          (i < 0 || K[static_cast<size_t>(e)] < K[static_cast<size_t>(i)]))
        i = e;
    if (i < 0) break;
    processed[static_cast<size_t>(i)] = true;
    int best = -1;
    for (const Neighbour& n : neighbours[static_cast<size_t>(i)]) {
      if (best < 0) {
        best = n.edge;
        continue;
      }
      const double kn = K[static_cast<size_t>(n.edge)], kb = K[static_cast<size_t>(best)];
      const bool own_n = c(n.edge) == c(i), own_b = c(best) == c(i);
      if (kn > kb || (kn == kb && own_n && !own_b) ||
          (kn == kb && own_n == own_b && n.edge < best))
        best = n.edge;
    }
    if (best < 0) continue;  // an isolated edge has nobody to agree with
    c(i) = c(best);  // the inherited score is replaced at once by the refreshed one
    K[static_cast<size_t>(i)] = score(i);
    for (const Neighbour& n : neighbours[static_cast<size_t>(i)])
      K[static_cast<size_t>(n.edge)] = score(n.edge);
  }
  return c;
}

}  // namespace cosk
