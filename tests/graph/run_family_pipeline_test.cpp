// The flow-graph engine against the sequential reference, with small deterministic user steps
// (the composition API: every step is a callable a user can replace). The real algorithms are
// exercised end to end in tests/pipeline.

#include <cosk/core/errors.h>
#include <cosk/graph/run_family_pipeline.h>
#include <cosk/graph/trace.h>
#include <cosk/mesh/measures.h>
#include <cosk/pipeline/run_family_sequential.h>
#include <cosk/synth/shapes.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <set>
#include <thread>

using namespace cosk;
namespace fs = std::filesystem;

namespace {

// A chain skeleton along x with `nodes` nodes; vertices and faces go to the nearest node / edge.
Skeleton chain_skeleton(const Mesh& mesh, int nodes) {
  const Eigen::AlignedBox3d box = bounding_box(mesh);
  Skeleton s;
  s.nodes.resize(nodes, 3);
  for (int i = 0; i < nodes; ++i) {
    const double t = (i + 0.5) / nodes;
    s.nodes.row(i) << box.min().x() + t * box.sizes().x(), box.center().y(), box.center().z();
  }
  s.edges.resize(nodes - 1, 2);
  for (int i = 0; i + 1 < nodes; ++i) s.edges.row(i) << i, i + 1;
  s.vertex_to_node.resize(mesh.V.rows());
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
    const double t = (mesh.V(v, 0) - box.min().x()) / box.sizes().x();
    s.vertex_to_node(v) = std::clamp(static_cast<int>(t * nodes), 0, nodes - 1);
  }
  return s;
}

// Steps that are cheap, deterministic and make every stage observable.
PipelineSteps toy_steps(std::atomic<int>* in_flight = nullptr, std::atomic<int>* peak = nullptr) {
  PipelineSteps steps;
  steps.read = [](const fs::path& path) {
    const std::string name = path.stem().string();
    if (name.find("bad") != std::string::npos) throw InvalidInput(path.filename().string() + ": bad bytes");
    const int size = static_cast<int>(std::hash<std::string>{}(name) % 5);
    return make_capsule(1.0 + 0.1 * size, 0.3, 0.1);
  };
  steps.validate = [](const Mesh& mesh, const std::string&) { return mesh; };
  steps.skeletonize = [in_flight, peak](const Mesh& mesh) {
    if (in_flight) {
      const int now = ++*in_flight;
      int seen = peak->load();
      while (now > seen && !peak->compare_exchange_weak(seen, now)) {}
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      --*in_flight;
    }
    return chain_skeleton(mesh, 8);
  };
  steps.refine_skeleton = [](const Mesh& mesh, const Skeleton& raw) {
    Skeleton s = raw;
    s.face_to_edge.resize(mesh.F.rows());
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
      s.face_to_edge(f) = std::min(raw.vertex_to_node(mesh.F(f, 0)), static_cast<int>(raw.edges.rows()) - 1);
    return s;
  };
  for (int k = 0; k < descriptor_count; ++k)
    steps.descriptors[static_cast<size_t>(k)] = [k](const Mesh& mesh) {
      const MatX3d c = face_centroids(mesh);
      Eigen::VectorXd v = (c.col(k % 3).array() - c.col(k % 3).minCoeff()) /
                          (c.col(k % 3).maxCoeff() - c.col(k % 3).minCoeff() + 1e-12);
      return Eigen::VectorXd(v);
    };
  steps.histograms = [](const Mesh&, const Skeleton& s, const FaceDescriptors& d) {
    EdgeHistograms h;
    h.bins = 2;
    h.H = Eigen::MatrixXd::Zero(s.edges.rows(), 2 * descriptor_count);
    h.empty.assign(static_cast<size_t>(s.edges.rows()), false);
    for (Eigen::Index f = 0; f < d.values.rows(); ++f)
      for (int k = 0; k < descriptor_count; ++k)
        h.H(s.face_to_edge(f), 2 * k + (d.values(f, k) > 0.5 ? 1 : 0)) += 1.0;
    return h;
  };
  steps.cluster = [](const std::vector<std::string>&, const std::vector<EdgeHistograms>& shapes) {
    FamilyClustering c;
    c.parts = 2;
    for (const auto& h : shapes) {
      Eigen::VectorXi labels(h.H.rows());
      for (Eigen::Index e = 0; e < h.H.rows(); ++e) labels(e) = h.H(e, 1) > h.H(e, 0) ? 1 : 0;
      c.edge_labels.push_back(labels);
    }
    return c;
  };
  steps.prune_semantic = [](const Skeleton&, const Eigen::VectorXi& labels) { return labels; };
  steps.prune_skeleton = [](const Skeleton& s, const Eigen::VectorXi& labels) {
    return CoSkeleton{.skeleton = s, .edge_label = labels};
  };
  steps.cosegment = [](const Mesh& mesh, const CoSkeleton& co, int) {
    Segmentation seg;
    seg.face_label.resize(mesh.F.rows());
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) seg.face_label(f) = co.edge_label(co.skeleton.face_to_edge(f));
    return seg;
  };
  return steps;
}

