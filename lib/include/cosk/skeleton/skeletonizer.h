#pragma once
/// \file
/// Pluggable skeletonisers: any callable that turns a mesh into a skeleton with its vertex
/// correspondence can drive the pipeline (the paper: "any curve-skeleton method may be used").

#include <cosk/core/types.h>

#include <functional>
#include <string>

namespace cosk {

/// A skeletoniser: a closed, validated mesh (`#V x 3`, `#F x 3`) in; a Skeleton out with
/// `nodes`, `edges` (one connected graph) and `vertex_to_node` (`#V`, every vertex mapped to
/// exactly one node). `face_to_edge` may stay empty: `feature_transform` fills it later.
/// Must be pure (same mesh, same skeleton) and may throw InvalidInput / SolverError.
using Skeletonizer = std::function<Skeleton(const Mesh&)>;

/// The built-in skeletonisation methods.
enum class SkeletonMethod {
  mcf,          ///< mean curvature flow (`extract_skeleton_mcf`, Tagliasacchi et al. 2012)
  contraction,  ///< mesh contraction (`extract_skeleton_contraction`, Au et al. 2008)
};

/// Parses "mcf" or "contraction" into a SkeletonMethod. \throws InvalidInput for an unknown name.
SkeletonMethod parse_skeleton_method(const std::string& name);

/// Returns the built-in skeletoniser for `method` with its default parameters; `shape_name`
/// is used in error messages.
Skeletonizer make_skeletonizer(SkeletonMethod method, const std::string& shape_name = {});

}  // namespace cosk
