// Properties of the mean-curvature-flow skeleton on shapes with known skeletons.

#include <cosk/core/errors.h>
#include <cosk/mesh/measures.h>
#include <cosk/skeleton/extract_skeleton_mcf.h>
#include <cosk/skeleton/skeletonizer.h>
#include <cosk/io/read_mesh.h>
#include <cosk/mesh/topology.h>
#include <cosk/mesh/validate_mesh.h>
#include <cosk/skeleton/feature_transform.h>
#include <cosk/skeleton/resample_skeleton.h>
#include <cosk/skeleton/skeleton_topology.h>
#include <cosk/synth/shapes.h>

#include "skeleton/expectations.h"
#include "support/loop_subdivision.h"
#include "support/test_data.h"

#include <gtest/gtest.h>
#include <oneapi/tbb/global_control.h>

#include <numeric>
#include <vector>

namespace cosk {
namespace {

struct GraphStats {
  int nodes = 0, edges = 0, components = 0, leaves = 0, branches = 0;
  int cycles() const { return edges - nodes + components; }
};

GraphStats stats(const Skeleton& s) {
  GraphStats g;
  g.nodes = static_cast<int>(s.nodes.rows());
  g.edges = static_cast<int>(s.edges.rows());
  std::vector<int> parent(static_cast<size_t>(g.nodes)), degree(static_cast<size_t>(g.nodes), 0);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[static_cast<size_t>(x)] != x) x = parent[static_cast<size_t>(x)];
    return x;
  };
  for (Eigen::Index e = 0; e < s.edges.rows(); ++e) {
    ++degree[static_cast<size_t>(s.edges(e, 0))];
    ++degree[static_cast<size_t>(s.edges(e, 1))];
    parent[static_cast<size_t>(find(s.edges(e, 0)))] = find(s.edges(e, 1));
  }
  for (int i = 0; i < g.nodes; ++i) {
    if (find(i) == i) ++g.components;
    if (degree[static_cast<size_t>(i)] == 1) ++g.leaves;
    if (degree[static_cast<size_t>(i)] >= 3) ++g.branches;
  }
  return g;
}

void expect_valid(const Mesh& mesh, const Skeleton& s) {
  ASSERT_EQ(s.vertex_to_node.size(), mesh.V.rows());
  EXPECT_GE(s.vertex_to_node.minCoeff(), 0);
  EXPECT_LT(s.vertex_to_node.maxCoeff(), s.nodes.rows());
  EXPECT_TRUE(s.nodes.allFinite());
  for (Eigen::Index e = 0; e < s.edges.rows(); ++e) EXPECT_NE(s.edges(e, 0), s.edges(e, 1));
  EXPECT_EQ(stats(s).components, 1);
}

TEST(ExtractSkeletonMcf, CapsuleGivesPathWithTwoLeaves) {
  const Mesh mesh = make_capsule(1.0, 0.3, 0.06);
  const Skeleton s = extract_skeleton_mcf(mesh);
  expect_valid(mesh, s);
  const GraphStats g = stats(s);
  EXPECT_EQ(g.leaves, 2);
  EXPECT_EQ(g.branches, 0);
  EXPECT_EQ(g.cycles(), 0);
  // the path runs along the capsule's axis
  EXPECT_LT(s.nodes.col(1).cwiseAbs().maxCoeff(), 0.1);
  EXPECT_LT(s.nodes.col(2).cwiseAbs().maxCoeff(), 0.1);
  EXPECT_GT(s.nodes.col(0).maxCoeff() - s.nodes.col(0).minCoeff(), 1.5);
}

TEST(ExtractSkeletonMcf, TripodGivesOneBranchNode) {
  const Mesh mesh = make_tripod(1.0, 0.22, 0.06);
  const Skeleton s = extract_skeleton_mcf(mesh);
  expect_valid(mesh, s);
  const GraphStats g = stats(s);
  EXPECT_EQ(g.leaves, 3);
  EXPECT_EQ(g.branches, 1);
  EXPECT_EQ(g.cycles(), 0);
}

