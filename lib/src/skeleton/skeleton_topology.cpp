#include <cosk/skeleton/skeleton_topology.h>

#include <cosk/core/errors.h>

#include <numeric>
#include <string>
#include <vector>

namespace cosk {

SkeletonTopology skeleton_topology(const Skeleton& skeleton) {
  const auto n = static_cast<int>(skeleton.nodes.rows());
  SkeletonTopology t;
  t.degree = Eigen::VectorXi::Zero(n);
  std::vector<int> parent(static_cast<size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&](int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  int merged = 0;
  for (Eigen::Index e = 0; e < skeleton.edges.rows(); ++e) {
    const int a = skeleton.edges(e, 0), b = skeleton.edges(e, 1);
    if (a < 0 || b < 0 || a >= n || b >= n || a == b)
      throw InvalidInput("skeleton_topology: edge " + std::to_string(e) + " (" +
                         std::to_string(a) + ", " + std::to_string(b) + ") is invalid for " +
                         std::to_string(n) + " nodes");
    ++t.degree(a);
    ++t.degree(b);
    const int ra = root(a), rb = root(b);
    if (ra != rb) {
      parent[ra] = rb;
      ++merged;
    }
  }
  t.components = n - merged;
  t.cycles = static_cast<int>(skeleton.edges.rows()) - n + t.components;
  for (int v = 0; v < n; ++v) {
    const int d = t.degree(v);
    if (d == 0) ++t.isolated;
    else if (d == 1) ++t.leaves;
    else if (d == 2) ++t.joints;
    else ++t.branch_nodes;
  }
  return t;
}

}  // namespace cosk
