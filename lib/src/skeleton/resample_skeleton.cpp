#include <cosk/skeleton/resample_skeleton.h>

#include <cosk/core/errors.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace cosk {
namespace {

struct Incidence {
  int neighbour;
  int edge;
};

/// A polyline of old nodes; closed when front() == back().
struct Branch {
  std::vector<int> nodes;
  std::vector<double> arc;  // arc length at each node, arc[0] = 0
  int min_edges = 1;
  int edges = 1;
};

void check(const Skeleton& s, const ResampleParams& params) {
  if (params.target_edges < 1)
    throw InvalidInput("resample_skeleton: target_edges must be >= 1, got " +
                       std::to_string(params.target_edges));
  const auto n = static_cast<int>(s.nodes.rows());
  if (!s.nodes.allFinite()) throw InvalidInput("resample_skeleton: non-finite node positions");
  std::vector<std::pair<int, int>> pairs;
  for (Eigen::Index e = 0; e < s.edges.rows(); ++e) {
    const int a = s.edges(e, 0), b = s.edges(e, 1);
    if (a < 0 || b < 0 || a >= n || b >= n || a == b)
      throw InvalidInput("resample_skeleton: edge " + std::to_string(e) + " (" +
                         std::to_string(a) + ", " + std::to_string(b) + ") is invalid for " +
                         std::to_string(n) + " nodes");
    pairs.emplace_back(std::min(a, b), std::max(a, b));
  }
  std::sort(pairs.begin(), pairs.end());
  if (std::adjacent_find(pairs.begin(), pairs.end()) != pairs.end())
    throw InvalidInput("resample_skeleton: repeated edge");
  for (Eigen::Index v = 0; v < s.vertex_to_node.size(); ++v)
    if (s.vertex_to_node(v) < 0 || s.vertex_to_node(v) >= n)
      throw InvalidInput("resample_skeleton: vertex_to_node(" + std::to_string(v) +
                         ") = " + std::to_string(s.vertex_to_node(v)) + " out of range");
}

Vec3 node(const Skeleton& s, int i) { return s.nodes.row(i).transpose(); }

/// Position at arc length `t` along the branch.
Vec3 point_at(const Skeleton& s, const Branch& b, double t) {
  const auto& arc = b.arc;
  size_t k = static_cast<size_t>(std::upper_bound(arc.begin(), arc.end(), t) - arc.begin());
  k = std::clamp<size_t>(k, 1, arc.size() - 1);
  const double span = arc[k] - arc[k - 1];
  const double u = span > 0 ? std::clamp((t - arc[k - 1]) / span, 0.0, 1.0) : 0.0;
  return (1 - u) * node(s, b.nodes[k - 1]) + u * node(s, b.nodes[k]);
}

}  // namespace

