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

Eigen::VectorXi skeleton_branches(const Skeleton& skeleton) {
  const SkeletonTopology topology = skeleton_topology(skeleton);  // validates the edges
  const auto ne = static_cast<int>(skeleton.edges.rows());
  std::vector<int> parent(static_cast<size_t>(ne));
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&](int e) {
    while (parent[e] != e) e = parent[e] = parent[parent[e]];
    return e;
  };
  std::vector<int> first_edge_at(static_cast<size_t>(skeleton.nodes.rows()), -1);
  for (int e = 0; e < ne; ++e)
    for (int end = 0; end < 2; ++end) {
      const int v = skeleton.edges(e, end);
      if (topology.degree(v) != 2) continue;
      int& other = first_edge_at[static_cast<size_t>(v)];
      if (other < 0) {
        other = e;
      } else {
        const int a = root(e), b = root(other);
        parent[std::max(a, b)] = std::min(a, b);  // the root is the lowest edge
      }
    }
  Eigen::VectorXi branch(ne);
  std::vector<int> id(static_cast<size_t>(ne), -1);
  int next = 0;
  for (int e = 0; e < ne; ++e) {
    int& r = id[static_cast<size_t>(root(e))];
    if (r < 0) r = next++;
    branch(e) = r;
  }
  return branch;
}

}  // namespace cosk
