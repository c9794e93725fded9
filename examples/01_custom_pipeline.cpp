// Example 1: a custom family pipeline on the flow graph.
//
//   synth quadrupeds -> OFF files
//   read -> validate -> [contraction skeletoniser] -> refine
//        -> {sdf, cf, [height instead of sc], agd, gb} -> histograms
//        ==> cluster ==> prune_semantic -> prune_skeleton -> cosegment -> [report stage] -> done
//
// Two default steps are swapped (the skeletoniser and one descriptor) and one stage is added,
// without touching the graph's internals. Usage: 01_custom_pipeline [OUTPUT_FOLDER]

#include <cosk/cosk.h>

#include <cstdio>
#include <mutex>

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  const fs::path dir = argc > 1 ? fs::path(argv[1]) : fs::temp_directory_path() / "cosk_example_01";
  fs::create_directories(dir);

  // A small labelled family written as OFF files.
  std::vector<fs::path> files;
  for (const cosk::SynthShape& shape : cosk::synth_family({.family = cosk::SynthFamily::humanoid, .count = 4, .seed = 5})) {
    files.push_back(dir / (shape.name + ".off"));
    cosk::write_off(files.back(), shape.mesh);
  }

  cosk::PipelineParams params;
  params.parts = 4;
  cosk::PipelineSteps steps = cosk::default_pipeline_steps(params);
  // Swap the skeletoniser: Au et al.'s mesh contraction instead of mean curvature flow.
  steps.skeletonize = [](const cosk::Mesh& mesh) { return cosk::extract_skeleton_contraction(mesh); };
  // Swap a descriptor: normalised height of the face centroid instead of the shape context.
  steps.descriptors[static_cast<size_t>(cosk::Descriptor::sc)] = [](const cosk::Mesh& mesh) {
    const cosk::MatX3d c = cosk::face_centroids(mesh);
    const double lo = c.col(1).minCoeff(), hi = c.col(1).maxCoeff();
    return Eigen::VectorXd((c.col(1).array() - lo) / std::max(hi - lo, 1e-12));
  };
  // Add a stage after co-segmentation.
  std::mutex print;
  std::vector<cosk::ExtraStage> extra = {{"report", [&](const cosk::ShapeOutcome& shape) {
    const cosk::SkeletonStats s = cosk::skeleton_stats(shape.coskeleton->skeleton);
    std::lock_guard lock(print);
    std::printf("%s: co-skeleton %d nodes, %d edges, %d leaves, %d branch nodes\n", shape.name.c_str(),
                s.nodes, s.edges, s.leaves, s.branches);
  }}};

  const cosk::FamilyResult result = cosk::run_family_pipeline(files, params, steps, {.threads = 2}, extra);
  std::printf("%zu shapes done, %zu failed, alpha:", result.shapes.size(), result.failures.size());
  for (double a : result.clustering.alpha) std::printf(" %.3f", a);
  std::printf("\n");
  return result.shapes.size() == files.size() ? 0 : 1;
}
