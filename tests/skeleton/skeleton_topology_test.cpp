// edge_tip_distance: how far along the skeleton every edge lies from the nearest tip.

#include <cosk/core/errors.h>
#include <cosk/skeleton/skeleton_topology.h>

#include <gtest/gtest.h>

using namespace cosk;

namespace {

// A "T": a stem of two unit edges from the leaf (0,0,0) up to the junction (0,2,0), and two arms
// to the leaves (-1,2,0) (length 1) and (3,2,0) (length 3): path lengths, not edge counts.
Skeleton t_skeleton() {
  Skeleton s;
  s.nodes.resize(5, 3);
  s.nodes << 0, 0, 0,  0, 1, 0,  0, 2, 0,  -1, 2, 0,  3, 2, 0;
  s.edges.resize(4, 2);
  s.edges << 0, 1,  1, 2,  2, 3,  2, 4;
  return s;
}

}  // namespace

// The midpoint of every edge, by the shortest skeleton path to a leaf, over the largest of them.
TEST(EdgeTipDistance, MidpointDistanceToTheNearestLeafOverTheLargest) {
  const Eigen::VectorXd t = edge_tip_distance(t_skeleton());
  ASSERT_EQ(t.size(), 4);
  // midpoints: the lower stem edge 0.5 from the bottom leaf; the upper one 1.5 (through the
  // bottom leaf, or the junction 1 from the short arm's tip); the short arm 0.5 from its tip; the
  // long arm 1.5 from its own tip (through the junction it would be 1 + 1.5)
  EXPECT_DOUBLE_EQ(t(0), 0.5 / 1.5);
  EXPECT_DOUBLE_EQ(t(1), 1.0);
  EXPECT_DOUBLE_EQ(t(2), 0.5 / 1.5);
  EXPECT_DOUBLE_EQ(t(3), 1.0);
}

TEST(EdgeTipDistance, InvariantToScaleAndTranslation) {
  Skeleton s = t_skeleton();
  const Eigen::VectorXd before = edge_tip_distance(s);
  s.nodes = (s.nodes * 7.5).rowwise() + Eigen::RowVector3d(3, -2, 1);
  EXPECT_TRUE(edge_tip_distance(s).isApprox(before, 1e-12));
}

// A closed loop has no tip: every edge is as far from one as the skeleton goes.
TEST(EdgeTipDistance, ALoopWithoutLeavesIsFarFromEveryTip) {
  Skeleton loop;
  loop.nodes.resize(3, 3);
  loop.nodes << 0, 0, 0,  1, 0, 0,  0, 1, 0;
  loop.edges.resize(3, 2);
  loop.edges << 0, 1,  1, 2,  2, 0;
  EXPECT_EQ(edge_tip_distance(loop), Eigen::VectorXd::Ones(3));
  // a loop beside a leafy component keeps 1; the other component is measured as usual
  Skeleton both = t_skeleton();
  both.nodes.conservativeResize(8, 3);
  both.nodes.bottomRows(3) = loop.nodes.rowwise() + Eigen::RowVector3d(5, 0, 0);
  both.edges.conservativeResize(7, 2);
  both.edges.bottomRows(3) = loop.edges.array() + 5;
  const Eigen::VectorXd t = edge_tip_distance(both);
  EXPECT_EQ(t.tail(3), Eigen::VectorXd::Ones(3));
  EXPECT_TRUE(t.head(4).isApprox(edge_tip_distance(t_skeleton())));
}

TEST(EdgeTipDistance, RejectsBadEdges) {
  Skeleton s = t_skeleton();
  s.edges(1, 1) = 9;
  EXPECT_THROW(edge_tip_distance(s), InvalidInput);
  s.edges(1, 1) = 1;
  EXPECT_THROW(edge_tip_distance(s), InvalidInput);
}
