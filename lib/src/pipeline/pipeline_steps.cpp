#include <cosk/pipeline/pipeline_steps.h>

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
#include <cosk/skeleton/feature_transform.h>
#include <cosk/skeleton/keep_nodes_inside.h>
#include <cosk/skeleton/resample_skeleton.h>

namespace cosk {

PipelineSteps default_pipeline_steps(const PipelineParams& params) {
  PipelineSteps steps;
  steps.read = [p = params.read](const std::filesystem::path& path) { return read_mesh(path, p); };
  steps.validate = [p = params.validate](const Mesh& mesh, const std::string& name) {
    return validate_mesh(mesh, name, p);
  };
  if (params.method == SkeletonMethod::mcf)
    steps.skeletonize = [p = params.mcf](const Mesh& mesh) { return extract_skeleton_mcf(mesh, p); };
  else
    steps.skeletonize = [p = params.contraction](const Mesh& mesh) {
      return extract_skeleton_contraction(mesh, p);
    };
  steps.refine_skeleton = [p = params.resample](const Mesh& mesh, const Skeleton& raw) {
    return feature_transform(mesh, keep_nodes_inside(mesh, resample_skeleton(raw, p)));
  };
  for (int k = 0; k < descriptor_count; ++k)
    steps.descriptors[static_cast<size_t>(k)] = [p = params.descriptors, k](const Mesh& mesh) {
      return compute_descriptor(mesh, static_cast<Descriptor>(k), p);
    };
  steps.histograms = [p = params.histograms](const Mesh& mesh, const Skeleton& skeleton,
                                             const FaceDescriptors& descriptors) {
    return edge_histograms(mesh, skeleton, descriptors, p);
  };
  ClusterParams cluster = params.cluster;
  cluster.parts = params.parts;
  cluster.seed = params.seed;
  steps.cluster = [cluster](const std::vector<std::string>&, const std::vector<EdgeHistograms>& shapes) {
    return cluster_family(shapes, cluster);
  };
  steps.prune_semantic = [p = params.semantic_prune](const Skeleton& skeleton,
                                                     const Eigen::VectorXi& labels) {
    return prune_semantic(skeleton, labels, p);
  };
  steps.prune_skeleton = [p = params.skeleton_prune](const Skeleton& skeleton,
                                                     const Eigen::VectorXi& labels) {
    return prune_skeleton(skeleton, labels, p);
  };
  steps.cosegment = [p = params.cosegment](const Mesh& mesh, const CoSkeleton& coskeleton,
                                           int parts) { return cosegment(mesh, coskeleton, parts, p); };
  return steps;
}

}  // namespace cosk
