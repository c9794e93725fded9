#pragma once
/// \file
/// Shape Diameter Function: the local thickness of a shape, per face.

#include <cosk/core/types.h>

#include <Eigen/Core>

#include <string>

namespace cosk {

/// Parameters of `compute_sdf`.
struct SdfParams {
  int rays = 30;                 ///< rays per face (count); stratified on the cone, deterministic
  double cone_angle = 120.0;     ///< full opening angle of the ray cone (degrees), in (0, 180)
  double offset = 1e-6;          ///< ray start offset along -normal (fraction of the bbox diagonal)
  bool reject_outliers = true;   ///< keep only hits within one standard deviation of the median
  int smoothing_rings = 0;       ///< bilateral post-smoothing window (face rings); 0: off (the
                                 ///< default: unsmoothed, rank correlation with CGAL's smoothed
                                 ///< SDF is already 0.97-0.99 on Princeton meshes)
  std::string name = {};         ///< shape name used in error messages
};

/// Shape Diameter Function (Shapira, Shamir & Cohen-Or 2008), raw, in mesh units.
///
/// For every face, `rays` rays leave the centroid inwards (along -normal) inside a cone of
/// `cone_angle`. The cone is laid in a frame attached to the face (normal, its first edge, their
/// cross product) with a fixed Fibonacci pattern of directions, so a rigid motion of the mesh
/// does not change the result and a uniform scaling scales it. Rays are cast through an Intel
/// Embree 3 BVH (one scene per call); a ray counts when its first hit is a face seen from behind
/// (the far side of the shape). Lengths are weighted by the cosine of the ray's angle to the cone
/// axis; with `reject_outliers`, only lengths within one standard deviation of the median are
/// kept (as CGAL's `sdf_values`). Faces without a valid hit take the mean of their neighbours
/// (repeated until every face has a value). Optional bilateral smoothing over `smoothing_rings`
/// rings of edge-adjacent faces. Parallel over faces, identical at any thread count.
///
/// \param mesh closed, outward-oriented triangle mesh (`validate_mesh` output)
/// \return `#F` shape diameter per face, in mesh units (about 2 r inside a tube of radius r)
/// \throws InvalidInput on an empty mesh, indices out of range or bad params
/// \throws SolverError when Embree fails or no ray hits the far side anywhere (mesh inside out
///         or not closed)
Eigen::VectorXd compute_sdf(const Mesh& mesh, const SdfParams& params = {});

}  // namespace cosk
