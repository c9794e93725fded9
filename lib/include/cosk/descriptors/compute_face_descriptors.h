#pragma once
/// \file
/// The five per-face descriptors of the paper, each normalised to [0, 1] per shape.

#include <cosk/core/types.h>
#include <cosk/descriptors/compute_agd.h>
#include <cosk/descriptors/compute_conformal_factor.h>
#include <cosk/descriptors/compute_geodesic_to_base.h>
#include <cosk/descriptors/compute_sdf.h>
#include <cosk/descriptors/compute_shape_context.h>
#include <cosk/descriptors/normalize_descriptor.h>

#include <Eigen/Core>

#include <string>

namespace cosk {

/// Parameters of `compute_face_descriptors` and `compute_descriptor`: one block per descriptor.
struct FaceDescriptorParams {
  SdfParams sdf = {};                 ///< shape diameter function
  ConformalFactorParams cf = {};      ///< conformal factor
  ShapeContextParams sc = {};         ///< shape context (reduced to a scalar)
  AgdParams agd = {};                 ///< average geodesic distance
  GeodesicToBaseParams gb = {};       ///< geodesic distance to the base
  NormalizeParams normalize = {};     ///< percentiles of the per-shape scaling (its name is set
                                      ///< per descriptor)
  std::string name = {};              ///< shape name for error messages; when non-empty it
                                      ///< replaces the names in the blocks above
};

/// One descriptor of a mesh, raw (`compute_sdf`, `compute_conformal_factor`,
/// `compute_shape_context`, `compute_agd`, `compute_geodesic_to_base`) then normalised to
/// [0, 1] with `normalize_descriptor` weighted by face area. The flow graph runs the five as
/// separate nodes with this.
///
/// \return `#F` values in [0, 1]
/// \throws InvalidInput on bad meshes or params; SolverError when a solver fails or a value is
///         not finite (naming the shape and the descriptor)
Eigen::VectorXd compute_descriptor(const Mesh& mesh, Descriptor which,
                                   const FaceDescriptorParams& params = {});

/// All five per-face descriptors of the paper (Sec. 4: SDF, CF, SC, AGD, GB), each normalised to
/// [0, 1] per shape. The five are computed as concurrent tasks, each itself parallel; the result
/// is identical at any thread count.
///
/// \return `#F x 5` values (columns in `Descriptor` order: sdf cf sc agd gb)
/// \throws as `compute_descriptor`
FaceDescriptors compute_face_descriptors(const Mesh& mesh, const FaceDescriptorParams& params = {});

}  // namespace cosk
