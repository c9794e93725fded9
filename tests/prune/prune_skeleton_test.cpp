#include <cosk/core/errors.h>
#include <cosk/prune/prune_skeleton.h>

#include "prune/skeleton_fixtures.h"

#include <gtest/gtest.h>

#include <set>

using namespace cosk;

namespace {

// Faces: 3 per input edge; vertices: 2 per input node.
Skeleton with_correspondence(Skeleton s) {
  s.face_to_edge.resize(3 * s.edges.rows());
  for (Eigen::Index f = 0; f < s.face_to_edge.size(); ++f) s.face_to_edge(f) = static_cast<int>(f / 3);
  s.vertex_to_node.resize(2 * s.nodes.rows());
  for (Eigen::Index v = 0; v < s.vertex_to_node.size(); ++v) s.vertex_to_node(v) = static_cast<int>(v / 2);
  return s;
}

Eigen::VectorXi arm_labels(int arms, int per_arm) {
  Eigen::VectorXi l(arms * per_arm);
  for (int e = 0; e < l.size(); ++e) l(e) = e / per_arm;
  return l;
}

// Node positions of the nodes of a given degree, as a set.
std::set<std::array<double, 3>> positions_of_degree(const Skeleton& s, bool joint) {
  const auto d = test::degrees(s);
  std::set<std::array<double, 3>> out;
  for (Eigen::Index n = 0; n < s.nodes.rows(); ++n)
    if ((d[static_cast<size_t>(n)] == 2) == joint)
      out.insert({s.nodes(n, 0), s.nodes(n, 1), s.nodes(n, 2)});
  return out;
}

}  // namespace

TEST(PruneSkeleton, KeepsLeafAndBranchNodesAndPositions) {
  const Skeleton s = with_correspondence(test::star(3, 9));
  const CoSkeleton co = prune_skeleton(s, arm_labels(3, 9));
  EXPECT_EQ(positions_of_degree(co.skeleton, false), positions_of_degree(s, false));
  const auto kept_joints = positions_of_degree(co.skeleton, true);
  const auto all_joints = positions_of_degree(s, true);
  for (const auto& p : kept_joints) EXPECT_TRUE(all_joints.count(p) == 1);
  // same topology: a star, every edge node index valid, one edge less per removed node
  EXPECT_EQ(co.skeleton.nodes.rows() - co.skeleton.edges.rows(), 1);
  const auto d = test::degrees(co.skeleton);
  EXPECT_EQ(std::count(d.begin(), d.end(), 1), 3);
  EXPECT_EQ(std::count(d.begin(), d.end(), 3), 1);
}

TEST(PruneSkeleton, RemovesTheRequestedFractionOfPrunableJointNodes) {
  const Skeleton s = with_correspondence(test::star(4, 9));  // 4 x 8 = 32 prunable joints
  const CoSkeleton co = prune_skeleton(s, arm_labels(4, 9));
  EXPECT_EQ(s.nodes.rows() - co.skeleton.nodes.rows(), 24);  // 0.75 x 32
  const CoSkeleton none = prune_skeleton(s, arm_labels(4, 9), {.fraction = 0.0});
  EXPECT_EQ(none.skeleton.nodes.rows(), s.nodes.rows());
  EXPECT_EQ(none.skeleton.edges, s.edges);
  const CoSkeleton all = prune_skeleton(s, arm_labels(4, 9), {.fraction = 1.0});
  EXPECT_EQ(all.skeleton.nodes.rows(), 5);
}

TEST(PruneSkeleton, NeverRemovesANodeBetweenDifferentLabels) {
  const Skeleton s = with_correspondence(test::chain(10));
  Eigen::VectorXi labels(10);
  labels << 0, 0, 0, 0, 0, 1, 1, 1, 1, 1;  // node 5 separates the labels
  const CoSkeleton co = prune_skeleton(s, labels, {.fraction = 1.0});
  EXPECT_EQ(co.skeleton.nodes.rows(), 3);
  EXPECT_DOUBLE_EQ(co.skeleton.nodes(1, 0), 5.0);
  EXPECT_EQ(co.edge_label, (Eigen::VectorXi(2) << 0, 1).finished());
}

