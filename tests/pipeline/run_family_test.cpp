// The whole pipeline with cosk's own steps on a small synthetic family: both engines, equal
// results, bad members recorded while the good ones finish.

#include <cosk/graph/run_family_pipeline.h>
#include <cosk/io/write_mesh.h>
#include <cosk/pipeline/run_family_sequential.h>
#include <cosk/skeleton/skeleton_topology.h>
#include <cosk/synth/synth_family.h>

#include "support/test_data.h"

#include <gtest/gtest.h>

#include <fstream>

using namespace cosk;
namespace fs = std::filesystem;

namespace {

// Four quadrupeds written as OFF files (generated once per test binary).
const std::vector<fs::path>& quadruped_files() {
  static const std::vector<fs::path> files = [] {
    const fs::path dir = fs::path(COSK_TEST_BINARY_DIR) / "scratch" / "pipeline_quadrupeds";
    fs::create_directories(dir);
    std::vector<fs::path> paths;
    for (const SynthShape& shape : synth_family({.family = SynthFamily::quadruped, .count = 4, .seed = 7})) {
      paths.push_back(dir / (shape.name + ".off"));
      write_off(paths.back(), shape.mesh);
    }
    return paths;
  }();
  return files;
}

PipelineParams params_with_parts(int parts) {
  PipelineParams params;
  params.parts = parts;
  params.seed = 3;
  return params;
}

void expect_equal(const FamilyResult& a, const FamilyResult& b) {
  ASSERT_EQ(a.shapes.size(), b.shapes.size());
  EXPECT_EQ(a.clustering.alpha, b.clustering.alpha);
  for (size_t i = 0; i < a.shapes.size(); ++i) {
    SCOPED_TRACE(a.shapes[i].name);
    EXPECT_EQ(a.shapes[i].skeleton->nodes, b.shapes[i].skeleton->nodes);
    EXPECT_EQ(a.shapes[i].skeleton->edges, b.shapes[i].skeleton->edges);
    EXPECT_EQ(a.shapes[i].histograms->H, b.shapes[i].histograms->H);
    EXPECT_EQ(a.shapes[i].coskeleton->edge_label, b.shapes[i].coskeleton->edge_label);
    EXPECT_EQ(a.shapes[i].coskeleton->skeleton.edges, b.shapes[i].coskeleton->skeleton.edges);
    EXPECT_EQ(a.shapes[i].segmentation->face_label, b.shapes[i].segmentation->face_label);
  }
}

}  // namespace

TEST(RunFamily, EveryShapeGetsALabelledCoSkeletonAndSegmentation) {
  const FamilyResult result = run_family_sequential(quadruped_files(), params_with_parts(5));
  ASSERT_EQ(result.shapes.size(), 4u) << (result.failures.empty() ? "" : result.failures[0].message);
  EXPECT_EQ(result.clustering.parts, 5);
  for (const ShapeOutcome& shape : result.shapes) {
    const SkeletonTopology before = skeleton_topology(*shape.skeleton);
    const SkeletonTopology after = skeleton_topology(shape.coskeleton->skeleton);
    EXPECT_EQ(before.leaves, after.leaves);
    EXPECT_EQ(before.branch_nodes, after.branch_nodes);
    EXPECT_EQ(before.cycles, after.cycles);
    EXPECT_LT(after.joints, before.joints);
    EXPECT_EQ(shape.segmentation->face_label.size(), shape.faces);
    EXPECT_GE(shape.segmentation->face_label.minCoeff(), 0);
    EXPECT_LT(shape.segmentation->face_label.maxCoeff(), 5);
  }
}

TEST(RunFamily, FlowGraphEqualsSequentialAtOneAndTwoThreads) {
  const FamilyResult reference = run_family_sequential(quadruped_files(), params_with_parts(5));
  for (int threads : {1, 2}) {
    SCOPED_TRACE(threads);
    expect_equal(reference, run_family_pipeline(quadruped_files(), params_with_parts(5), {.threads = threads}));
  }
}

TEST(RunFamily, BadMembersAreRecordedAndTheGoodOnesFinish) {
  const fs::path dir = cosk::test::scratch_dir();
  std::vector<fs::path> files = quadruped_files();
  std::ofstream(dir / "truncated.off") << "OFF\n8 12 0\n0 0 0\n";
  std::ofstream(dir / "empty.obj");
  files.push_back(dir / "truncated.off");
  files.push_back(dir / "empty.obj");
  const FamilyResult result = run_family_pipeline(files, params_with_parts(5), {.threads = 2});
  EXPECT_EQ(result.shapes.size(), 4u);
  ASSERT_EQ(result.failures.size(), 2u);
  for (const ShapeFailure& failure : result.failures) {
    EXPECT_EQ(failure.error, "InvalidInput");
    EXPECT_NE(failure.message.find(failure.path.filename().string()), std::string::npos) << failure.message;
  }
}