TEST(ExtractSkeletonMcf, TorusGivesOneCycle) {
  const Mesh mesh = make_torus(1.0, 0.3, 0.07);
  const Skeleton s = extract_skeleton_mcf(mesh);
  expect_valid(mesh, s);
  const GraphStats g = stats(s);
  EXPECT_EQ(g.cycles(), 1);
  EXPECT_EQ(g.leaves, 0);
  // nodes lie near the core circle of radius 1
  for (Eigen::Index i = 0; i < s.nodes.rows(); ++i) {
    EXPECT_NEAR(s.nodes.row(i).head<2>().norm(), 1.0, 0.15);
    EXPECT_NEAR(s.nodes(i, 2), 0.0, 0.1);
  }
}

TEST(ExtractSkeletonMcf, CorrespondenceIsTotalAndLocal) {
  const Mesh mesh = make_tripod(1.0, 0.22, 0.06);
  const Skeleton s = extract_skeleton_mcf(mesh);
  expect_valid(mesh, s);
  // every vertex maps to a node not farther than a few radii away
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
    EXPECT_LT((mesh.V.row(v) - s.nodes.row(s.vertex_to_node(v))).norm(), 0.6);
}

TEST(ExtractSkeletonMcf, RigidMotionAndScaleKeepTopology) {
  const Mesh mesh = make_tripod(1.0, 0.22, 0.06);
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const double scale = 37.0;
  Mesh moved = mesh;
  moved.V = ((mesh.V * R.transpose()) * scale).rowwise() + Eigen::RowVector3d(5, -3, 100);
  const GraphStats a = stats(extract_skeleton_mcf(mesh));
  const Skeleton sm = extract_skeleton_mcf(moved);
  expect_valid(moved, sm);
  const GraphStats b = stats(sm);
  EXPECT_EQ(a.leaves, b.leaves);
  EXPECT_EQ(a.branches, b.branches);
  EXPECT_EQ(a.cycles(), b.cycles());
}

TEST(ExtractSkeletonMcf, DeterministicAcrossRunsAndThreadCounts) {
  const Mesh mesh = make_tripod(1.0, 0.22, 0.06);
  Skeleton one, two, again;
  {
    oneapi::tbb::global_control c(oneapi::tbb::global_control::max_allowed_parallelism, 1);
    one = extract_skeleton_mcf(mesh);
  }
  {
    oneapi::tbb::global_control c(oneapi::tbb::global_control::max_allowed_parallelism, 2);
    two = extract_skeleton_mcf(mesh);
    again = extract_skeleton_mcf(mesh);
  }
  EXPECT_EQ(one.nodes, two.nodes);
  EXPECT_EQ(one.edges, two.edges);
  EXPECT_EQ(one.vertex_to_node, two.vertex_to_node);
  EXPECT_EQ(two.nodes, again.nodes);
  EXPECT_EQ(two.vertex_to_node, again.vertex_to_node);
}

TEST(ExtractSkeletonMcf, RejectsBadInput) {
  EXPECT_THROW(extract_skeleton_mcf(Mesh{}), InvalidInput);
  Mesh bad = make_icosphere(1);
  bad.F(0, 0) = static_cast<int>(bad.V.rows());
  EXPECT_THROW(extract_skeleton_mcf(bad, {.name = "bad"}), InvalidInput);
  Mesh open = make_icosphere(1);
  open.F.conservativeResize(open.F.rows() - 1, 3);
  EXPECT_THROW(extract_skeleton_mcf(open), InvalidInput);
  Mesh nan = make_icosphere(1);
  nan.V(0, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(extract_skeleton_mcf(nan), InvalidInput);
  EXPECT_THROW(extract_skeleton_mcf(make_icosphere(1), {.omega_h = 0, .name = "ico"}), InvalidInput);
  try {
    extract_skeleton_mcf(open, {.name = "401.off"});
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("401.off"), std::string::npos);
  }
}

TEST(ExtractSkeletonMcf, EveryFaceMappedAfterFeatureTransform) {
  const Mesh mesh = make_tripod(1.0, 0.22, 0.07);
  const Skeleton s = feature_transform(mesh, resample_skeleton(extract_skeleton_mcf(mesh)));
  ASSERT_EQ(s.face_to_edge.size(), mesh.F.rows());
  EXPECT_GE(s.face_to_edge.minCoeff(), 0);
  EXPECT_LT(s.face_to_edge.maxCoeff(), s.edges.rows());
  EXPECT_EQ(stats(s).leaves, 3);
}