TEST(PruneSkeleton, MergesFacesAndRemapsVertices) {
  const Skeleton s = with_correspondence(test::star(3, 9));
  const Eigen::VectorXi labels = arm_labels(3, 9);
  const CoSkeleton co = prune_skeleton(s, labels);
  const Skeleton& p = co.skeleton;
  ASSERT_EQ(p.face_to_edge.size(), s.face_to_edge.size());
  ASSERT_EQ(p.vertex_to_node.size(), s.vertex_to_node.size());
  std::vector<int> faces_per_edge(static_cast<size_t>(p.edges.rows()), 0);
  for (Eigen::Index f = 0; f < p.face_to_edge.size(); ++f) {
    const int e = p.face_to_edge(f);
    ASSERT_GE(e, 0);
    ASSERT_LT(e, p.edges.rows());
    ++faces_per_edge[static_cast<size_t>(e)];
    EXPECT_EQ(co.edge_label(e), labels(s.face_to_edge(f)));  // a face stays in its part
  }
  for (int c : faces_per_edge) EXPECT_GE(c, 3);
  EXPECT_GT(*std::max_element(faces_per_edge.begin(), faces_per_edge.end()), 3);
  // a vertex goes to its own node when it survives, else to a surviving node nearby
  for (Eigen::Index v = 0; v < s.vertex_to_node.size(); ++v) {
    const int n = p.vertex_to_node(v);
    ASSERT_GE(n, 0);
    ASSERT_LT(n, p.nodes.rows());
    EXPECT_LT((p.nodes.row(n) - s.nodes.row(s.vertex_to_node(v))).norm(), 9.0);
  }
  // every surviving node keeps its own vertices
  for (Eigen::Index v = 0; v < s.vertex_to_node.size(); ++v)
    for (Eigen::Index n = 0; n < p.nodes.rows(); ++n)
      if (p.nodes.row(n) == s.nodes.row(s.vertex_to_node(v))) {
        EXPECT_EQ(p.vertex_to_node(v), n);
      }
}

TEST(PruneSkeleton, KeepsAtLeastThreeNodesOnACycleOfJoints) {
  const Skeleton s = with_correspondence(test::ring(12));
  const CoSkeleton co = prune_skeleton(s, Eigen::VectorXi::Zero(12), {.fraction = 1.0});
  EXPECT_EQ(co.skeleton.nodes.rows(), 3);
  EXPECT_EQ(co.skeleton.edges.rows(), 3);
  const auto d = test::degrees(co.skeleton);
  EXPECT_EQ(std::count(d.begin(), d.end(), 2), 3);
}

TEST(PruneSkeleton, PrunesStraightShortRunsFirst) {
  // a chain with a sharp corner at node 5: the corner is the last joint to go
  Skeleton s = test::chain(10);
  for (int i = 6; i <= 10; ++i) s.nodes.row(i) << 5.0, i - 5.0, 0.0;
  const CoSkeleton co = prune_skeleton(s, Eigen::VectorXi::Zero(10), {.fraction = 0.8});
  EXPECT_EQ(co.skeleton.nodes.rows(), 11 - 7);
  bool corner_kept = false;
  for (Eigen::Index n = 0; n < co.skeleton.nodes.rows(); ++n)
    corner_kept |= co.skeleton.nodes(n, 0) == 5.0 && co.skeleton.nodes(n, 1) == 0.0;
  EXPECT_TRUE(corner_kept);
}

TEST(PruneSkeleton, IsDeterministic) {
  const Skeleton s = with_correspondence(test::star(5, 7));
  const CoSkeleton a = prune_skeleton(s, arm_labels(5, 7));
  const CoSkeleton b = prune_skeleton(s, arm_labels(5, 7));
  EXPECT_EQ(a.skeleton.nodes, b.skeleton.nodes);
  EXPECT_EQ(a.skeleton.edges, b.skeleton.edges);
  EXPECT_EQ(a.skeleton.face_to_edge, b.skeleton.face_to_edge);
  EXPECT_EQ(a.skeleton.vertex_to_node, b.skeleton.vertex_to_node);
  EXPECT_EQ(a.edge_label, b.edge_label);
}

TEST(PruneSkeleton, RejectsBadInput) {
  const Skeleton s = with_correspondence(test::chain(5));
  EXPECT_THROW(prune_skeleton(s, Eigen::VectorXi::Zero(3)), InvalidInput);
  Skeleton bad = s;
  bad.face_to_edge(0) = 9;
  EXPECT_THROW(prune_skeleton(bad, Eigen::VectorXi::Zero(5)), InvalidInput);
  bad = s;
  bad.edges.row(1) << 1, 0;  // duplicate of edge 0
  EXPECT_THROW(prune_skeleton(bad, Eigen::VectorXi::Zero(5)), InvalidInput);
  EXPECT_THROW(prune_skeleton(s, Eigen::VectorXi::Zero(5), {.fraction = -0.1}), InvalidInput);
}
