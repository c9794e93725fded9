#include <cosk/mesh/topology.h>

#include <algorithm>
#include <numeric>
#include <tuple>

namespace cosk {

EdgeTopology edge_topology(const Mesh& mesh) {
  const Eigen::Index nf = mesh.F.rows();
  // (lo, hi, face, side) for every face side, sorted so equal edges are adjacent.
  std::vector<std::tuple<int, int, int, int>> sides;
  sides.reserve(static_cast<size_t>(nf) * 3);
  for (Eigen::Index f = 0; f < nf; ++f)
    for (int c = 0; c < 3; ++c) {
      const int a = mesh.F(f, (c + 1) % 3), b = mesh.F(f, (c + 2) % 3);
      sides.emplace_back(std::min(a, b), std::max(a, b), static_cast<int>(f), c);
    }
  std::sort(sides.begin(), sides.end());

  EdgeTopology topo;
  topo.face_edges.resize(nf, 3);
  std::vector<std::pair<int, int>> edges;
  for (size_t i = 0; i < sides.size(); ++i) {
    const auto& [lo, hi, f, c] = sides[i];
    if (i == 0 || std::get<0>(sides[i - 1]) != lo || std::get<1>(sides[i - 1]) != hi) {
      edges.emplace_back(lo, hi);
      topo.faces.emplace_back();
    }
    topo.faces.back().push_back(f);
    topo.face_edges(f, c) = static_cast<int>(edges.size()) - 1;
  }
  topo.edges.resize(static_cast<Eigen::Index>(edges.size()), 2);
  for (size_t e = 0; e < edges.size(); ++e) {
    topo.edges(static_cast<Eigen::Index>(e), 0) = edges[e].first;
    topo.edges(static_cast<Eigen::Index>(e), 1) = edges[e].second;
  }
  for (auto& fs : topo.faces) fs.erase(std::unique(fs.begin(), fs.end()), fs.end());
  return topo;
}

std::vector<std::vector<int>> face_adjacency(const Mesh& mesh) {
  const EdgeTopology topo = edge_topology(mesh);
  std::vector<std::vector<int>> adjacent(static_cast<size_t>(mesh.F.rows()));
  for (const auto& fs : topo.faces)
    for (int a : fs)
      for (int b : fs)
        if (a != b) adjacent[static_cast<size_t>(a)].push_back(b);
  for (auto& list : adjacent) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return adjacent;
}

std::vector<std::vector<int>> vertex_adjacency(const Mesh& mesh) {
  std::vector<std::vector<int>> adjacent(static_cast<size_t>(mesh.V.rows()));
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int c = 0; c < 3; ++c) {
      const int a = mesh.F(f, c), b = mesh.F(f, (c + 1) % 3);
      adjacent[static_cast<size_t>(a)].push_back(b);
      adjacent[static_cast<size_t>(b)].push_back(a);
    }
  for (auto& list : adjacent) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return adjacent;
}

namespace {
int find_root(std::vector<int>& parent, int x) {
  while (parent[static_cast<size_t>(x)] != x) {
    parent[static_cast<size_t>(x)] = parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
    x = parent[static_cast<size_t>(x)];
  }
  return x;
}
}  // namespace

Eigen::VectorXi face_components(const Mesh& mesh) {
  std::vector<int> parent(static_cast<size_t>(mesh.V.rows()));
  std::iota(parent.begin(), parent.end(), 0);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int c = 1; c < 3; ++c) {
      const int a = find_root(parent, mesh.F(f, 0)), b = find_root(parent, mesh.F(f, c));
      if (a != b) parent[static_cast<size_t>(std::max(a, b))] = std::min(a, b);
    }
  Eigen::VectorXi component(mesh.F.rows());
  std::vector<int> id_of_root(parent.size(), -1);
  int next = 0;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const int root = find_root(parent, mesh.F(f, 0));
    if (id_of_root[static_cast<size_t>(root)] < 0) id_of_root[static_cast<size_t>(root)] = next++;
    component(f) = id_of_root[static_cast<size_t>(root)];
  }
  return component;
}

int component_count(const Mesh& mesh) {
  if (mesh.F.rows() == 0) return 0;
  return face_components(mesh).maxCoeff() + 1;
}

int euler_characteristic(const Mesh& mesh) {
  std::vector<bool> used(static_cast<size_t>(mesh.V.rows()), false);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int c = 0; c < 3; ++c) used[static_cast<size_t>(mesh.F(f, c))] = true;
  const auto v = std::count(used.begin(), used.end(), true);
  const auto e = edge_topology(mesh).edges.rows();
  return static_cast<int>(v - e + mesh.F.rows());
}

}  // namespace cosk
