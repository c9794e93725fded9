#include "skeleton/detail/contracted_to_graph.h"

#include <algorithm>
#include <numeric>
#include <set>
#include <tuple>

namespace cosk::detail {

ContractedGraph contracted_to_graph(const MatX3d& V, const std::vector<std::array<int, 3>>& F) {
  const int n = static_cast<int>(V.rows());
  std::vector<std::vector<int>> nbr(n);   // sorted neighbour lists
  std::vector<std::vector<int>> vf(n);    // faces incident to each vertex
  std::vector<std::array<int, 3>> faces = F;
  std::vector<char> face_alive(faces.size(), 1);
  std::vector<int> merged_into(n);
  std::iota(merged_into.begin(), merged_into.end(), 0);
  std::vector<char> alive(n, 1);

  auto add_nbr = [&](int a, int b) {
    auto it = std::lower_bound(nbr[a].begin(), nbr[a].end(), b);
    if (it == nbr[a].end() || *it != b) nbr[a].insert(it, b);
  };
  auto erase_sorted = [](std::vector<int>& v, int x) {
    auto it = std::lower_bound(v.begin(), v.end(), x);
    if (it != v.end() && *it == x) v.erase(it);
  };
  for (int f = 0; f < static_cast<int>(faces.size()); ++f) {
    for (int c = 0; c < 3; ++c) {
      const int a = faces[f][c], b = faces[f][(c + 1) % 3];
      add_nbr(a, b);
      add_nbr(b, a);
      vf[a].push_back(f);
    }
  }
  for (auto& l : vf) std::sort(l.begin(), l.end());

  auto sq_len = [&](int a, int b) { return (V.row(a) - V.row(b)).squaredNorm(); };
  auto shares_face = [&](int a, int b) {
    for (int f : vf[a])
      if (face_alive[f] && (faces[f][0] == b || faces[f][1] == b || faces[f][2] == b)) return true;
    return false;
  };
  using Key = std::tuple<double, int, int>;
  std::set<Key> queue;
  for (int a = 0; a < n; ++a)
    for (int b : nbr[a])
      if (a < b) queue.emplace(sq_len(a, b), a, b);

  while (!queue.empty()) {
    const auto [len, a, b] = *queue.begin();
    queue.erase(queue.begin());
    if (!alive[a] || !alive[b] || !std::binary_search(nbr[a].begin(), nbr[a].end(), b)) continue;
    if (!shares_face(a, b)) continue;
    // Collapse b into a (a < b keeps the lower index).
    for (int f : vf[b]) {
      if (!face_alive[f]) continue;
      auto& t = faces[f];
      if (t[0] == a || t[1] == a || t[2] == a) {
        face_alive[f] = 0;
        continue;
      }
      for (int& x : t)
        if (x == b) x = a;
      vf[a].insert(std::lower_bound(vf[a].begin(), vf[a].end(), f), f);
    }
    vf[b].clear();
    std::erase_if(vf[a], [&](int f) { return !face_alive[f]; });
    for (int x : nbr[b]) {
      if (x == a) continue;
      erase_sorted(nbr[x], b);
      add_nbr(x, a);
      add_nbr(a, x);
    }
    erase_sorted(nbr[a], b);
    nbr[b].clear();
    alive[b] = 0;
    merged_into[b] = a;
    for (int x : nbr[a]) queue.emplace(sq_len(std::min(a, x), std::max(a, x)), std::min(a, x),
                                       std::max(a, x));
  }

  ContractedGraph g;
  std::vector<int> id(n, -1);
  int count = 0;
  for (int v = 0; v < n; ++v)
    if (alive[v]) id[v] = count++;
  g.vertex_to_node.resize(n);
  g.nodes = MatX3d::Zero(count, 3);
  Eigen::VectorXd members = Eigen::VectorXd::Zero(count);
  for (int v = 0; v < n; ++v) {
    int r = v;
    while (merged_into[r] != r) r = merged_into[r];
    g.vertex_to_node(v) = id[r];
    g.nodes.row(id[r]) += V.row(v);
    members(id[r]) += 1.0;
  }
  for (int i = 0; i < count; ++i) g.nodes.row(i) /= members(i);
  std::vector<std::array<int, 2>> edges;
  for (int a = 0; a < n; ++a)
    if (alive[a])
      for (int b : nbr[a])
        if (a < b) edges.push_back({id[a], id[b]});
  std::sort(edges.begin(), edges.end());
  g.edges.resize(static_cast<Eigen::Index>(edges.size()), 2);
  for (size_t e = 0; e < edges.size(); ++e) {
    g.edges(static_cast<Eigen::Index>(e), 0) = edges[e][0];
    g.edges(static_cast<Eigen::Index>(e), 1) = edges[e][1];
  }
  return g;
}

}  // namespace cosk::detail
