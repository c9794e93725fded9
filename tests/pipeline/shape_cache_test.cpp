// The per-shape result cache: keyed by the mesh bytes and the per-shape parameters only, exact,
// robust to damaged entries, and a re-run from it equals a run without it in both engines.

#include <cosk/core/errors.h>
#include <cosk/graph/run_family_pipeline.h>
#include <cosk/io/write_mesh.h>
#include <cosk/pipeline/run_family_sequential.h>
#include <cosk/pipeline/shape_cache.h>
#include <cosk/skeleton/skeleton_topology.h>
#include <cosk/synth/shapes.h>
#include <cosk/synth/synth_family.h>

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <functional>
#include <iterator>

using namespace cosk;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(COSK_TEST_BINARY_DIR) / "scratch" / "shape_cache" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Three small quadrupeds as OFF files.
std::vector<fs::path> family_files(const fs::path& dir) {
  fs::create_directories(dir);
  std::vector<fs::path> paths;
  for (const SynthShape& shape : synth_family({.family = SynthFamily::quadruped, .count = 3, .seed = 5})) {
    paths.push_back(dir / (shape.name + ".off"));
    write_off(paths.back(), shape.mesh);
  }
  return paths;
}

void expect_same_shapes(const FamilyResult& a, const FamilyResult& b) {
  ASSERT_EQ(a.shapes.size(), b.shapes.size());
  EXPECT_EQ(a.clustering.alpha, b.clustering.alpha);
  for (size_t i = 0; i < a.shapes.size(); ++i) {
    SCOPED_TRACE(a.shapes[i].name);
    EXPECT_EQ(a.shapes[i].vertices, b.shapes[i].vertices);
    EXPECT_EQ(a.shapes[i].faces, b.shapes[i].faces);
    EXPECT_EQ(a.shapes[i].input_face, b.shapes[i].input_face);
    EXPECT_EQ(a.shapes[i].skeleton->nodes, b.shapes[i].skeleton->nodes);
    EXPECT_EQ(a.shapes[i].skeleton->face_to_edge, b.shapes[i].skeleton->face_to_edge);
    EXPECT_EQ(a.shapes[i].histograms->H, b.shapes[i].histograms->H);
    EXPECT_EQ(a.shapes[i].histograms->tip_distance, b.shapes[i].histograms->tip_distance);
    EXPECT_EQ(a.shapes[i].cluster_labels, b.shapes[i].cluster_labels);
    EXPECT_EQ(a.shapes[i].coskeleton->edge_label, b.shapes[i].coskeleton->edge_label);
    EXPECT_EQ(a.shapes[i].segmentation->face_label, b.shapes[i].segmentation->face_label);
  }
}

ShapeOutcome small_outcome() {
  ShapeOutcome s{.name = "s", .path = "s.off"};
  s.vertices = 4;
  s.faces = 2;
  s.input_face = (Eigen::VectorXi(3) << 1, 0, 1).finished();
  Skeleton k;
  k.nodes = (MatX3d(3, 3) << 0, 0, 0, 1, 0.5, 0, 2, 0, 1.0 / 3.0).finished();
  k.edges = (MatX2i(3, 2) << 0, 1, 1, 2, 2, 0).finished();  // a loop: one cycle
  k.vertex_to_node = (Eigen::VectorXi(4) << 0, 1, 2, 2).finished();
  k.face_to_edge = (Eigen::VectorXi(2) << 1, 0).finished();
  s.skeleton = share(std::move(k));
  EdgeHistograms h;
  h.bins = 2;
  h.H = Eigen::MatrixXd::Zero(3, 10);
  h.H(0, 0) = 0.1;
  h.H(0, 1) = 0.9;
  h.H(1, 3) = 1.0;
  h.empty = {false, true, true};
  s.histograms = share(std::move(h));
  return s;
}

}  // namespace

TEST(ShapeCache, KeyChangesWithTheMeshBytesAndPerShapeParametersOnly) {
  const fs::path dir = scratch("key");
  write_off(dir / "a.off", make_capsule(1.0, 0.3, 0.2));
  write_off(dir / "b.off", make_capsule(1.1, 0.3, 0.2));
  const PipelineParams base;
  const std::string key = shape_cache_key(dir / "a.off", base);
  EXPECT_EQ(key.size(), 16u);
  EXPECT_EQ(shape_cache_key(dir / "a.off", base), key);
  EXPECT_NE(shape_cache_key(dir / "b.off", base), key);

  PipelineParams after_barrier = base;  // clustering, pruning, segmentation: same entries
  after_barrier.parts = 7;
  after_barrier.seed = 99;
  after_barrier.cluster.kernel = AffinityKernel::local_scaling;
  after_barrier.semantic_prune.fraction = 0.3;
  after_barrier.cosegment.smoothness = 5.0;
  after_barrier.cache_dir = dir;
  EXPECT_EQ(shape_cache_key(dir / "a.off", after_barrier), key);

  for (const auto& change : std::vector<std::function<void(PipelineParams&)>>{
           [](PipelineParams& p) { p.method = SkeletonMethod::contraction; },
           [](PipelineParams& p) { p.mcf.omega_p = 0.3; },
           [](PipelineParams& p) { p.resample.target_edges = 80; },
           [](PipelineParams& p) { p.descriptors.sdf.rays = 20; },
           [](PipelineParams& p) { p.descriptors.gb.axis = Vec3::UnitZ(); },
           [](PipelineParams& p) { p.histograms.bins = 25; },
           [](PipelineParams& p) { p.validate.keep_largest_component = true; },
           [](PipelineParams& p) { p.cache_tag = "my skeletoniser v2"; }}) {
    PipelineParams changed = base;
    change(changed);
    EXPECT_NE(shape_cache_key(dir / "a.off", changed), key);
  }
  EXPECT_THROW(shape_cache_key(dir / "missing.off", base), IoError);
}

