#include <cosk/io/read_mesh.h>
#include "skeleton/expectations.h"
#include "support/test_data.h"

#include <cosk/core/errors.h>
#include <cosk/mesh/points_inside_mesh.h>
#include <cosk/mesh/topology.h>
#include <cosk/skeleton/extract_skeleton_contraction.h>
#include <cosk/skeleton/feature_transform.h>
#include <cosk/skeleton/resample_skeleton.h>
#include <cosk/skeleton/skeleton_topology.h>
#include <cosk/synth/shapes.h>

#include <gtest/gtest.h>

#include <numeric>

using namespace cosk;
using test::expect_total_correspondence;

namespace {

double inside_fraction(const Mesh& mesh, const Skeleton& s) {
  const std::vector<bool> in = points_inside_mesh(mesh, s.nodes);
  return static_cast<double>(std::count(in.begin(), in.end(), true)) / static_cast<double>(in.size());
}

Mesh capsule() { return make_capsule(1.0, 0.3, 0.08); }
Mesh tripod() { return make_tripod(1.0, 0.22, 0.07); }
Mesh torus() { return make_torus(1.0, 0.3, 0.1); }

}  // namespace

TEST(ExtractSkeletonContraction, CapsuleGivesAPathWithTwoLeaves) {
  const Mesh m = capsule();
  const Skeleton s = extract_skeleton_contraction(m, {.name = "capsule"});
  const SkeletonTopology t = skeleton_topology(s);
  EXPECT_TRUE(t.connected());
  EXPECT_EQ(t.cycles, 0);
  EXPECT_EQ(t.leaves, 2);
  EXPECT_EQ(t.branch_nodes, 0);
  expect_total_correspondence(m, s);
  EXPECT_EQ(inside_fraction(m, s), 1.0);
  // The path spans most of the capsule's axis (-1.3 .. 1.3 with the caps).
  EXPECT_GT(s.nodes.col(0).maxCoeff() - s.nodes.col(0).minCoeff(), 1.6);
}

TEST(ExtractSkeletonContraction, TripodGivesOneBranchNodeAndThreeLeaves) {
  const Mesh m = tripod();
  const Skeleton s = extract_skeleton_contraction(m);
  const SkeletonTopology t = skeleton_topology(s);
  EXPECT_TRUE(t.connected());
  EXPECT_EQ(t.cycles, 0);
  EXPECT_EQ(t.leaves, 3);
  EXPECT_EQ(t.branch_nodes, 1);
  expect_total_correspondence(m, s);
}

TEST(ExtractSkeletonContraction, TorusGivesOneCycle) {
  const Mesh m = torus();
  ASSERT_EQ(euler_characteristic(m), 0);
  const Skeleton s = extract_skeleton_contraction(m);
  const SkeletonTopology t = skeleton_topology(s);
  EXPECT_TRUE(t.connected());
  EXPECT_EQ(t.cycles, 1);
  EXPECT_EQ(t.leaves, 0);
  expect_total_correspondence(m, s);
  // Nodes lie near the core circle of radius 1.
  for (Eigen::Index n = 0; n < s.nodes.rows(); ++n)
    EXPECT_NEAR(s.nodes.row(n).head<2>().norm(), 1.0, 0.3) << "node " << n;
}

TEST(ExtractSkeletonContraction, ResampledAndTransformedCoversEveryFace) {
  const Mesh m = tripod();
  const Skeleton s =
      feature_transform(m, resample_skeleton(extract_skeleton_contraction(m), {.target_edges = 100}));
  EXPECT_NEAR(static_cast<double>(s.edges.rows()), 100.0, 3.0);
  const SkeletonTopology t = skeleton_topology(s);
  EXPECT_EQ(t.leaves, 3);
  EXPECT_EQ(t.branch_nodes, 1);
  ASSERT_EQ(s.face_to_edge.size(), m.F.rows());
  std::vector<int> faces_per_edge(static_cast<size_t>(s.edges.rows()), 0);
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    ASSERT_GE(s.face_to_edge(f), 0);
    ASSERT_LT(s.face_to_edge(f), s.edges.rows());
    ++faces_per_edge[static_cast<size_t>(s.face_to_edge(f))];
  }
  expect_total_correspondence(m, s, /*every_node_used=*/false);  // upsampled nodes may be empty
  EXPECT_GE(inside_fraction(m, s), 0.97);
}

