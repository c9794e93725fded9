#include <cosk/skeleton/skeleton_topology.h>

#include <cosk/core/errors.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <string>
#include <utility>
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

Eigen::VectorXd edge_tip_distance(const Skeleton& skeleton) {
  const SkeletonTopology topology = skeleton_topology(skeleton);  // validates the edges
  const Eigen::Index nn = skeleton.nodes.rows(), ne = skeleton.edges.rows();
  std::vector<std::vector<std::pair<int, double>>> adjacent(static_cast<size_t>(nn));
  Eigen::VectorXd length(ne);
  for (Eigen::Index e = 0; e < ne; ++e) {
    const int a = skeleton.edges(e, 0), b = skeleton.edges(e, 1);
    length(e) = (skeleton.nodes.row(a) - skeleton.nodes.row(b)).norm();
    adjacent[static_cast<size_t>(a)].emplace_back(b, length(e));
    adjacent[static_cast<size_t>(b)].emplace_back(a, length(e));
  }
  // Dijkstra from every leaf at once; ties pop by node index, so the result is deterministic.
  constexpr double unreached = std::numeric_limits<double>::infinity();
  std::vector<double> dist(static_cast<size_t>(nn), unreached);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  for (Eigen::Index v = 0; v < nn; ++v)
    if (topology.degree(v) == 1) {
      dist[static_cast<size_t>(v)] = 0.0;
      queue.emplace(0.0, static_cast<int>(v));
    }
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > dist[static_cast<size_t>(v)]) continue;
    for (const auto& [w, l] : adjacent[static_cast<size_t>(v)])
      if (d + l < dist[static_cast<size_t>(w)]) {
        dist[static_cast<size_t>(w)] = d + l;
        queue.emplace(d + l, w);
      }
  }
  Eigen::VectorXd out(ne);
  double largest = 0.0;
  for (Eigen::Index e = 0; e < ne; ++e) {
    const double a = dist[static_cast<size_t>(skeleton.edges(e, 0))];
    const double b = dist[static_cast<size_t>(skeleton.edges(e, 1))];
    out(e) = std::min(a, b) + 0.5 * length(e);  // the midpoint, reached through the nearer end
    if (std::isfinite(out(e))) largest = std::max(largest, out(e));
  }
  for (Eigen::Index e = 0; e < ne; ++e)
    out(e) = std::isfinite(out(e)) && largest > 0 ? out(e) / largest : 1.0;
  return out;
}

}  // namespace cosk
