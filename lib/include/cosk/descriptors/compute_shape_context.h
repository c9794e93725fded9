#pragma once
/// \file
/// Geodesic shape context per face (Belongie, Malik & Puzicha, "Shape matching and object
/// recognition using shape contexts", PAMI 2002, as used on surfaces by Sidi et al. 2011),
/// reduced to one scalar per face.

#include <cosk/core/types.h>

#include <Eigen/Core>

#include <string>

namespace cosk {

/// How the per-face shape-context histogram is reduced to one number. Measured share of per-face
/// variance explained by Princeton segmentations (face-mean radii; Human 1 / Human 16 / FourLeg
/// 381 / Teddy 167 / Ant 84 / Plier 201 / Airplane 72): entropy .40 .43 .14 .09 .21 .01 .27,
/// peak .22 .42 .17 .19 .33 .01 .14, mean_cosine .08 .10 .23 .11 .10 .00 .05. Entropy is the
/// default: best on average and bounded in [0, 1].
enum class ShapeContextReduction {
  entropy,      ///< normalised Shannon entropy of the histogram, in [0, 1] (default)
  peak,         ///< mass of the fullest bin, in [1/bins, 1]
  mean_cosine,  ///< histogram mean of cos(angle to the normal), in [-1, 1]
};

/// The length unit of the shape-context radii.
enum class ShapeContextRadius {
  face_mean_distance,  ///< the face's own mean geodesic distance (Belongie et al.'s mean radius)
  surface_scale,       ///< sqrt(surface area), one unit for the whole shape
};

/// Parameters of `compute_shape_context`.
struct ShapeContextParams {
  int sample_count = 128;   ///< farthest-point source vertices standing for "the other surface"
  int distance_bins = 5;    ///< log-distance bins (count)
  int angle_bins = 6;       ///< bins of the angle between the face normal and the direction to
                            ///< the other surface, uniform over [0, pi] (count)
  double min_radius = 0.125;  ///< inner log-bin edge, as a multiple of the face's mean geodesic
                              ///< distance (dimensionless)
  double max_radius = 2.0;    ///< outer log-bin edge, same unit (dimensionless)
  ShapeContextRadius radius_unit = ShapeContextRadius::face_mean_distance;  ///< unit of radii
  ShapeContextReduction reduction = ShapeContextReduction::entropy;  ///< histogram -> scalar
  double time_factor = 2.0;  ///< heat-method m in t = m h^2 (dimensionless)
  std::string name = {};     ///< shape name used in error messages (may be empty)
};

/// Shape context of every face: a histogram of the rest of the surface over log geodesic
/// distance (normalised by the face's mean geodesic distance, as Belongie et al. normalise by
/// the mean radius) x angle between the face normal and the direction to the other surface,
/// reduced to one scalar (`reduction`). "The other surface" is a deterministic farthest-point
/// sample of vertices, each weighted by its FPS cell area; distances by the prefactored heat
/// method, one solve per sample, in parallel. Bins are filled bilinearly (soft binning) so the
/// value varies smoothly. Invariant to rigid motion and uniform scaling (up to sampling ties);
/// identical at any thread count.
/// \param mesh closed triangle mesh, one connected component, `#V x 3` / `#F x 3`
/// \return `#F` raw SC (un-normalised), range given by `reduction`
/// \throws InvalidInput on a bad mesh, sample_count < 1, fewer than one bin, or radii not
///         0 < min_radius < max_radius
/// \throws SolverError when the heat method fails
Eigen::VectorXd compute_shape_context(const Mesh& mesh, const ShapeContextParams& params = {});

}  // namespace cosk
