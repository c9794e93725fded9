#pragma once
/// \file
/// The steps of the family pipeline as swappable callables. Both engines
/// (`run_family_sequential` and the flow graph's `run_family_pipeline`) call exactly these, so a
/// user can replace any step (their own skeletoniser, another descriptor, another segmenter)
/// without touching either engine, and both engines keep giving equal results.
///
///   read -> validate -> skeletonize -> refine_skeleton (resample + feature transform)
///        -> descriptors[0..4] (independent) -> histograms
///   ==> cluster (family barrier) ==> prune_semantic -> prune_skeleton -> cosegment

#include <cosk/core/types.h>
#include <cosk/pipeline/pipeline_params.h>

#include <array>
#include <filesystem>
#include <functional>
#include <vector>

namespace cosk {

struct PipelineSteps {
  /// Reads a mesh file (no validation).
  std::function<Mesh(const std::filesystem::path&)> read;
  /// Returns a clean closed mesh or throws InvalidInput naming the shape.
  std::function<Mesh(const Mesh&, const std::string& name)> validate;
  /// Mesh -> raw curve skeleton with `vertex_to_node` (any method; see skeletonizer.h).
  Skeletonizer skeletonize;
  /// Raw skeleton -> resampled skeleton with its feature transform (`face_to_edge`).
  std::function<Skeleton(const Mesh&, const Skeleton&)> refine_skeleton;
  /// The five per-face descriptors, each normalised to [0, 1]; independent of each other.
  std::array<std::function<Eigen::VectorXd(const Mesh&)>, descriptor_count> descriptors;
  /// Per-edge histograms of the descriptors through the feature transform.
  std::function<EdgeHistograms(const Mesh&, const Skeleton&, const FaceDescriptors&)> histograms;
  /// The family barrier: the names and histograms of every shape that reached it, in ShapeId
  /// (name) order -> clustering. (The names let a distributed engine place shapes of other
  /// processes in the same order; cosk's own clustering ignores them.)
  std::function<FamilyClustering(const std::vector<std::string>& names,
                                 const std::vector<EdgeHistograms>& histograms)>
      cluster;
  /// Label clean-up on one shape's skeleton.
  std::function<Eigen::VectorXi(const Skeleton&, const Eigen::VectorXi&)> prune_semantic;
  /// Joint-node pruning of one shape's skeleton.
  std::function<CoSkeleton(const Skeleton&, const Eigen::VectorXi&)> prune_skeleton;
  /// Face labels of one shape from its co-skeleton; `parts` is the family's C.
  std::function<Segmentation(const Mesh&, const CoSkeleton&, int parts)> cosegment;
};

/// The default steps for `params` (cosk's own implementations), params captured by value.
PipelineSteps default_pipeline_steps(const PipelineParams& params);

}  // namespace cosk
