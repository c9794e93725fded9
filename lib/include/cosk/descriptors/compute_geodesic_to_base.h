#pragma once
/// \file
/// Geodesic distance to the shape's base (Sidi, van Kaick, Kleiman, Zhang & Cohen-Or,
/// "Unsupervised co-segmentation of a set of shapes via descriptor-space spectral clustering",
/// SIGGRAPH Asia 2011).

#include <cosk/core/types.h>

#include <Eigen/Core>

#include <string>

namespace cosk {

/// How the base of a shape is chosen.
enum class BaseMode {
  lowest_along_axis,  ///< vertices within the lowest `base_fraction` of the extent along `axis`
  geodesic_centre,    ///< orientation-free: vertices within the lowest `base_fraction` of the
                      ///< AGD range (the geodesic centre and its immediate surroundings)
};

/// Parameters of `compute_geodesic_to_base`.
///
/// Default base: `lowest_along_axis` (y up), chosen by the co-segmentation accuracy ablation
/// (bench/ACCURACY.md, family-matched accuracy, geodesic_centre -> lowest along y): Plier
/// 45.9 -> 70.1, COSEG chairs 41.4 -> 75.2, FourLeg (proxy) 54.4 -> 60.2, synthetic humanoids
/// 55.8 -> 67.0, synthetic quadrupeds 64.3 -> 62.2. The geodesic-centre base makes GB nearly a
/// copy of AGD. Per shape (42 Princeton meshes, 3 per category, share of the per-face variance
/// explained by the benchmark's first segmentation): geodesic_centre 0.43, lowest along y 0.67
/// (x 0.71, z 0.66). `geodesic_centre` stays available for families that are not consistently
/// oriented (it keeps GB invariant to rigid motion).
struct GeodesicToBaseParams {
  BaseMode mode = BaseMode::lowest_along_axis;  ///< default: lowest along `axis` (see above)
  Vec3 axis = Vec3::UnitY();   ///< "up" direction for lowest_along_axis (unit-free, normalised)
  double base_fraction = 0.02;  ///< fraction of the axis extent / AGD range taken as base (0..1)
  /// lowest_along_axis only: every downward extremity whose lowest point is within this
  /// fraction of the extent above the shape's lowest point is a ground contact, and its own
  /// lowest `base_fraction` joins the base (a raised foot counts as a foot). Extremities are
  /// the minima of the height over the surface that stand out by at least `base_fraction`
  /// (0-dimensional persistence). 0: the lowest `base_fraction` of the whole shape only.
  /// Default 0.1: with the base at a raised foot's own lowest point too, the legs of one family
  /// get comparable GB (bench/ACCURACY.md: on its own it splits legs along their length, but
  /// with the refinement's tip covariate, which models that trend, the synthetic families gain
  /// 7-9 points and Plier 6; COSEG chairs, without the covariate, 73.7 -> 72.9 %).
  double contact_band = 0.1;
  int centre_sample_count = 32;  ///< FPS sources for the AGD that locates the geodesic centre
  double time_factor = 2.0;     ///< heat-method m in t = m h^2 (dimensionless)
  std::string name = {};        ///< shape name used in error messages (may be empty)
};

/// Geodesic distance from every face to the base of the shape, by the heat method from all
/// base vertices at once; per face the mean of its three vertices. Distances are divided by
/// sqrt(surface area): invariant to uniform scaling; `geodesic_centre` is also invariant to
/// rigid motion, `lowest_along_axis` by construction is not.
/// \param mesh closed triangle mesh, one connected component, `#V x 3` / `#F x 3`
/// \return `#F` raw GB (un-normalised; in units of sqrt(area)), 0 on the base
/// \throws InvalidInput on a bad mesh, a zero axis, base_fraction outside [0, 1] or
///         centre_sample_count < 1
/// \throws SolverError when the heat method fails
Eigen::VectorXd compute_geodesic_to_base(const Mesh& mesh, const GeodesicToBaseParams& params = {});

}  // namespace cosk
