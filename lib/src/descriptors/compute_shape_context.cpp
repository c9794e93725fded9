#include <cosk/descriptors/compute_shape_context.h>

#include "descriptors/detail/geodesic_sampling.h"

#include <cosk/core/errors.h>
#include <cosk/descriptors/heat_geodesics.h>
#include <cosk/mesh/measures.h>

#include <oneapi/tbb/blocked_range.h>
#include <cosk/core/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace cosk {

namespace {

// Splits a continuous bin coordinate x (bin centres at 0.5, 1.5, ...) between the two nearest
// bins; coordinates beyond the first/last centre go wholly to that bin.
struct Split {
  int lo, hi;
  double w_hi;
};

Split soft_bin(double x, int bins) {
  const double c = std::clamp(x - 0.5, 0.0, static_cast<double>(bins - 1));
  const int lo = std::min(static_cast<int>(c), bins - 1);
  const int hi = std::min(lo + 1, bins - 1);
  return {lo, hi, c - lo};
}

// acos to within 7e-5 rad (Abramowitz & Stegun 4.4.45), a third of libm's cost; the angle only
// places a soft bin boundary.
double fast_acos(double x) {
  const double a = std::abs(x);
  const double r =
      std::sqrt(1.0 - a) * (1.5707288 + a * (-0.2121144 + a * (0.0742610 - 0.0187293 * a)));
  return x >= 0.0 ? r : std::numbers::pi - r;
}

double reduce(const std::vector<double>& hist, int angle_bins, ShapeContextReduction reduction) {
  double total = 0.0;
  for (double h : hist) total += h;
  if (!(total > 0.0)) return 0.0;
  switch (reduction) {
    case ShapeContextReduction::peak: {
      return *std::max_element(hist.begin(), hist.end()) / total;
    }
    case ShapeContextReduction::mean_cosine: {
      double mean = 0.0;
      for (size_t b = 0; b < hist.size(); ++b) {
        const int a = static_cast<int>(b) % angle_bins;
        mean += hist[b] * std::cos((a + 0.5) * std::numbers::pi / angle_bins);
      }
      return mean / total;
    }
    case ShapeContextReduction::entropy:
    default: {
      double entropy = 0.0;
      for (double h : hist)
        if (h > 0.0) {
          const double p = h / total;
          entropy -= p * std::log(p);
        }
      return hist.size() > 1 ? entropy / std::log(static_cast<double>(hist.size())) : 0.0;
    }
  }
}

}  // namespace

}  // namespace cosk

namespace cosk::detail {

void check_shape_context_params(const ShapeContextParams& params) {
  const std::string& name = params.name;
  if (params.sample_count < 1)
    throw InvalidInput(with_context(name, "SC sample_count must be at least 1"));
  if (params.distance_bins < 1 || params.angle_bins < 1)
    throw InvalidInput(with_context(name, "SC needs at least one distance and one angle bin"));
  if (!(params.min_radius > 0.0 && params.min_radius < params.max_radius) ||
      !std::isfinite(params.max_radius))
    throw InvalidInput(with_context(name, "SC radii must satisfy 0 < min_radius < max_radius"));
}

Eigen::VectorXd shape_context_from_distances(const Mesh& mesh, const FarthestPointSample& sample,
                                             const Eigen::MatrixXd& Dt,
                                             const ShapeContextParams& params) {
  const Eigen::Index ns = Dt.rows(), nf = mesh.F.rows();
  const MatX3d centroid = face_centroids(mesh);
  const MatX3d normal = face_normals(mesh);
  const Eigen::VectorXd& weight = sample.cell_area;
  const double weight_total = weight.sum();
  const double surface_scale = std::sqrt(surface_area(mesh));

  const int nd = params.distance_bins, na = params.angle_bins;
  const double log_min = std::log(params.min_radius);
  const double log_span = std::log(params.max_radius) - log_min;
  Eigen::VectorXd sc(nf);
  cosk::parallel_for(
      oneapi::tbb::blocked_range<Eigen::Index>(0, nf, 256),
      [&](const oneapi::tbb::blocked_range<Eigen::Index>& range) {
        std::vector<double> dist(static_cast<size_t>(ns));
        std::vector<double> hist(static_cast<size_t>(nd * na));
        for (Eigen::Index f = range.begin(); f != range.end(); ++f) {
          const int a = mesh.F(f, 0), b = mesh.F(f, 1), c = mesh.F(f, 2);
          double mean = 0.0;
          for (Eigen::Index s = 0; s < ns; ++s) {
            dist[static_cast<size_t>(s)] = (Dt(s, a) + Dt(s, b) + Dt(s, c)) / 3.0;
            mean += weight(s) * dist[static_cast<size_t>(s)];
          }
          mean = params.radius_unit == ShapeContextRadius::surface_scale
                     ? surface_scale
                     : (weight_total > 0.0 ? mean / weight_total : 0.0);
          std::fill(hist.begin(), hist.end(), 0.0);
          const Vec3 cf = centroid.row(f).transpose(), nrm = normal.row(f).transpose();
          for (Eigen::Index s = 0; s < ns; ++s) {
            const double r = dist[static_cast<size_t>(s)];
            if (!(mean > 0.0) || !(r > 0.0)) continue;
            const double x = (std::log(r / mean) - log_min) / log_span * nd;
            const Vec3 dir = mesh.V.row(sample.sources[static_cast<size_t>(s)]).transpose() - cf;
            const double len = dir.norm();
            const double cosine = len > 0.0 ? std::clamp(nrm.dot(dir) / len, -1.0, 1.0) : 0.0;
            const double y = fast_acos(cosine) / std::numbers::pi * na;
            const Split bx = soft_bin(x, nd), by = soft_bin(y, na);
            const double w = weight(s);
            hist[static_cast<size_t>(bx.lo * na + by.lo)] += w * (1 - bx.w_hi) * (1 - by.w_hi);
            hist[static_cast<size_t>(bx.lo * na + by.hi)] += w * (1 - bx.w_hi) * by.w_hi;
            hist[static_cast<size_t>(bx.hi * na + by.lo)] += w * bx.w_hi * (1 - by.w_hi);
            hist[static_cast<size_t>(bx.hi * na + by.hi)] += w * bx.w_hi * by.w_hi;
          }
          sc(f) = reduce(hist, na, params.reduction);
        }
      });
  return sc;
}

}  // namespace cosk::detail

namespace cosk {

Eigen::VectorXd compute_shape_context(const Mesh& mesh, const ShapeContextParams& params) {
  detail::check_shape_context_params(params);
  const HeatGeodesicSolver solver =
      precompute_heat_geodesics(mesh, {.time_factor = params.time_factor, .name = params.name});
  const detail::FarthestPointSample sample =
      detail::farthest_point_sample(mesh, params.sample_count);
  // Transposed so one vertex's distances to all samples are contiguous.
  const Eigen::MatrixXd Dt = detail::distances_from_each(solver, sample.sources).transpose();
  return detail::shape_context_from_distances(mesh, sample, Dt, params);
}

}  // namespace cosk