std::vector<fs::path> family(int count, std::vector<std::string> extra = {}) {
  std::vector<fs::path> paths;
  for (int i = count - 1; i >= 0; --i) paths.emplace_back("shapes/toy_" + std::to_string(i) + ".off");
  for (const auto& name : extra) paths.emplace_back("shapes/" + name);
  return paths;
}

void expect_same_results(const FamilyResult& a, const FamilyResult& b) {
  ASSERT_EQ(a.shapes.size(), b.shapes.size());
  for (size_t i = 0; i < a.shapes.size(); ++i) {
    EXPECT_EQ(a.shapes[i].name, b.shapes[i].name);
    EXPECT_EQ(a.shapes[i].skeleton->nodes, b.shapes[i].skeleton->nodes);
    EXPECT_EQ(a.shapes[i].histograms->H, b.shapes[i].histograms->H);
    EXPECT_EQ(a.shapes[i].coskeleton->edge_label, b.shapes[i].coskeleton->edge_label);
    EXPECT_EQ(a.shapes[i].segmentation->face_label, b.shapes[i].segmentation->face_label);
    EXPECT_EQ(a.shapes[i].input_face, b.shapes[i].input_face);
  }
  ASSERT_EQ(a.failures.size(), b.failures.size());
  for (size_t i = 0; i < a.failures.size(); ++i) {
    EXPECT_EQ(a.failures[i].name, b.failures[i].name);
    EXPECT_EQ(a.failures[i].stage, b.failures[i].stage);
    EXPECT_EQ(a.failures[i].message, b.failures[i].message);
  }
}

}  // namespace

TEST(RunFamilyPipeline, EqualsTheSequentialReferenceAtAnyThreadCount) {
  const auto paths = family(10, {"toy_bad.off"});
  const FamilyResult reference = run_family_sequential(paths, {}, toy_steps());
  EXPECT_EQ(reference.shapes.size(), 10u);
  for (int threads : {1, 2, 4, 8}) {
    SCOPED_TRACE(threads);
    expect_same_results(reference, run_family_pipeline(paths, {}, toy_steps(), {.threads = threads}));
  }
}

TEST(RunFamilyPipeline, OrdersShapesByNameNotByArrival) {
  const FamilyResult result = run_family_pipeline(family(6), {}, toy_steps(), {.threads = 4});
  std::vector<std::string> names;
  for (const auto& s : result.shapes) names.push_back(s.name);
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
}

TEST(RunFamilyPipeline, RecordsAFailingShapeAndFinishesTheOthers) {
  const FamilyResult result = run_family_pipeline(family(4, {"toy_bad.off"}), {}, toy_steps(), {.threads = 2});
  EXPECT_EQ(result.shapes.size(), 4u);
  ASSERT_EQ(result.failures.size(), 1u);
  EXPECT_EQ(result.failures[0].name, "toy_bad");
  EXPECT_EQ(result.failures[0].stage, "read");
  EXPECT_EQ(result.failures[0].error, "InvalidInput");
  EXPECT_NE(result.failures[0].message.find("toy_bad.off"), std::string::npos);
}

TEST(RunFamilyPipeline, FailFastRethrowsTheFirstFailure) {
  PipelineParams params;
  params.error_policy = ErrorPolicy::fail_fast;
  EXPECT_THROW(run_family_pipeline(family(3, {"toy_bad.off"}), params, toy_steps(), {.threads = 2}),
               InvalidInput);
}

