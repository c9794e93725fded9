#pragma once
// Loop subdivision for tests and benchmarks that need a finer mesh of the same smooth shape
// (shared by tests/skeleton and bench/skeleton_bench.cpp).

#include <cosk/core/types.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>
#include <vector>

namespace cosk::test {

// One step of Loop subdivision (Loop 1987): every triangle into four, the surface smoothed, so
// the finer mesh is the same shape, not the same facets. `m`: closed, 2-manifold, oriented.
inline Mesh loop_subdivided(const Mesh& m) {
  const Eigen::Index nv = m.V.rows();
  std::vector<std::vector<int>> ring(static_cast<size_t>(nv));
  std::map<std::pair<int, int>, std::vector<int>> opposite;  // edge -> the two opposite vertices
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = m.F(f, k), b = m.F(f, (k + 1) % 3), c = m.F(f, (k + 2) % 3);
      ring[static_cast<size_t>(a)].push_back(b);
      opposite[{std::min(a, b), std::max(a, b)}].push_back(c);
    }
  Mesh out;
  out.V.resize(nv + static_cast<Eigen::Index>(opposite.size()), 3);
  for (Eigen::Index v = 0; v < nv; ++v) {  // each vertex's ring holds every neighbour once
    const auto& r = ring[static_cast<size_t>(v)];
    const double n = static_cast<double>(r.size());
    const double c = 3.0 / 8.0 + std::cos(2.0 * std::numbers::pi / n) / 4.0;
    const double beta = (5.0 / 8.0 - c * c) / n;
    Vec3 sum = Vec3::Zero();
    for (int u : r) sum += m.V.row(u).transpose();
    out.V.row(v) = ((1.0 - n * beta) * m.V.row(v).transpose() + beta * sum).transpose();
  }
  std::map<std::pair<int, int>, int> midpoint;
  Eigen::Index next = nv;
  for (const auto& [edge, opp] : opposite) {
    out.V.row(next) = 0.375 * (m.V.row(edge.first) + m.V.row(edge.second)) +
                      0.125 * (m.V.row(opp[0]) + m.V.row(opp[1]));
    midpoint[edge] = static_cast<int>(next++);
  }
  const auto mid = [&](int a, int b) { return midpoint.at({std::min(a, b), std::max(a, b)}); };
  out.F.resize(4 * m.F.rows(), 3);
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    const int a = m.F(f, 0), b = m.F(f, 1), c = m.F(f, 2);
    const int ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
    out.F.row(4 * f) << a, ab, ca;
    out.F.row(4 * f + 1) << ab, b, bc;
    out.F.row(4 * f + 2) << ca, bc, c;
    out.F.row(4 * f + 3) << ab, bc, ca;
  }
  return out;
}

}  // namespace cosk::test
