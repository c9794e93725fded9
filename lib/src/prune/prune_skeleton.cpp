#include <cosk/core/errors.h>
#include <cosk/prune/prune_skeleton.h>

#include "prune/detail/skeleton_graph.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace cosk {
namespace {

struct Graph {
  std::vector<std::array<int, 2>> ends;       // current endpoints per edge id (input ids)
  std::vector<bool> alive;                    // per edge id
  std::vector<int> edge_redirect;             // dead edge -> edge it merged into
  std::vector<std::vector<int>> incident;     // per node, current edge ids
  std::vector<int> node_redirect;             // removed node -> node its vertices went to
};

int other_end(const Graph& g, int e, int node) {
  return g.ends[static_cast<size_t>(e)][0] == node ? g.ends[static_cast<size_t>(e)][1]
                                                   : g.ends[static_cast<size_t>(e)][0];
}

int follow(const std::vector<int>& redirect, int x) {
  while (redirect[static_cast<size_t>(x)] >= 0) x = redirect[static_cast<size_t>(x)];
  return x;
}

}  // namespace

CoSkeleton prune_skeleton(const Skeleton& skeleton, const Eigen::VectorXi& edge_labels,
                          const SkeletonPruneParams& params) {
  detail::check_skeleton(skeleton, edge_labels, "prune_skeleton");
  if (!(params.fraction >= 0.0 && params.fraction <= 1.0))
    throw InvalidInput("prune_skeleton: fraction must be in [0, 1]");
  const int N = static_cast<int>(skeleton.nodes.rows());
  const int E = static_cast<int>(skeleton.edges.rows());
  for (Eigen::Index f = 0; f < skeleton.face_to_edge.size(); ++f)
    if (skeleton.face_to_edge(f) < 0 || skeleton.face_to_edge(f) >= E)
      throw InvalidInput("prune_skeleton: face " + std::to_string(f) + " maps to edge " +
                         std::to_string(skeleton.face_to_edge(f)) + " of " + std::to_string(E));
  for (Eigen::Index v = 0; v < skeleton.vertex_to_node.size(); ++v)
    if (skeleton.vertex_to_node(v) < 0 || skeleton.vertex_to_node(v) >= N)
      throw InvalidInput("prune_skeleton: vertex " + std::to_string(v) + " maps to node " +
                         std::to_string(skeleton.vertex_to_node(v)) + " of " + std::to_string(N));
  {
    std::set<std::pair<int, int>> seen;
    for (int e = 0; e < E; ++e) {
      const int a = skeleton.edges(e, 0), b = skeleton.edges(e, 1);
      if (!seen.insert({std::min(a, b), std::max(a, b)}).second)
        throw InvalidInput("prune_skeleton: duplicate skeleton edge " + std::to_string(e) + " (" +
                           std::to_string(a) + ", " + std::to_string(b) + ")");
    }
  }

  double longest = 0.0;
  for (int e = 0; e < E; ++e)
    longest = std::max(longest,
                       (skeleton.nodes.row(skeleton.edges(e, 0)) -
                        skeleton.nodes.row(skeleton.edges(e, 1))).norm());
  const double inv_longest = longest > 0.0 ? 1.0 / longest : 0.0;

  Graph g;
  g.ends.resize(static_cast<size_t>(E));
  for (int e = 0; e < E; ++e) g.ends[static_cast<size_t>(e)] = {skeleton.edges(e, 0), skeleton.edges(e, 1)};
  g.alive.assign(static_cast<size_t>(E), true);
  g.edge_redirect.assign(static_cast<size_t>(E), -1);
  g.incident = detail::incident_edges(skeleton);
  g.node_redirect.assign(static_cast<size_t>(N), -1);
  Eigen::VectorXi label = edge_labels;

  const auto length = [&](int e) {
    return (skeleton.nodes.row(g.ends[static_cast<size_t>(e)][0]) -
            skeleton.nodes.row(g.ends[static_cast<size_t>(e)][1])).norm() * inv_longest;
  };
  const auto prunable = [&](int n) {
    const auto& inc = g.incident[static_cast<size_t>(n)];
    return inc.size() == 2 && label(inc[0]) == label(inc[1]);
  };
  const auto score = [&](int n) {
    const auto& inc = g.incident[static_cast<size_t>(n)];
    const double bh =
        detail::b_hat(skeleton.nodes, n, other_end(g, inc[0], n), other_end(g, inc[1], n));
    return (length(inc[0]) + length(inc[1])) * bh;
  };

  std::set<std::pair<double, int>> queue;
  std::vector<double> key(static_cast<size_t>(N), 0.0);
  int prunable_count = 0;
  for (int n = 0; n < N; ++n) {
    if (!prunable(n)) continue;
    ++prunable_count;
    key[static_cast<size_t>(n)] = score(n);
    queue.insert({key[static_cast<size_t>(n)], n});
  }
  const long target = std::lround(params.fraction * prunable_count);

  long removed = 0;
  while (removed < target && !queue.empty()) {
    const int n = queue.begin()->second;
    queue.erase(queue.begin());
    const int e1 = g.incident[static_cast<size_t>(n)][0];
    const int e2 = g.incident[static_cast<size_t>(n)][1];
    const int a = other_end(g, e1, n), b = other_end(g, e2, n);
    bool duplicate = a == b;
    for (int e : g.incident[static_cast<size_t>(a)])
      if (other_end(g, e, a) == b) duplicate = true;
    if (duplicate) continue;  // it stays out of the queue: its neighbourhood cannot change

    const int keep = std::min(e1, e2), drop = std::max(e1, e2);
    g.ends[static_cast<size_t>(keep)] = {a, b};
    if (a > b) std::swap(g.ends[static_cast<size_t>(keep)][0], g.ends[static_cast<size_t>(keep)][1]);
    g.alive[static_cast<size_t>(drop)] = false;
    g.edge_redirect[static_cast<size_t>(drop)] = keep;
    for (int end : {a, b}) {
      auto& inc = g.incident[static_cast<size_t>(end)];
      inc.erase(std::remove(inc.begin(), inc.end(), drop), inc.end());
      if (std::find(inc.begin(), inc.end(), keep) == inc.end()) {
        inc.push_back(keep);
        std::sort(inc.begin(), inc.end());
      }
    }
    g.incident[static_cast<size_t>(n)].clear();
    const double da = (skeleton.nodes.row(n) - skeleton.nodes.row(a)).norm();
    const double db = (skeleton.nodes.row(n) - skeleton.nodes.row(b)).norm();
    g.node_redirect[static_cast<size_t>(n)] = (da < db || (da == db && a < b)) ? a : b;
    ++removed;

    for (int end : {a, b}) {
      if (queue.erase({key[static_cast<size_t>(end)], end}) == 0) continue;  // not a candidate
      key[static_cast<size_t>(end)] = score(end);
      queue.insert({key[static_cast<size_t>(end)], end});
    }
  }

  // compact renumbering
  std::vector<int> node_index(static_cast<size_t>(N), -1);
  int nodes_kept = 0;
  for (int n = 0; n < N; ++n)
    if (g.node_redirect[static_cast<size_t>(n)] < 0) node_index[static_cast<size_t>(n)] = nodes_kept++;
  std::vector<int> edge_index(static_cast<size_t>(E), -1);
  int edges_kept = 0;
  for (int e = 0; e < E; ++e)
    if (g.alive[static_cast<size_t>(e)]) edge_index[static_cast<size_t>(e)] = edges_kept++;

  CoSkeleton out;
  Skeleton& s = out.skeleton;
  s.nodes.resize(nodes_kept, 3);
  for (int n = 0; n < N; ++n)
    if (node_index[static_cast<size_t>(n)] >= 0) s.nodes.row(node_index[static_cast<size_t>(n)]) = skeleton.nodes.row(n);
  s.edges.resize(edges_kept, 2);
  out.edge_label.resize(edges_kept);
  for (int e = 0; e < E; ++e) {
    const int k = edge_index[static_cast<size_t>(e)];
    if (k < 0) continue;
    s.edges(k, 0) = node_index[static_cast<size_t>(g.ends[static_cast<size_t>(e)][0])];
    s.edges(k, 1) = node_index[static_cast<size_t>(g.ends[static_cast<size_t>(e)][1])];
    out.edge_label(k) = label(e);
  }
  s.vertex_to_node.resize(skeleton.vertex_to_node.size());
  for (Eigen::Index v = 0; v < skeleton.vertex_to_node.size(); ++v)
    s.vertex_to_node(v) =
        node_index[static_cast<size_t>(follow(g.node_redirect, skeleton.vertex_to_node(v)))];
  s.face_to_edge.resize(skeleton.face_to_edge.size());
  for (Eigen::Index f = 0; f < skeleton.face_to_edge.size(); ++f)
    s.face_to_edge(f) =
        edge_index[static_cast<size_t>(follow(g.edge_redirect, skeleton.face_to_edge(f)))];
  return out;
}

}  // namespace cosk