Skeleton resample_skeleton(const Skeleton& skeleton, const ResampleParams& params) {
  check(skeleton, params);
  const auto n = static_cast<int>(skeleton.nodes.rows());
  std::vector<std::vector<Incidence>> adj(static_cast<size_t>(n));
  for (Eigen::Index e = 0; e < skeleton.edges.rows(); ++e) {
    const int a = skeleton.edges(e, 0), b = skeleton.edges(e, 1);
    adj[a].push_back({b, static_cast<int>(e)});
    adj[b].push_back({a, static_cast<int>(e)});
  }
  for (auto& list : adj)
    std::sort(list.begin(), list.end(),
              [](const Incidence& x, const Incidence& y) { return x.neighbour < y.neighbour; });

  std::vector<char> visited(static_cast<size_t>(skeleton.edges.rows()), 0);
  const auto walk = [&](int start, Incidence first) {
    Branch b;
    b.nodes = {start};
    int prev_edge = first.edge, cur = first.neighbour;
    visited[first.edge] = 1;
    while (true) {
      b.nodes.push_back(cur);
      if (adj[cur].size() != 2 || cur == start) break;
      const Incidence next = adj[cur][0].edge == prev_edge ? adj[cur][1] : adj[cur][0];
      if (visited[next.edge]) break;  // closed the loop back to `start`
      visited[next.edge] = 1;
      prev_edge = next.edge;
      cur = next.neighbour;
    }
    return b;
  };

  std::vector<Branch> branches;
  std::vector<int> ends;
  for (int v = 0; v < n; ++v)
    if (adj[v].size() != 2) ends.push_back(v);
  for (int v : ends)
    for (const Incidence& inc : adj[v])
      if (!visited[inc.edge]) branches.push_back(walk(v, inc));
  // Pure cycles of degree-2 nodes: start at their lowest node, toward its lower neighbour.
  for (int v = 0; v < n; ++v)
    if (adj[v].size() == 2 && !visited[adj[v][0].edge]) branches.push_back(walk(v, adj[v][0]));

  // Minimum edge counts that keep the topology: loops need 3, parallel branches 2.
  std::map<std::pair<int, int>, int> parallel;
  for (const Branch& b : branches)
    if (b.nodes.front() != b.nodes.back())
      ++parallel[{std::min(b.nodes.front(), b.nodes.back()),
                  std::max(b.nodes.front(), b.nodes.back())}];
  double total = 0;
  for (Branch& b : branches) {
    b.arc.assign(b.nodes.size(), 0.0);
    for (size_t k = 1; k < b.nodes.size(); ++k)
      b.arc[k] = b.arc[k - 1] + (node(skeleton, b.nodes[k]) - node(skeleton, b.nodes[k - 1])).norm();
    total += b.arc.back();
    if (b.nodes.front() == b.nodes.back())
      b.min_edges = 3;
    else if (parallel[{std::min(b.nodes.front(), b.nodes.back()),
                       std::max(b.nodes.front(), b.nodes.back())}] > 1)
      b.min_edges = 2;
  }
  const bool by_length = total > 0;
  if (!by_length)
    for (const Branch& b : branches) total += static_cast<double>(b.nodes.size() - 1);
  for (Branch& b : branches) {
    const double share = by_length ? b.arc.back() : static_cast<double>(b.nodes.size() - 1);
    const auto wanted = static_cast<int>(std::lround(params.target_edges * share / total));
    b.edges = std::max(b.min_edges, wanted);
  }

  // New nodes: end nodes first, then each branch's start (cycles only) and interior samples.
  std::vector<Vec3> nodes;
  std::vector<std::array<int, 2>> edges;
  std::vector<int> old_to_new(static_cast<size_t>(n), -1);
  for (int v : ends) {
    old_to_new[v] = static_cast<int>(nodes.size());
    nodes.push_back(node(skeleton, v));
  }
  for (const Branch& b : branches) {
    const int first = b.nodes.front();
    if (old_to_new[first] < 0) {  // start of a pure cycle
      old_to_new[first] = static_cast<int>(nodes.size());
      nodes.push_back(node(skeleton, first));
    }
    const double length = b.arc.back();
    std::vector<int> samples = {old_to_new[first]};
    for (int k = 1; k < b.edges; ++k) {
      samples.push_back(static_cast<int>(nodes.size()));
      const double t = length > 0 ? length * k / b.edges : 0.0;
      nodes.push_back(length > 0 ? point_at(skeleton, b, t) : node(skeleton, first));
    }
    samples.push_back(old_to_new[b.nodes.back()]);
    for (size_t k = 1; k < samples.size(); ++k) edges.push_back({samples[k - 1], samples[k]});
    // Old interior nodes go to the nearest sample in arc length.
    const auto last = static_cast<double>(b.nodes.size() - 1);
    for (size_t p = 1; p + 1 < b.nodes.size(); ++p) {
      const double u = length > 0 ? b.arc[p] / length : static_cast<double>(p) / last;
      const auto k = std::clamp(static_cast<int>(std::lround(u * b.edges)), 0, b.edges);
      old_to_new[b.nodes[p]] = samples[static_cast<size_t>(k)];
    }
  }

  Skeleton out;
  out.nodes.resize(static_cast<Eigen::Index>(nodes.size()), 3);
  for (size_t i = 0; i < nodes.size(); ++i)
    out.nodes.row(static_cast<Eigen::Index>(i)) = nodes[i].transpose();
  out.edges.resize(static_cast<Eigen::Index>(edges.size()), 2);
  for (size_t e = 0; e < edges.size(); ++e) {
    out.edges(static_cast<Eigen::Index>(e), 0) = edges[e][0];
    out.edges(static_cast<Eigen::Index>(e), 1) = edges[e][1];
  }
  out.vertex_to_node.resize(skeleton.vertex_to_node.size());
  for (Eigen::Index v = 0; v < skeleton.vertex_to_node.size(); ++v)
    out.vertex_to_node(v) = old_to_new[skeleton.vertex_to_node(v)];
  return out;
}

}  // namespace cosk
