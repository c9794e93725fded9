#include "mesh/detail/surface.h"

#include <cosk/core/errors.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <utility>

namespace cosk::mesh_detail {

Sides build_sides(const MatX3i& F) {
  const auto nf = static_cast<std::size_t>(F.rows());
  std::vector<std::pair<std::uint64_t, int>> keyed(3 * nf);
  for (std::size_t f = 0; f < nf; ++f)
    for (int c = 0; c < 3; ++c) {
      const auto a = static_cast<std::uint32_t>(F(static_cast<Eigen::Index>(f), (c + 1) % 3));
      const auto b = static_cast<std::uint32_t>(F(static_cast<Eigen::Index>(f), (c + 2) % 3));
      const std::uint64_t key = static_cast<std::uint64_t>(std::min(a, b)) << 32 | std::max(a, b);
      keyed[3 * f + static_cast<std::size_t>(c)] = {key, static_cast<int>(3 * f) + c};
    }
  std::sort(keyed.begin(), keyed.end());
  Sides sides;
  sides.edge_of_side.assign(3 * nf, -1);
  for (std::size_t i = 0; i < keyed.size(); ++i) {
    const int s = keyed[i].second;
    if (i == 0 || keyed[i].first != keyed[i - 1].first) {
      sides.face_count.push_back(0);
      sides.first_side.push_back(s);
      sides.second_side.push_back(-1);
    } else if (sides.second_side.back() < 0) {
      sides.second_side.back() = s;
    }
    ++sides.face_count.back();
    sides.edge_of_side[static_cast<std::size_t>(s)] = static_cast<int>(sides.face_count.size()) - 1;
  }
  return sides;
}

namespace {
int find_root(std::vector<int>& parent, int x) {
  while (parent[static_cast<std::size_t>(x)] != x) {
    parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
    x = parent[static_cast<std::size_t>(x)];
  }
  return x;
}
}  // namespace

std::int64_t non_manifold_vertex_count(const MatX3i& F, Eigen::Index vertex_count, const Sides& sides) {
  // Union the corners of a vertex across every two-face edge; a vertex whose corners end up in
  // more than one set has several fans.
  std::vector<int> parent(static_cast<std::size_t>(3 * F.rows()));
  std::iota(parent.begin(), parent.end(), 0);
  auto corner_of = [&](int face, int vertex) {
    for (int c = 0; c < 3; ++c)
      if (F(face, c) == vertex) return 3 * face + c;
    return -1;
  };
  for (std::size_t e = 0; e < sides.face_count.size(); ++e) {
    if (sides.face_count[e] != 2) continue;
    const int s1 = sides.first_side[e], s2 = sides.second_side[e];
    const int f1 = s1 / 3, f2 = s2 / 3;
    for (int k = 1; k <= 2; ++k) {
      const int v = F(f1, (s1 % 3 + k) % 3);
      const int a = corner_of(f1, v), b = corner_of(f2, v);
      if (a < 0 || b < 0) continue;
      const int ra = find_root(parent, a), rb = find_root(parent, b);
      if (ra != rb) parent[static_cast<std::size_t>(std::max(ra, rb))] = std::min(ra, rb);
    }
  }
  std::vector<int> root_of_vertex(static_cast<std::size_t>(vertex_count), -1);
  std::vector<bool> bad(static_cast<std::size_t>(vertex_count), false);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int c = 0; c < 3; ++c) {
      const auto v = static_cast<std::size_t>(F(f, c));
      const int r = find_root(parent, static_cast<int>(3 * f + c));
      if (root_of_vertex[v] < 0) root_of_vertex[v] = r;
      else if (root_of_vertex[v] != r) bad[v] = true;
    }
  return std::count(bad.begin(), bad.end(), true);
}

void check_indices_and_coordinates(const Mesh& mesh, const std::string& name) {
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
    if (!mesh.V.row(v).allFinite())
      throw InvalidInput(with_context(name, "vertex " + std::to_string(v) +
                                                " has a NaN or infinite coordinate"));
  const auto nv = mesh.V.rows();
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int c = 0; c < 3; ++c)
      if (mesh.F(f, c) < 0 || mesh.F(f, c) >= nv)
        throw InvalidInput(with_context(name, "face " + std::to_string(f) + ": vertex index " +
                                                  std::to_string(mesh.F(f, c)) + " out of range [0, " +
                                                  std::to_string(nv) + ")"));
}

std::vector<bool> repeated_index_faces(const MatX3i& F) {
  std::vector<bool> out(static_cast<std::size_t>(F.rows()));
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    out[static_cast<std::size_t>(f)] = F(f, 0) == F(f, 1) || F(f, 1) == F(f, 2) || F(f, 0) == F(f, 2);
  return out;
}

std::vector<bool> duplicate_faces(const MatX3i& F) {
  const auto nf = static_cast<std::size_t>(F.rows());
  std::vector<std::pair<std::array<int, 3>, int>> keyed(nf);
  for (std::size_t f = 0; f < nf; ++f) {
    std::array<int, 3> k = {F(static_cast<Eigen::Index>(f), 0), F(static_cast<Eigen::Index>(f), 1),
                            F(static_cast<Eigen::Index>(f), 2)};
    std::sort(k.begin(), k.end());
    keyed[f] = {k, static_cast<int>(f)};
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<bool> out(nf, false);
  for (std::size_t i = 1; i < nf; ++i)
    if (keyed[i].first == keyed[i - 1].first) out[static_cast<std::size_t>(keyed[i].second)] = true;
  return out;
}

std::vector<int> coincident_representatives(const MatX3d& V) {
  const auto nv = static_cast<std::size_t>(V.rows());
  std::vector<int> order(nv);
  std::iota(order.begin(), order.end(), 0);
  auto less = [&](int a, int b) {
    for (int k = 0; k < 3; ++k)
      if (V(a, k) != V(b, k)) return V(a, k) < V(b, k);
    return a < b;
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<int> rep(nv);
  for (std::size_t i = 0; i < nv; ++i) {
    const int v = order[i];
    const bool same = i > 0 && V.row(v) == V.row(order[i - 1]);
    rep[static_cast<std::size_t>(v)] = same ? rep[static_cast<std::size_t>(order[i - 1])] : v;
  }
  return rep;
}

}  // namespace cosk::mesh_detail
