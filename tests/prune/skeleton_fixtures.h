#pragma once
// Small skeleton graphs built by hand for the pruning tests.

#include <cosk/core/types.h>

#include <cmath>
#include <vector>

namespace cosk::test {

// A straight chain of `edges` unit edges along x: nodes 0..edges, edge i = (i, i+1).
inline Skeleton chain(int edges) {
  Skeleton s;
  s.nodes.resize(edges + 1, 3);
  for (int i = 0; i <= edges; ++i) s.nodes.row(i) << i, 0.0, 0.0;
  s.edges.resize(edges, 2);
  for (int i = 0; i < edges; ++i) s.edges.row(i) << i, i + 1;
  return s;
}

// A star: centre node 0 and `arms` polylines of `per_arm` slightly wiggling edges each.
inline Skeleton star(int arms, int per_arm) {
  std::vector<Vec3> nodes{Vec3::Zero()};
  std::vector<std::array<int, 2>> edges;
  for (int a = 0; a < arms; ++a) {
    const double t = 6.283185307179586 * a / arms;
    const Vec3 dir(std::cos(t), std::sin(t), 0.0);
    const Vec3 side(-std::sin(t), std::cos(t), 0.0);
    int prev = 0;
    for (int i = 1; i <= per_arm; ++i) {
      nodes.push_back(dir * i + side * (0.05 * std::sin(1.7 * i + a)));
      edges.push_back({prev, static_cast<int>(nodes.size()) - 1});
      prev = static_cast<int>(nodes.size()) - 1;
    }
  }
  Skeleton s;
  s.nodes.resize(static_cast<Eigen::Index>(nodes.size()), 3);
  for (size_t i = 0; i < nodes.size(); ++i) s.nodes.row(static_cast<Eigen::Index>(i)) = nodes[i];
  s.edges.resize(static_cast<Eigen::Index>(edges.size()), 2);
  for (size_t e = 0; e < edges.size(); ++e)
    s.edges.row(static_cast<Eigen::Index>(e)) << edges[e][0], edges[e][1];
  return s;
}

// A closed loop of `n` joint nodes on a circle.
inline Skeleton ring(int n) {
  Skeleton s;
  s.nodes.resize(n, 3);
  s.edges.resize(n, 2);
  for (int i = 0; i < n; ++i) {
    const double t = 6.283185307179586 * i / n;
    s.nodes.row(i) << std::cos(t), std::sin(t), 0.0;
    s.edges.row(i) << i, (i + 1) % n;
  }
  return s;
}

inline std::vector<int> degrees(const Skeleton& s) {
  std::vector<int> d(static_cast<size_t>(s.nodes.rows()), 0);
  for (Eigen::Index e = 0; e < s.edges.rows(); ++e) {
    ++d[static_cast<size_t>(s.edges(e, 0))];
    ++d[static_cast<size_t>(s.edges(e, 1))];
  }
  return d;
}

}  // namespace cosk::test