TEST(ExtractSkeletonContraction, RigidMotionAndScaleKeepTheTopology) {
  const Mesh m = tripod();
  const SkeletonTopology before = skeleton_topology(extract_skeleton_contraction(m));
  Mesh moved = m;
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  const double scale = 37.0;
  const Vec3 shift(5, -3, 100);
  for (Eigen::Index v = 0; v < m.V.rows(); ++v)
    moved.V.row(v) = (scale * (R * m.V.row(v).transpose()) + shift).transpose();
  const Skeleton s = extract_skeleton_contraction(moved);
  const SkeletonTopology after = skeleton_topology(s);
  EXPECT_EQ(after.leaves, before.leaves);
  EXPECT_EQ(after.branch_nodes, before.branch_nodes);
  EXPECT_EQ(after.cycles, before.cycles);
  EXPECT_TRUE(after.connected());
  EXPECT_EQ(inside_fraction(moved, s), 1.0);
}

TEST(ExtractSkeletonContraction, IsDeterministic) {
  const Mesh m = capsule();
  const Skeleton a = extract_skeleton_contraction(m), b = extract_skeleton_contraction(m);
  EXPECT_EQ(a.nodes, b.nodes);
  EXPECT_EQ(a.edges, b.edges);
  EXPECT_EQ(a.vertex_to_node, b.vertex_to_node);
}

TEST(ExtractSkeletonContraction, RejectsBadInput) {
  EXPECT_THROW(extract_skeleton_contraction(Mesh{}), InvalidInput);
  Mesh nan = make_icosphere(2);
  nan.V(3, 1) = std::nan("");
  EXPECT_THROW(extract_skeleton_contraction(nan), InvalidInput);
  Mesh bad = make_icosphere(2);
  bad.F(2, 2) = -1;
  EXPECT_THROW(extract_skeleton_contraction(bad), InvalidInput);
  Mesh flat = make_icosphere(2);
  flat.V.setZero();
  EXPECT_THROW(extract_skeleton_contraction(flat), InvalidInput);
  EXPECT_THROW(extract_skeleton_contraction(make_icosphere(2), {.laplacian_weight = 0, .name = "sphere"}),
               InvalidInput);
  EXPECT_THROW(extract_skeleton_contraction(make_icosphere(2), {.max_iterations = -1, .name = "sphere"}),
               InvalidInput);
  Mesh two = make_icosphere(2);
  const Mesh other = make_icosphere(2, 1.0, Vec3(4, 0, 0));
  const Eigen::Index nv = two.V.rows(), nf = two.F.rows();
  two.V.conservativeResize(2 * nv, 3);
  two.V.bottomRows(nv) = other.V;
  two.F.conservativeResize(2 * nf, 3);
  two.F.bottomRows(nf) = other.F.array() + static_cast<int>(nv);
  try {
    extract_skeleton_contraction(two, {.name = "two.off"});
    ADD_FAILURE() << "two components accepted";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("two.off"), std::string::npos) << e.what();
  }
}

// Real Princeton meshes: one per category. Connected, cycles == genus, ~100 edges after
// resampling, nodes inside the mesh.
TEST(ExtractSkeletonContraction, PrincetonMeshesGiveConnectedSkeletonsInside) {
  const std::vector<std::pair<std::string, int>> shapes = {
      {"FourLeg", 382}, {"Human", 12}, {"Octopus", 124}, {"Ant", 100}, {"Hand", 184}, {"Teddy", 162}};
  double sum = 0;
  int count = 0;
  for (const auto& [category, id] : shapes) {
    const auto paths = test::psb_meshes(category, {id});
    COSK_SKIP_WITHOUT(paths, "Princeton " + category);
    const Mesh m = cosk::read_mesh(paths->front());
    const std::string name = category + "/" + std::to_string(id);
    const int genus = (2 - euler_characteristic(m)) / 2;
    const Skeleton s = feature_transform(
        m, resample_skeleton(extract_skeleton_contraction(m, {.name = name})));
    const SkeletonTopology t = skeleton_topology(s);
    EXPECT_TRUE(t.connected()) << name;
    EXPECT_EQ(t.cycles, genus) << name;
    EXPECT_NEAR(static_cast<double>(s.edges.rows()), 100.0, 10.0) << name;
    expect_total_correspondence(m, s, /*every_node_used=*/false);
    const double inside = inside_fraction(m, s);
    EXPECT_GE(inside, 0.85) << name;
    sum += inside;
    ++count;
  }
  EXPECT_GE(sum / count, 0.93);
}

// Each handle of the Princeton meshes that have them stays one skeleton cycle (CGAL's MCF
// loses the ones of Human 5 and Teddy 163).
TEST(ExtractSkeletonContraction, PrincetonMeshesWithHandlesKeepEveryHandle) {
  test::expect_princeton_handles_kept(
      [](const Mesh& mesh, const std::string& name) { return extract_skeleton_contraction(mesh, {.name = name}); });
}