TEST(RunFamilyPipeline, DuplicateShapeNamesFailTheLaterInput) {
  auto paths = family(2);
  paths.emplace_back("other/toy_0.off");
  const FamilyResult result = run_family_pipeline(paths, {}, toy_steps());
  ASSERT_EQ(result.failures.size(), 1u);
  EXPECT_EQ(result.failures[0].path, fs::path("shapes/toy_0.off"));
}

TEST(RunFamilyPipeline, LimiterBoundsShapesInFlight) {
  std::atomic<int> in_flight{0}, peak{0};
  const FamilyResult result =
      run_family_pipeline(family(12), {}, toy_steps(&in_flight, &peak), {.threads = 4, .max_in_flight = 2});
  EXPECT_EQ(result.shapes.size(), 12u);
  EXPECT_LE(peak.load(), 2);
  EXPECT_GE(peak.load(), 1);
}

TEST(RunFamilyPipeline, DroppingMeshesAtTheBarrierGivesTheSameResults) {
  const auto paths = family(6);
  const FamilyResult kept = run_family_pipeline(paths, {}, toy_steps(), {.threads = 2});
  std::vector<int> faces_seen;
  std::mutex mutex;
  GraphOptions options{.threads = 2, .max_in_flight = 2, .retain_meshes = false};
  options.on_shape_done = [&](const ShapeOutcome& shape) {
    ASSERT_TRUE(shape.mesh);  // the writer still sees the mesh
    std::lock_guard lock(mutex);
    faces_seen.push_back(static_cast<int>(shape.mesh->F.rows()));
  };
  const FamilyResult dropped = run_family_pipeline(paths, {}, toy_steps(), options);
  expect_same_results(kept, dropped);
  EXPECT_EQ(faces_seen.size(), 6u);
  for (const auto& shape : dropped.shapes) {
    EXPECT_FALSE(shape.mesh);
    EXPECT_FALSE(shape.descriptors);
  }
}

TEST(RunFamilyPipeline, CancellationStopsTheRunAndRecordsEveryShape) {
  auto cancel = std::make_shared<std::atomic<bool>>(false);
  GraphOptions options{.threads = 2, .max_in_flight = 1, .cancel = cancel};
  options.on_progress = [cancel](const Progress& p) {
    if (p.analysed >= 2) cancel->store(true);
  };
  const FamilyResult result = run_family_pipeline(family(10), {}, toy_steps(), options);
  EXPECT_TRUE(result.cancelled);
  EXPECT_EQ(result.shapes.size() + result.failures.size(), 10u);
  EXPECT_LT(result.shapes.size(), 10u);
}

TEST(RunFamilyPipeline, ProgressCountsEveryShapeTwice) {
  std::vector<Progress> seen;
  GraphOptions options{.threads = 2};
  options.on_progress = [&](const Progress& p) { seen.push_back(p); };  // serial nodes only
  run_family_pipeline(family(5, {"toy_bad.off"}), {}, toy_steps(), options);
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.back().analysed, 6);
  EXPECT_EQ(seen.back().finished, 5);
  EXPECT_EQ(seen.back().failed, 1);
  EXPECT_EQ(seen.back().total, 6);
}

TEST(RunFamilyPipeline, TraceHasASpanForEveryStageOfEveryShape) {
  Tracer tracer;
  run_family_pipeline(family(4), {}, toy_steps(), {.threads = 2, .tracer = &tracer});
  std::set<std::pair<std::string, std::string>> seen;
  for (const auto& span : tracer.spans()) seen.emplace(span.stage, span.shape);
  for (int i = 0; i < 4; ++i)
    for (const char* stage : {"read", "validate", "skeleton", "refine_skeleton", "sdf", "cf", "sc", "agd",
                              "gb", "histograms", "prune_semantic", "prune_skeleton", "cosegment"})
      EXPECT_TRUE(seen.count({stage, "toy_" + std::to_string(i)})) << stage << " toy_" << i;
  EXPECT_TRUE(seen.count({"cluster", ""}));
  const std::string json = tracer.to_json();
  EXPECT_NE(json.find("\"traceEvents\""), std::string::npos);
  EXPECT_NE(json.find("\"ph\": \"X\""), std::string::npos);
}

