#include <cosk/descriptors/compute_geodesic_to_base.h>

#include "descriptors/detail/geodesic_sampling.h"

#include <cosk/core/errors.h>
#include <cosk/descriptors/heat_geodesics.h>
#include <cosk/mesh/measures.h>

#include <cmath>
#include <vector>

namespace cosk::detail {

namespace {

// Vertices whose value lies within the lowest `fraction` of the value range (at least the
// minimum itself).
std::vector<int> lowest_fraction(const Eigen::VectorXd& value, double fraction) {
  const double lo = value.minCoeff(), hi = value.maxCoeff();
  const double cut = lo + fraction * (hi - lo);
  std::vector<int> chosen;
  for (Eigen::Index v = 0; v < value.size(); ++v)
    if (value(v) <= cut) chosen.push_back(static_cast<int>(v));
  return chosen;
}

}  // namespace

void check_geodesic_to_base_params(const GeodesicToBaseParams& params) {
  const std::string& name = params.name;
  if (!(params.base_fraction >= 0.0 && params.base_fraction <= 1.0))
    throw InvalidInput(with_context(name, "GB base_fraction must lie in [0, 1]"));
  if (params.centre_sample_count < 1)
    throw InvalidInput(with_context(name, "GB centre_sample_count must be at least 1"));
  if (!params.axis.allFinite() || !(params.axis.norm() > 0.0))
    throw InvalidInput(with_context(name, "GB axis must be a non-zero finite vector"));
}

std::vector<int> base_vertices(const Mesh& mesh, const GeodesicToBaseParams& params,
                               const Eigen::VectorXd& agd_per_vertex) {
  if (params.mode == BaseMode::lowest_along_axis)
    return lowest_fraction(mesh.V * params.axis.normalized(), params.base_fraction);
  return lowest_fraction(agd_per_vertex, params.base_fraction);
}

}  // namespace cosk::detail

namespace cosk {

Eigen::VectorXd compute_geodesic_to_base(const Mesh& mesh, const GeodesicToBaseParams& params) {
  detail::check_geodesic_to_base_params(params);
  const HeatGeodesicSolver solver =
      precompute_heat_geodesics(mesh, {.time_factor = params.time_factor, .name = params.name});
  Eigen::VectorXd agd;
  if (params.mode == BaseMode::geodesic_centre) {
    const detail::FarthestPointSample sample =
        detail::farthest_point_sample(mesh, params.centre_sample_count);
    agd = detail::weighted_row_mean(detail::distances_from_each(solver, sample.sources),
                                    sample.cell_area);
  }
  const Eigen::VectorXd gb =
      heat_geodesic_distance(solver, detail::base_vertices(mesh, params, agd));
  return detail::vertex_to_face_mean(mesh, gb) / std::sqrt(surface_area(mesh));
}

}  // namespace cosk