TEST(ExtractSkeletonMcf, PrincetonMeshesGiveConnectedSkeletonWithGenusCycles) {
  const auto paths = test::psb_meshes("FourLeg", {384});
  COSK_SKIP_WITHOUT(paths, "Princeton FourLeg");
  const auto more = test::psb_meshes("Octopus", {121});
  COSK_SKIP_WITHOUT(more, "Princeton Octopus");
  for (const auto& path : {paths->front(), more->front()}) {
    const Mesh mesh = validate_mesh(read_mesh(path), path.filename().string());
    const Skeleton s = extract_skeleton_mcf(mesh, {.name = path.filename().string()});
    expect_valid(mesh, s);
    const GraphStats g = stats(s);
    EXPECT_EQ(g.cycles(), (2 - euler_characteristic(mesh)) / 2) << path;
    EXPECT_GE(g.leaves, 5) << path;  // four legs and a head at least; eight arms
    // nodes stay within the mesh's bounding box
    const Eigen::AlignedBox3d box = bounding_box(mesh);
    for (Eigen::Index i = 0; i < s.nodes.rows(); ++i)
      EXPECT_TRUE(box.contains(Vec3(s.nodes.row(i).transpose()))) << path;
  }
}

// The skeleton does not depend on the mesh's resolution: a mesh 16 times finer than the
// Princeton original (so finer than the flow's working resolution, min_edge_length) has the
// same leaves and branch nodes. Before McfParams::degeneracy_delay, vertices fixed after the
// first remeshing made spurious branches (7 leaves instead of 4 here; 129 at 574k faces).
TEST(ExtractSkeletonMcf, SixteenTimesFinerMeshGivesTheSameTopology) {
  const auto paths = test::psb_meshes("Plier", {201});
  COSK_SKIP_WITHOUT(paths, "Princeton Plier");
  const Mesh coarse = validate_mesh(read_mesh(paths->front()), "201.off");
  const Mesh fine = test::loop_subdivided(test::loop_subdivided(coarse));
  ASSERT_EQ(fine.F.rows(), 16 * coarse.F.rows());
  const GraphStats a = stats(extract_skeleton_mcf(coarse)), b = stats(extract_skeleton_mcf(fine));
  EXPECT_EQ(a.leaves, 4);  // two jaws, two handles
  EXPECT_EQ(b.leaves, a.leaves);
  EXPECT_EQ(b.branches, a.branches);
  EXPECT_EQ(b.cycles(), 0);
}

TEST(Skeletonizer, McfMatchesDirectCall) {
  const Mesh mesh = make_capsule(1.0, 0.3, 0.08);
  const Skeletonizer sk = make_skeletonizer(SkeletonMethod::mcf);
  const Skeleton a = sk(mesh), b = extract_skeleton_mcf(mesh);
  EXPECT_EQ(a.nodes, b.nodes);
  EXPECT_EQ(a.edges, b.edges);
  EXPECT_EQ(parse_skeleton_method("mcf"), SkeletonMethod::mcf);
  EXPECT_EQ(parse_skeleton_method("contraction"), SkeletonMethod::contraction);
  EXPECT_THROW(parse_skeleton_method("voodoo"), InvalidInput);
}

TEST(Skeletonizer, ContractionGivesPathOnCapsule) {
  const Mesh mesh = make_capsule(1.0, 0.3, 0.08);
  const Skeleton s = make_skeletonizer(SkeletonMethod::contraction, "capsule")(mesh);
  expect_valid(mesh, s);
  EXPECT_EQ(stats(s).leaves, 2);
  EXPECT_EQ(stats(s).cycles(), 0);
}

// Each handle of the Princeton meshes that have them stays one skeleton cycle (CGAL's MCF
// loses the ones of Human 5 and Teddy 163).
TEST(ExtractSkeletonMcf, PrincetonMeshesWithHandlesKeepEveryHandle) {
  test::expect_princeton_handles_kept(
      [](const Mesh& mesh, const std::string& name) { return extract_skeleton_mcf(mesh, {.name = name}); });
}

}  // namespace
}  // namespace cosk