TEST(RunFamilyPipeline, ExtraStagesRunOnEveryFinishedShapeAndCanFailIt) {
  std::atomic<int> calls{0};
  std::vector<ExtraStage> extra = {{"count", [&](const ShapeOutcome&) { ++calls; }},
                                   {"reject_toy_1", [](const ShapeOutcome& s) {
                                      if (s.name == "toy_1") throw SolverError("toy_1: rejected");
                                    }}};
  const FamilyResult result = run_family_pipeline(family(4), {}, toy_steps(), {.threads = 2}, extra);
  EXPECT_EQ(calls.load(), 4);
  EXPECT_EQ(result.shapes.size(), 3u);
  ASSERT_EQ(result.failures.size(), 1u);
  EXPECT_EQ(result.failures[0].stage, "reject_toy_1");
  EXPECT_NE(pipeline_dot(extra).find("reject_toy_1"), std::string::npos);
}

TEST(RunFamilyPipeline, EmptyFamilyFinishesWithNothing) {
  const FamilyResult result = run_family_pipeline({}, {}, toy_steps());
  EXPECT_TRUE(result.shapes.empty());
  EXPECT_TRUE(result.failures.empty());
}

namespace {

// toy_steps where a shape named "*solver*" reads as a long capsule on which the skeletoniser
// (before the barrier) or the segmenter (after it) throws SolverError, as a failing
// factorisation would.
PipelineSteps steps_with_solver_failure(bool after_barrier) {
  PipelineSteps steps = toy_steps();
  const auto read = steps.read;
  steps.read = [read](const fs::path& path) {
    if (path.stem().string().find("solver") != std::string::npos) return make_capsule(7.0, 0.3, 0.1);
    return read(path);
  };
  const auto is_long = [](const Mesh& mesh) { return bounding_box(mesh).sizes().maxCoeff() > 5.0; };
  if (after_barrier) {
    const auto cosegment = steps.cosegment;
    steps.cosegment = [cosegment, is_long](const Mesh& mesh, const CoSkeleton& co, int parts) {
      if (is_long(mesh)) throw SolverError("cosegment: alpha-expansion did not converge");
      return cosegment(mesh, co, parts);
    };
  } else {
    const auto skeletonize = steps.skeletonize;
    steps.skeletonize = [skeletonize, is_long](const Mesh& mesh) {
      if (is_long(mesh)) throw SolverError("mcf: Laplacian factorisation failed");
      return skeletonize(mesh);
    };
  }
  return steps;
}

}  // namespace

TEST(RunFamilyPipeline, ASolverFailureBeforeTheBarrierSkipsOnlyThatShape) {
  const PipelineSteps steps = steps_with_solver_failure(false);
  const FamilyResult good = run_family_pipeline(family(4), {}, steps, {.threads = 2});
  for (int threads : {1, 2}) {
    SCOPED_TRACE(threads);
    const FamilyResult mixed =
        run_family_pipeline(family(4, {"toy_solver.off"}), {}, steps, {.threads = threads});
    ASSERT_EQ(mixed.failures.size(), 1u);
    EXPECT_EQ(mixed.failures[0].name, "toy_solver");
    EXPECT_EQ(mixed.failures[0].error, "SolverError");
    EXPECT_EQ(mixed.failures[0].stage, "skeleton");
    EXPECT_NE(mixed.failures[0].message.find("toy_solver"), std::string::npos) << mixed.failures[0].message;
    FamilyResult without_failures = mixed;
    without_failures.failures.clear();
    expect_same_results(good, without_failures);
  }
  const FamilyResult sequential = run_family_sequential(family(4, {"toy_solver.off"}), {}, steps);
  ASSERT_EQ(sequential.failures.size(), 1u);
  EXPECT_EQ(sequential.failures[0].error, "SolverError");
}

TEST(RunFamilyPipeline, ASolverFailureAfterTheBarrierSkipsOnlyThatShape) {
  const FamilyResult mixed = run_family_pipeline(family(4, {"toy_solver.off"}), {},
                                                 steps_with_solver_failure(true), {.threads = 2});
  EXPECT_EQ(mixed.shapes.size(), 4u);
  ASSERT_EQ(mixed.failures.size(), 1u);
  EXPECT_EQ(mixed.failures[0].name, "toy_solver");
  EXPECT_EQ(mixed.failures[0].error, "SolverError");
  EXPECT_EQ(mixed.failures[0].stage, "cosegment");
  for (const ShapeOutcome& shape : mixed.shapes) EXPECT_TRUE(shape.segmentation != nullptr) << shape.name;
}
