#pragma once
// Fixtures of the descriptor tests: rigid motions, a minimal OFF loader for Princeton meshes
// (triangle-only OFF, as the benchmark ships), percentiles of differences.

#include <cosk/core/types.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

namespace cosk::test {

/// Reads a triangle OFF file (Princeton Segmentation Benchmark layout); fails the test on error.
inline Mesh load_off(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string magic;
  Eigen::Index nv = 0, nf = 0, ne = 0;
  in >> magic >> nv >> nf >> ne;
  Mesh mesh;
  mesh.V.resize(nv, 3);
  mesh.F.resize(nf, 3);
  for (Eigen::Index v = 0; v < nv; ++v) in >> mesh.V(v, 0) >> mesh.V(v, 1) >> mesh.V(v, 2);
  for (Eigen::Index f = 0; f < nf; ++f) {
    int k = 0;
    in >> k >> mesh.F(f, 0) >> mesh.F(f, 1) >> mesh.F(f, 2);
    EXPECT_EQ(k, 3) << path;
  }
  EXPECT_TRUE(in.good() || in.eof()) << path;
  EXPECT_EQ(magic, "OFF") << path;
  return mesh;
}

/// The mesh rotated about a skew axis, scaled uniformly and translated.
inline Mesh rigid_scaled(const Mesh& mesh, double scale = 3.7) {
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.9, Vec3(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  const Eigen::RowVector3d t(12.5, -4.0, 7.25);
  Mesh out = mesh;
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
    out.V.row(v) = scale * (R * mesh.V.row(v).transpose()).transpose() + t;
  return out;
}

/// Mean and 99th percentile of |a - b|.
struct DiffStats {
  double mean = 0, p99 = 0;
};
inline DiffStats diff_stats(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  std::vector<double> d(static_cast<size_t>(a.size()));
  for (Eigen::Index i = 0; i < a.size(); ++i) d[static_cast<size_t>(i)] = std::abs(a(i) - b(i));
  DiffStats s;
  for (double x : d) s.mean += x;
  s.mean /= static_cast<double>(d.size());
  std::sort(d.begin(), d.end());
  s.p99 = d[std::min(d.size() - 1, static_cast<size_t>(0.99 * static_cast<double>(d.size())))];
  return s;
}

}  // namespace cosk::test
