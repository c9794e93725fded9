#pragma once
/// \file
/// Robust per-shape scaling of a per-face descriptor to [0, 1].

#include <cosk/core/types.h>

#include <Eigen/Core>

#include <string>

namespace cosk {

/// Parameters of `normalize_descriptor`.
struct NormalizeParams {
  double lower_percentile = 0.01;  ///< area fraction mapped to 0 and below clamped (in [0, 1))
  double upper_percentile = 0.99;  ///< area fraction mapped to 1 and above clamped (in (0, 1])
  std::string name = {};           ///< descriptor (and shape) named in error messages
};

/// Scales a raw per-face descriptor to [0, 1], robustly and per shape (DESIGN.md, "Descriptor
/// normalisation"), so histograms of shapes of different size and sampling compare.
///
/// The area-weighted lower and upper percentiles `lo`, `hi` are found (the smallest value whose
/// cumulative face area reaches the fraction), values are clamped to [lo, hi] and mapped
/// affinely, `lo -> 0`, `hi -> 1`. A constant descriptor (`hi - lo` below 1e-12 of its magnitude)
/// maps to 0.5 everywhere.
///
/// \param values `#F` raw descriptor values
/// \param face_area `#F` non-negative weights (face areas); all zero: equal weights
/// \return `#F` values in [0, 1], finite
/// \throws InvalidInput when sizes differ, weights are negative or percentiles are bad
/// \throws SolverError when a value is NaN or infinite (the message names the descriptor)
Eigen::VectorXd normalize_descriptor(const Eigen::VectorXd& values,
                                     const Eigen::VectorXd& face_area,
                                     const NormalizeParams& params = {});

}  // namespace cosk
