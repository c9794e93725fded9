#pragma once
/// \file
/// AGD, GB and SC of one mesh from one shared heat-method factorisation and one shared set of
/// farthest-point sources: the same definitions as `compute_agd`, `compute_geodesic_to_base` and
/// `compute_shape_context`, at roughly a third of their summed cost.

#include <cosk/core/types.h>
#include <cosk/descriptors/compute_geodesic_to_base.h>
#include <cosk/descriptors/compute_shape_context.h>

#include <Eigen/Core>

#include <string>

namespace cosk {

/// Parameters of `compute_geodesic_descriptors`.
struct GeodesicDescriptorsParams {
  int sample_count = 128;      ///< FPS sources shared by AGD, the GB centre and SC (count)
  BaseMode base_mode = BaseMode::lowest_along_axis;  ///< see GeodesicToBaseParams::mode (same default)
  Vec3 axis = Vec3::UnitY();    ///< "up" for BaseMode::lowest_along_axis (normalised)
  double base_fraction = 0.02;  ///< fraction of the axis extent / AGD range taken as base (0..1)
  int distance_bins = 5;        ///< SC log-distance bins (count)
  int angle_bins = 6;           ///< SC angle bins over [0, pi] (count)
  double min_radius = 0.125;    ///< SC inner log-bin edge, multiple of the face's mean distance
  double max_radius = 2.0;      ///< SC outer log-bin edge, multiple of the face's mean distance
  ShapeContextReduction reduction = ShapeContextReduction::entropy;  ///< SC histogram -> scalar
  double time_factor = 2.0;     ///< heat-method m in t = m h^2 (dimensionless)
  std::string name = {};        ///< shape name used in error messages (may be empty)
};

/// The three geodesic descriptors of a mesh, raw (un-normalised), `#F` each.
struct GeodesicDescriptors {
  Eigen::VectorXd agd;  ///< `#F` average geodesic distance / sqrt(area) (Hilaga et al. 2001)
  Eigen::VectorXd gb;   ///< `#F` geodesic distance to the base / sqrt(area) (Sidi et al. 2011)
  Eigen::VectorXd sc;   ///< `#F` reduced shape context (Belongie et al. 2002)
};

/// AGD, GB and SC together: one `precompute_heat_geodesics`, one FPS sample of `sample_count`
/// sources solved in parallel, AGD from all of them, the GB base from that AGD (or the axis),
/// SC histograms over the same sources. Identical at any thread count; invariant to rigid
/// motion and uniform scaling (GB with lowest_along_axis: to scaling only).
/// \param mesh closed triangle mesh, one connected component, `#V x 3` / `#F x 3`
/// \return the three `#F` descriptors
/// \throws InvalidInput on a bad mesh or parameters (as the three single steps)
/// \throws SolverError when the heat method fails
GeodesicDescriptors compute_geodesic_descriptors(const Mesh& mesh,
                                                 const GeodesicDescriptorsParams& params = {});

}  // namespace cosk
