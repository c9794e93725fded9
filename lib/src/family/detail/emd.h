#pragma once
// 1-D Earth Mover's Distance between histograms on a common, evenly spaced support: the L1
// distance of the cumulative histograms times the bin width (Rubner et al. 2000; for 1-D
// distributions EMD equals the L1 distance of the CDFs). Kept local to family/ until a shared
// descriptors/emd.h exists.

#include <Eigen/Core>

#include <cmath>

namespace cosk::detail {

/// EMD of two histograms of `bins` bins, given as their cumulative sums times 1/bins.
inline double emd_from_cumulative(const double* a, const double* b, int bins) {
  // four interleaved partial sums, combined in a fixed order: vectorisable, and the same result
  // for the same inputs whatever the caller
  double d0 = 0.0, d1 = 0.0, d2 = 0.0, d3 = 0.0;
  int i = 0;
  for (; i + 4 <= bins; i += 4) {
    d0 += std::abs(a[i] - b[i]);
    d1 += std::abs(a[i + 1] - b[i + 1]);
    d2 += std::abs(a[i + 2] - b[i + 2]);
    d3 += std::abs(a[i + 3] - b[i + 3]);
  }
  for (; i < bins; ++i) d0 += std::abs(a[i] - b[i]);
  return (d0 + d1) + (d2 + d3);
}

}  // namespace cosk::detail