TEST(ShapeCache, EntriesRoundTripBitForBitAndDamagedOnesAreMisses) {
  const fs::path dir = scratch("entries");
  const ShapeOutcome shape = small_outcome();
  EXPECT_FALSE(read_cached_shape(dir, "0123456789abcdef"));
  write_cached_shape(dir, "0123456789abcdef", shape);
  const auto back = read_cached_shape(dir, "0123456789abcdef");
  ASSERT_TRUE(back);
  EXPECT_EQ(back->vertices, 4);
  EXPECT_EQ(back->faces, 2);
  EXPECT_EQ(back->input_face, shape.input_face);
  EXPECT_EQ(back->skeleton.nodes, shape.skeleton->nodes);  // exact, 1/3 included
  EXPECT_EQ(back->skeleton.edges, shape.skeleton->edges);
  EXPECT_EQ(back->skeleton.vertex_to_node, shape.skeleton->vertex_to_node);
  EXPECT_EQ(back->skeleton.face_to_edge, shape.skeleton->face_to_edge);
  EXPECT_EQ(back->histograms.bins, 2);
  EXPECT_EQ(back->histograms.H, shape.histograms->H);
  EXPECT_EQ(back->histograms.empty, shape.histograms->empty);
  // not stored: derived from the cached skeleton, as edge_histograms derives it
  EXPECT_EQ(back->histograms.tip_distance, edge_tip_distance(back->skeleton));
  EXPECT_EQ(back->histograms.skeleton_cycles, 1);
  std::vector<fs::path> leftovers;
  for (const auto& entry : fs::directory_iterator(dir)) leftovers.push_back(entry.path().filename());
  EXPECT_EQ(leftovers, std::vector<fs::path>{"0123456789abcdef.coskcache"});  // no temporary files

  const fs::path entry = dir / "0123456789abcdef.coskcache";
  const auto size = fs::file_size(entry);
  for (const std::uintmax_t cut : {std::uintmax_t{0}, std::uintmax_t{5}, size / 2, size - 1}) {
    fs::copy_file(entry, dir / "cut.coskcache", fs::copy_options::overwrite_existing);
    fs::resize_file(dir / "cut.coskcache", cut);
    EXPECT_FALSE(read_cached_shape(dir, "cut")) << cut;
  }
  std::ofstream(dir / "junk.coskcache") << "COSKCACH but then nothing sensible at all..........";
  EXPECT_FALSE(read_cached_shape(dir, "junk"));
  {  // a huge row count in an otherwise valid header must not allocate
    std::string bytes;
    std::ifstream in(entry, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
    const std::int64_t huge = std::int64_t{1} << 40;
    std::memcpy(bytes.data() + 8 + 4 + 12, &huge, sizeof huge);  // input_face rows
    std::ofstream(dir / "huge.coskcache", std::ios::binary) << bytes;
    EXPECT_FALSE(read_cached_shape(dir, "huge"));
  }
  ShapeOutcome bad = small_outcome();
  EdgeHistograms h = *bad.histograms;
  h.empty = {false};  // inconsistent with 3 edges
  bad.histograms = share(std::move(h));
  write_cached_shape(dir, "bad", bad);
  EXPECT_FALSE(read_cached_shape(dir, "bad"));
  EXPECT_THROW(write_cached_shape(dir, "none", ShapeOutcome{}), InvalidInput);
}

TEST(ShapeCache, ARerunFromTheCacheEqualsARunWithoutItInBothEngines) {
  const fs::path dir = scratch("run");
  const std::vector<fs::path> files = family_files(dir / "shapes");
  PipelineParams plain;
  plain.parts = 4;
  const FamilyResult reference = run_family_sequential(files, plain);
  ASSERT_EQ(reference.shapes.size(), 3u);

  PipelineParams cached = plain;
  cached.cache_dir = dir / "cache";
  const FamilyResult first = run_family_sequential(files, cached);
  EXPECT_EQ(first.cache_hits, 0);
  EXPECT_EQ(first.cache_write_failures, 0);
  expect_same_shapes(reference, first);

  const FamilyResult again = run_family_sequential(files, cached);
  EXPECT_EQ(again.cache_hits, 3);
  EXPECT_EQ(again.stage_seconds.count("skeleton"), 0u);  // skipped straight to clustering
  EXPECT_EQ(again.stage_seconds.count("reload"), 1u);    // the mesh comes back for the graph cut
  expect_same_shapes(reference, again);

  const FamilyResult graph = run_family_pipeline(files, cached, {.threads = 2});
  EXPECT_EQ(graph.cache_hits, 3);
  expect_same_shapes(reference, graph);

  // another C reuses every entry; another bin count uses none
  PipelineParams other_parts = cached;
  other_parts.parts = 3;
  EXPECT_EQ(run_family_sequential(files, other_parts).cache_hits, 3);
  PipelineParams other_bins = cached;
  other_bins.histograms.bins = 25;
  EXPECT_EQ(run_family_pipeline(files, other_bins, {.threads = 2}).cache_hits, 0);
}
