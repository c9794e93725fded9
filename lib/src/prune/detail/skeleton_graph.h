#pragma once
// Helpers shared by the two pruning steps: incidence, normalised lengths, the angle term b_hat
// of Eq. 6 of Xu et al., "Co-skeletons", and input checks.

#include <cosk/core/errors.h>
#include <cosk/core/types.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace cosk::detail {

inline void check_skeleton(const Skeleton& s, const Eigen::VectorXi& labels, const char* step) {
  const Eigen::Index n = s.nodes.rows();
  if (!s.nodes.allFinite())
    throw InvalidInput(std::string(step) + ": skeleton node positions are not finite");
  if (labels.size() != s.edges.rows())
    throw InvalidInput(std::string(step) + ": " + std::to_string(labels.size()) +
                       " labels for " + std::to_string(s.edges.rows()) + " skeleton edges");
  for (Eigen::Index e = 0; e < s.edges.rows(); ++e) {
    const int a = s.edges(e, 0), b = s.edges(e, 1);
    if (a < 0 || b < 0 || a >= n || b >= n || a == b)
      throw InvalidInput(std::string(step) + ": skeleton edge " + std::to_string(e) +
                         " has bad node indices (" + std::to_string(a) + ", " +
                         std::to_string(b) + ") for " + std::to_string(n) + " nodes");
    if (labels(e) < -1)
      throw InvalidInput(std::string(step) + ": edge " + std::to_string(e) + " has label " +
                         std::to_string(labels(e)) + " (labels are >= 0, or -1 for unknown)");
  }
}

/// incident[n] = edges at node n, in ascending edge order.
inline std::vector<std::vector<int>> incident_edges(const Skeleton& s) {
  std::vector<std::vector<int>> incident(static_cast<size_t>(s.nodes.rows()));
  for (Eigen::Index e = 0; e < s.edges.rows(); ++e) {
    incident[static_cast<size_t>(s.edges(e, 0))].push_back(static_cast<int>(e));
    incident[static_cast<size_t>(s.edges(e, 1))].push_back(static_cast<int>(e));
  }
  return incident;
}

/// Length of every edge divided by the longest one (all 0 when every edge has length 0).
inline std::vector<double> normalised_lengths(const Skeleton& s) {
  std::vector<double> l(static_cast<size_t>(s.edges.rows()));
  double longest = 0.0;
  for (Eigen::Index e = 0; e < s.edges.rows(); ++e) {
    l[static_cast<size_t>(e)] = (s.nodes.row(s.edges(e, 0)) - s.nodes.row(s.edges(e, 1))).norm();
    longest = std::max(longest, l[static_cast<size_t>(e)]);
  }
  if (longest > 0.0)
    for (double& x : l) x /= longest;
  return l;
}

/// b_hat = (1 + cos beta) / 2 for the angle beta at `shared` between the directions from it to
/// `a` and to `b` (a straight continuation, beta = pi, gives 0; folding back gives 1). A
/// zero-length direction counts as straight.
inline double b_hat(const MatX3d& nodes, int shared, int a, int b) {
  const Vec3 u = nodes.row(a) - nodes.row(shared);
  const Vec3 v = nodes.row(b) - nodes.row(shared);
  const double nu = u.norm(), nv = v.norm();
  if (nu <= 0.0 || nv <= 0.0) return 0.0;
  const double cosine = std::clamp(u.dot(v) / (nu * nv), -1.0, 1.0);
  return 0.5 * (1.0 + cosine);
}

}  // namespace cosk::detail
