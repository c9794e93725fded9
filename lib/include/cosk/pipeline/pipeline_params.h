#pragma once
/// \file
/// Parameters of the whole family pipeline, shared by `run_family_sequential` (lib) and
/// `run_family_pipeline` (graph): the same values give the same results in both.

#include <cosk/descriptors/compute_face_descriptors.h>
#include <cosk/descriptors/edge_histograms.h>
#include <cosk/family/cluster_family.h>
#include <cosk/io/read_mesh.h>
#include <cosk/mesh/validate_mesh.h>
#include <cosk/prune/prune_semantic.h>
#include <cosk/prune/prune_skeleton.h>
#include <cosk/segment/cosegment.h>
#include <cosk/skeleton/extract_skeleton_contraction.h>
#include <cosk/skeleton/extract_skeleton_mcf.h>
#include <cosk/skeleton/resample_skeleton.h>
#include <cosk/skeleton/skeletonizer.h>

#include <cstdint>
#include <filesystem>
#include <string>

namespace cosk {

/// What the pipeline does with a shape that fails (bad file, solver failure, time budget).
enum class ErrorPolicy {
  skip_shape,  ///< record the failure, let the family go on without the shape (default)
  fail_fast,   ///< stop the whole run and rethrow the first failure
};

struct PipelineParams {
  SkeletonMethod method = SkeletonMethod::mcf;  ///< per-shape skeletoniser
  int parts = 0;            ///< C, the number of part clusters; 0: suggested from the eigengap
  std::uint64_t seed = 1;   ///< seed of every randomised step (k-means)
  ErrorPolicy error_policy = ErrorPolicy::skip_shape;  ///< what a failing shape does to the run
  double shape_time_budget = 0.0;  ///< seconds a shape may spend in its per-shape stages; 0: none
  /// Folder of the per-shape result cache (`shape_cache.h`); empty: no cache.
  std::filesystem::path cache_dir = {};
  std::string cache_tag = {};  ///< names custom per-shape steps in the cache key (see shape_cache.h)

  ReadMeshParams read{};                 ///< mesh reading limits
  ValidateParams validate{};             ///< what validation repairs or rejects
  McfParams mcf{};                       ///< mean-curvature-flow skeleton
  ContractionParams contraction{};       ///< mesh-contraction skeleton
  ResampleParams resample{};             ///< resampling to ~100 edges
  FaceDescriptorParams descriptors{};    ///< the five per-face descriptors
  HistogramParams histograms{};          ///< edge histograms (50 bins)
  ClusterParams cluster{};               ///< affinities + AASC + k-means (parts/seed overridden)
  SemanticPruneParams semantic_prune{};  ///< label clean-up (~10 % of edges)
  SkeletonPruneParams skeleton_prune{};  ///< joint-node pruning (~75 %)
  CosegmentParams cosegment{};           ///< graph-cut co-segmentation
};

}  // namespace cosk
