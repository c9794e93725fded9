#pragma once
/// \file
/// Earth mover's distance between two 1-D histograms on the same bins.

#include <Eigen/Core>

namespace cosk {

/// Earth mover's distance of two 1-D histograms over [0, 1] with `bins` equal bins, in closed
/// form (Rubner et al. 2000; for 1-D, Cohen & Guibas): the L1 distance of the cumulative
/// histograms times the bin width, `sum_b |A_b - B_b| / bins` with `A_b = a_0 + ... + a_b`.
///
/// Unit: descriptor value (the domain [0, 1]); moving all mass of a histogram by one bin costs
/// `1 / bins`, moving it from the first to the last bin `(bins - 1) / bins`. The histograms
/// should have equal mass (normalised); otherwise the mass difference adds to the tail sums.
/// Zero for equal inputs, symmetric, satisfies the triangle inequality.
///
/// \param a, b `bins` non-negative values each
/// \param bins number of bins (> 0)
/// \return the distance, >= 0
double emd(const double* a, const double* b, int bins);

/// `emd` of two equally long histograms (row or column vectors, e.g. blocks of
/// `EdgeHistograms::H`).
/// \throws InvalidInput when the sizes differ or are zero
double emd(const Eigen::Ref<const Eigen::RowVectorXd>& a, const Eigen::Ref<const Eigen::RowVectorXd>& b);

}  // namespace cosk
