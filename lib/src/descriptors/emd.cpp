#include <cosk/descriptors/emd.h>

#include <cosk/core/errors.h>

#include <cmath>
#include <string>

namespace cosk {

double emd(const double* a, const double* b, int bins) {
  double cumulative = 0, distance = 0;
  for (int i = 0; i < bins; ++i) {
    cumulative += a[i] - b[i];
    distance += std::abs(cumulative);
  }
  return bins > 0 ? distance / bins : 0.0;
}

double emd(const Eigen::Ref<const Eigen::RowVectorXd>& a,
           const Eigen::Ref<const Eigen::RowVectorXd>& b) {
  if (a.size() != b.size() || a.size() == 0)
    throw InvalidInput("emd: histograms of " + std::to_string(a.size()) + " and " +
                       std::to_string(b.size()) + " bins");
  // Ref of a row vector may have an inner stride: copy to contiguous storage only if needed.
  const Eigen::RowVectorXd ca = a, cb = b;
  return emd(ca.data(), cb.data(), static_cast<int>(a.size()));
}

}  // namespace cosk
