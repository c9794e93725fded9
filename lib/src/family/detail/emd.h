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
  double d = 0.0;
  for (int i = 0; i < bins; ++i) d += std::abs(a[i] - b[i]);
  return d;
}

}  // namespace cosk::detail
