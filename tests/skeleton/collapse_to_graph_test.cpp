#include "skeleton/fixtures.h"

#include <cosk/core/errors.h>
#include <cosk/mesh/topology.h>
#include <cosk/skeleton/collapse_to_graph.h>
#include <cosk/skeleton/skeleton_topology.h>
#include <cosk/synth/shapes.h>

#include <gtest/gtest.h>

using namespace cosk;

namespace {

void expect_total_correspondence(const Mesh& mesh, const Skeleton& s) {
  ASSERT_EQ(s.vertex_to_node.size(), mesh.V.rows());
  std::vector<int> used(static_cast<size_t>(s.nodes.rows()), 0);
  for (Eigen::Index v = 0; v < s.vertex_to_node.size(); ++v) {
    ASSERT_GE(s.vertex_to_node(v), 0);
    ASSERT_LT(s.vertex_to_node(v), s.nodes.rows());
    ++used[static_cast<size_t>(s.vertex_to_node(v))];
  }
  for (int u : used) EXPECT_GT(u, 0);
}

}  // namespace

TEST(CollapseToGraph, ContractedCapsuleBecomesAPath) {
  const Mesh capsule = make_capsule(1.0, 0.3, 0.08);
  const Mesh contracted = test::contracted_capsule(capsule, 1.0);
  const Skeleton s = collapse_to_graph(contracted);
  const SkeletonTopology t = skeleton_topology(s);
  EXPECT_TRUE(t.connected());
  EXPECT_EQ(t.cycles, 0);
  EXPECT_EQ(t.leaves, 2);
  EXPECT_EQ(t.branch_nodes, 0);
  EXPECT_EQ(s.face_to_edge.size(), 0);
  expect_total_correspondence(capsule, s);
}

TEST(CollapseToGraph, ContractedTripodHasThreeLeaves) {
  const Mesh tripod = make_tripod(1.0, 0.22, 0.06);
  const Skeleton s = collapse_to_graph(test::contracted_tripod(tripod, 1.0));
  const SkeletonTopology t = skeleton_topology(s);
  EXPECT_TRUE(t.connected());
  EXPECT_EQ(t.cycles, 0);
  EXPECT_EQ(t.leaves, 3);
  EXPECT_GE(t.branch_nodes, 1);
  expect_total_correspondence(tripod, s);
}

TEST(CollapseToGraph, ContractedTorusKeepsOneCycle) {
  const Mesh torus = make_torus(1.0, 0.3, 0.08);
  ASSERT_EQ(euler_characteristic(torus), 0);
  const Skeleton s = collapse_to_graph(test::contracted_torus(torus, 1.0));
  const SkeletonTopology t = skeleton_topology(s);
  EXPECT_TRUE(t.connected());
  EXPECT_EQ(t.cycles, 1);
  EXPECT_EQ(t.leaves, 0);
  expect_total_correspondence(torus, s);
}

// The surgery must not depend on the contraction having thinned the handle: on the raw surface
// of a torus, thin or fat, the short loops around the tube and the pinches are contracted but
// one loop around the hole survives (the collapse budget allows one non-bounding loop per handle).
TEST(CollapseToGraph, UncontractedTorusKeepsOneCycle) {
  for (const double minor : {0.3, 0.6, 0.8}) {
    const Mesh torus = make_torus(1.0, minor, 0.08);
    ASSERT_EQ(euler_characteristic(torus), 0);
    const Skeleton s = collapse_to_graph(torus);
    const SkeletonTopology t = skeleton_topology(s);
    EXPECT_TRUE(t.connected()) << minor;
    EXPECT_EQ(t.cycles, 1) << "minor radius " << minor;
    expect_total_correspondence(torus, s);
  }
}

TEST(CollapseToGraph, UncontractedSphereStillGivesAConnectedTree) {
  const Mesh sphere = make_icosphere(3);
  const Skeleton s = collapse_to_graph(sphere);
  const SkeletonTopology t = skeleton_topology(s);
  EXPECT_TRUE(t.connected());
  EXPECT_EQ(t.cycles, 0);
  expect_total_correspondence(sphere, s);
}

TEST(CollapseToGraph, NodesAreContractedPositionsOfSurvivors) {
  const Mesh capsule = make_capsule(1.0, 0.3, 0.08);
  const Mesh contracted = test::contracted_capsule(capsule, 1.0);
  const Skeleton s = collapse_to_graph(contracted);
  // Every node coincides with one of the contracted vertices mapped to it.
  for (Eigen::Index n = 0; n < s.nodes.rows(); ++n) {
    bool found = false;
    for (Eigen::Index v = 0; v < contracted.V.rows() && !found; ++v)
      found = s.vertex_to_node(v) == n && (contracted.V.row(v) - s.nodes.row(n)).norm() == 0.0;
    EXPECT_TRUE(found) << "node " << n;
  }
}

TEST(CollapseToGraph, IsDeterministic) {
  const Mesh tripod = test::contracted_tripod(make_tripod(1.0, 0.22, 0.06), 1.0);
  const Skeleton a = collapse_to_graph(tripod);
  const Skeleton b = collapse_to_graph(tripod);
  EXPECT_EQ(a.nodes, b.nodes);
  EXPECT_EQ(a.edges, b.edges);
  EXPECT_EQ(a.vertex_to_node, b.vertex_to_node);
}

TEST(CollapseToGraph, RejectsBadInput) {
  EXPECT_THROW(collapse_to_graph(Mesh{}), InvalidInput);
  Mesh two = make_icosphere(1);
  const Mesh other = make_icosphere(1, 1.0, Vec3(4, 0, 0));
  const Eigen::Index nv = two.V.rows(), nf = two.F.rows();
  two.V.conservativeResize(2 * nv, 3);
  two.V.bottomRows(nv) = other.V;
  two.F.conservativeResize(2 * nf, 3);
  two.F.bottomRows(nf) = other.F.array() + static_cast<int>(nv);
  EXPECT_THROW(collapse_to_graph(two, {.name = "two.off"}), InvalidInput);
  Mesh bad = make_icosphere(1);
  bad.F(0, 0) = 1000;
  EXPECT_THROW(collapse_to_graph(bad), InvalidInput);
  Mesh nan = make_icosphere(1);
  nan.V(0, 0) = std::nan("");
  EXPECT_THROW(collapse_to_graph(nan), InvalidInput);
  try {
    collapse_to_graph(two, {.name = "two.off"});
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("two.off"), std::string::npos);
  }
}
