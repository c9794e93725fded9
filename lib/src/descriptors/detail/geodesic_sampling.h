#pragma once
// Helpers shared by AGD, GB and shape context: a deterministic farthest-point sample of source
// vertices with their cell areas, per-source heat distances computed in parallel, and fixed-order
// reductions (results independent of the thread count).

#include <cosk/core/types.h>
#include <cosk/descriptors/compute_geodesic_to_base.h>
#include <cosk/descriptors/compute_shape_context.h>
#include <cosk/descriptors/heat_geodesics.h>

#include <Eigen/Core>

#include <span>
#include <vector>

namespace cosk::detail {

struct FarthestPointSample {
  std::vector<int> sources;    // vertex indices, in selection order
  Eigen::VectorXd cell_area;   // per source: area of the vertices nearest to it (sums to area)
  Eigen::VectorXi nearest;     // #V index into `sources` of the nearest source
};

// Farthest-point sampling over edge-graph (Dijkstra) distances, seeded at the vertex nearest the
// area-weighted centroid of the surface; ties go to the lowest vertex index. Returns at most
// `count` sources (fewer when every vertex is already a source).
FarthestPointSample farthest_point_sample(const Mesh& mesh, int count);

// #V x #sources: column j is the heat-method distance from sources[j]. Sources are solved in
// parallel, each into its own column.
Eigen::MatrixXd distances_from_each(const HeatGeodesicSolver& solver, std::span<const int> sources);

// Row-wise weighted mean sum_j w_j D(i,j) / sum_j w_j, summed in column order (deterministic).
Eigen::VectorXd weighted_row_mean(const Eigen::MatrixXd& D, const Eigen::VectorXd& weights);

// #F mean of the three vertex values of every face.
Eigen::VectorXd vertex_to_face_mean(const Mesh& mesh, const Eigen::VectorXd& per_vertex);

// Throws InvalidInput for bad shape-context bins/radii/sample count.
void check_shape_context_params(const ShapeContextParams& params);

// #F shape context from the distances `Dt` (#sources x #V, row j from sample.sources[j]);
// ignores params.sample_count and params.time_factor. Parallel over faces.
Eigen::VectorXd shape_context_from_distances(const Mesh& mesh, const FarthestPointSample& sample,
                                             const Eigen::MatrixXd& Dt,
                                             const ShapeContextParams& params);

// Throws InvalidInput for a bad axis / base fraction / centre sample count.
void check_geodesic_to_base_params(const GeodesicToBaseParams& params);

// Base vertices: lowest `base_fraction` of the extent along `axis`, or of the range of
// `agd_per_vertex` (used only in geodesic_centre mode).
std::vector<int> base_vertices(const Mesh& mesh, const GeodesicToBaseParams& params,
                               const Eigen::VectorXd& agd_per_vertex);

}  // namespace cosk::detail
