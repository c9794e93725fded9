#pragma once
// Loop subdivision for tests and benchmarks that need a finer mesh of the same smooth shape
// (shared by tests/skeleton and bench/skeleton_bench.cpp).

#include <cosk/core/types.h>
#include <cosk/mesh/topology.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace cosk::test {

// One step of Loop subdivision (Loop 1987): every triangle into four, the surface smoothed, so
// the finer mesh is the same shape, not the same facets. `m`: closed, 2-manifold, oriented.
// Vertex v keeps index v; the new vertex on edge e (of `edge_topology`) is #V + e.
inline Mesh loop_subdivided(const Mesh& m) {
  const Eigen::Index nv = m.V.rows();
  const EdgeTopology topo = edge_topology(m);
  const std::vector<std::vector<int>> ring = vertex_adjacency(m);
  Mesh out;
  out.V.resize(nv + topo.edges.rows(), 3);
  for (Eigen::Index v = 0; v < nv; ++v) {
    const auto& r = ring[static_cast<size_t>(v)];
    const double n = static_cast<double>(r.size());
    const double c = 3.0 / 8.0 + std::cos(2.0 * std::numbers::pi / n) / 4.0;
    const double beta = (5.0 / 8.0 - c * c) / n;
    Vec3 sum = Vec3::Zero();
    for (int u : r) sum += m.V.row(u).transpose();
    out.V.row(v) = ((1.0 - n * beta) * m.V.row(v).transpose() + beta * sum).transpose();
  }
  out.V.bottomRows(topo.edges.rows()).setZero();
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    for (int corner = 0; corner < 3; ++corner) {  // the side opposite `corner`: its two ends 3/8
      const Eigen::Index row = nv + topo.face_edges(f, corner);  // each, each opposite corner 1/8
      out.V.row(row) += 0.125 * m.V.row(m.F(f, corner)) +
                        0.1875 * (m.V.row(m.F(f, (corner + 1) % 3)) + m.V.row(m.F(f, (corner + 2) % 3)));
    }
  out.F.resize(4 * m.F.rows(), 3);
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    const int a = m.F(f, 0), b = m.F(f, 1), c = m.F(f, 2);
    const int bc = static_cast<int>(nv) + topo.face_edges(f, 0);
    const int ca = static_cast<int>(nv) + topo.face_edges(f, 1);
    const int ab = static_cast<int>(nv) + topo.face_edges(f, 2);
    out.F.row(4 * f) << a, ab, ca;
    out.F.row(4 * f + 1) << ab, b, bc;
    out.F.row(4 * f + 2) << ca, bc, c;
    out.F.row(4 * f + 3) << ab, bc, ca;
  }
  return out;
}

}  // namespace cosk::test
