#pragma once
// Fixtures for the geodesic-descriptor tests: Princeton meshes and segmentations, a rigid
// motion + scaling, robust [0,1] normalisation.

#include <cosk/core/types.h>
#include <cosk/io/read_mesh.h>
#include <cosk/io/segmentation_io.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace cosk::test {

inline Mesh read_off_for_test(const std::filesystem::path& path) { return read_mesh(path); }

inline Eigen::VectorXi read_seg_for_test(const std::filesystem::path& path) {
  return read_segmentation(path);
}

/// The mesh rotated about a skew axis, scaled by `scale`, translated.
inline Mesh moved(const Mesh& mesh, double scale = 2.7) {
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, -0.8, 0.5).normalized()).toRotationMatrix();
  Mesh out = mesh;
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
    out.V.row(v) = (scale * R * mesh.V.row(v).transpose() + Vec3(4.0, -1.5, 0.25)).transpose();
  return out;
}

/// Robust per-shape normalisation to [0, 1]: 1st-99th percentiles mapped to 0-1, clamped.
inline Eigen::VectorXd normalised(const Eigen::VectorXd& x) {
  std::vector<double> sorted(x.data(), x.data() + x.size());
  std::sort(sorted.begin(), sorted.end());
  const double lo = sorted[static_cast<size_t>(0.01 * (sorted.size() - 1))];
  const double hi = sorted[static_cast<size_t>(0.99 * (sorted.size() - 1))];
  const double span = hi > lo ? hi - lo : 1.0;
  return ((x.array() - lo) / span).cwiseMax(0.0).cwiseMin(1.0);
}

struct Difference {
  double mean, p99;
};

/// Mean and 99th percentile of |a - b|.
inline Difference difference(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  std::vector<double> d(static_cast<size_t>(a.size()));
  for (Eigen::Index i = 0; i < a.size(); ++i) d[static_cast<size_t>(i)] = std::abs(a(i) - b(i));
  std::sort(d.begin(), d.end());
  double sum = 0.0;
  for (double v : d) sum += v;
  return {sum / static_cast<double>(d.size()), d[static_cast<size_t>(0.99 * (d.size() - 1))]};
}

/// Fraction of the variance of `x` explained by the labels (between-group / total, area-free).
inline double explained_variance(const Eigen::VectorXd& x, const Eigen::VectorXi& label) {
  const int groups = label.maxCoeff() + 1;
  std::vector<double> sum(static_cast<size_t>(groups), 0.0), count(static_cast<size_t>(groups), 0.0);
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    sum[static_cast<size_t>(label(i))] += x(i);
    count[static_cast<size_t>(label(i))] += 1.0;
  }
  const double mean = x.mean();
  double between = 0.0;
  for (size_t g = 0; g < sum.size(); ++g)
    if (count[g] > 0) between += count[g] * std::pow(sum[g] / count[g] - mean, 2);
  const double total = (x.array() - mean).square().sum();
  return total > 0 ? between / total : 0.0;
}

}  // namespace cosk::test
