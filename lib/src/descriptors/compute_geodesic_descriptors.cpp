#include <cosk/descriptors/compute_geodesic_descriptors.h>

#include "descriptors/detail/geodesic_sampling.h"

#include <cosk/core/errors.h>
#include <cosk/descriptors/heat_geodesics.h>
#include <cosk/mesh/measures.h>

#include <cmath>

namespace cosk {

GeodesicDescriptors compute_geodesic_descriptors(const Mesh& mesh,
                                                 const GeodesicDescriptorsParams& params) {
  const ShapeContextParams sc_params{.sample_count = params.sample_count,
                                     .distance_bins = params.distance_bins,
                                     .angle_bins = params.angle_bins,
                                     .min_radius = params.min_radius,
                                     .max_radius = params.max_radius,
                                     .reduction = params.reduction,
                                     .time_factor = params.time_factor,
                                     .name = params.name};
  const GeodesicToBaseParams gb_params{.mode = params.base_mode,
                                       .axis = params.axis,
                                       .base_fraction = params.base_fraction,
                                       .centre_sample_count = params.sample_count,
                                       .time_factor = params.time_factor,
                                       .name = params.name};
  detail::check_shape_context_params(sc_params);
  detail::check_geodesic_to_base_params(gb_params);

  const HeatGeodesicSolver solver =
      precompute_heat_geodesics(mesh, {.time_factor = params.time_factor, .name = params.name});
  const detail::FarthestPointSample sample =
      detail::farthest_point_sample(mesh, params.sample_count);
  const Eigen::MatrixXd D = detail::distances_from_each(solver, sample.sources);
  const double scale = 1.0 / std::sqrt(surface_area(mesh));

  GeodesicDescriptors out;
  const Eigen::VectorXd agd = detail::weighted_row_mean(D, sample.cell_area);
  out.agd = detail::vertex_to_face_mean(mesh, agd) * scale;
  const Eigen::VectorXd gb =
      heat_geodesic_distance(solver, detail::base_vertices(mesh, gb_params, agd));
  out.gb = detail::vertex_to_face_mean(mesh, gb) * scale;
  out.sc = detail::shape_context_from_distances(mesh, sample, D.transpose(), sc_params);
  return out;
}

}  // namespace cosk
