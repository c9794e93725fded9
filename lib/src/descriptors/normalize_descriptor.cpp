#include <cosk/descriptors/normalize_descriptor.h>

#include <cosk/core/errors.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace cosk {

Eigen::VectorXd normalize_descriptor(const Eigen::VectorXd& values,
                                     const Eigen::VectorXd& face_area,
                                     const NormalizeParams& params) {
  const std::string& name = params.name;
  if (values.size() != face_area.size())
    throw InvalidInput(with_context(name, "normalize: " + std::to_string(values.size()) +
                                              " values but " + std::to_string(face_area.size()) +
                                              " weights"));
  if (values.size() == 0) throw InvalidInput(with_context(name, "normalize: no values"));
  if (!(params.lower_percentile >= 0 && params.lower_percentile < params.upper_percentile &&
        params.upper_percentile <= 1))
    throw InvalidInput(
        with_context(name, "normalize: need 0 <= lower_percentile < upper_percentile <= 1"));
  if (!face_area.allFinite() || face_area.minCoeff() < 0)
    throw InvalidInput(with_context(name, "normalize: weights must be finite and non-negative"));
  for (Eigen::Index i = 0; i < values.size(); ++i)
    if (!std::isfinite(values(i)))
      throw SolverError(with_context(name, "normalize: value of face " + std::to_string(i) +
                                               " is not finite"));

  const Eigen::Index n = values.size();
  double total = face_area.sum();
  const bool uniform = !(total > 0);
  if (uniform) total = static_cast<double>(n);
  std::vector<Eigen::Index> order(static_cast<size_t>(n));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  std::sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) {
    return values(a) < values(b) || (values(a) == values(b) && a < b);
  });
  // Smallest value whose cumulative weight reaches fraction * total.
  auto percentile = [&](double fraction) {
    const double target = fraction * total;
    double cumulative = 0;
    for (Eigen::Index i : order) {
      cumulative += uniform ? 1.0 : face_area(i);
      if (cumulative >= target) return values(i);
    }
    return values(order.back());
  };
  const double lo = percentile(params.lower_percentile);
  const double hi = percentile(params.upper_percentile);
  const double magnitude = std::max(std::abs(lo), std::abs(hi));
  if (!(hi - lo > 1e-12 * magnitude) || hi - lo <= 0) return Eigen::VectorXd::Constant(n, 0.5);
  Eigen::VectorXd out(n);
  for (Eigen::Index i = 0; i < n; ++i)
    out(i) = std::clamp((std::clamp(values(i), lo, hi) - lo) / (hi - lo), 0.0, 1.0);
  return out;
}

}  // namespace cosk
