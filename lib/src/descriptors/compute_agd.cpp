#include <cosk/descriptors/compute_agd.h>

#include "descriptors/detail/geodesic_sampling.h"

#include <cosk/core/errors.h>
#include <cosk/descriptors/heat_geodesics.h>
#include <cosk/mesh/measures.h>

#include <cmath>

namespace cosk {

Eigen::VectorXd compute_agd(const Mesh& mesh, const AgdParams& params) {
  if (params.sample_count < 1)
    throw InvalidInput(with_context(params.name, "AGD sample_count must be at least 1"));
  const HeatGeodesicSolver solver =
      precompute_heat_geodesics(mesh, {.time_factor = params.time_factor, .name = params.name});
  const detail::FarthestPointSample sample =
      detail::farthest_point_sample(mesh, params.sample_count);
  const Eigen::MatrixXd D = detail::distances_from_each(solver, sample.sources);
  const Eigen::VectorXd agd = detail::weighted_row_mean(D, sample.cell_area);
  return detail::vertex_to_face_mean(mesh, agd) / std::sqrt(surface_area(mesh));
}

}  // namespace cosk
