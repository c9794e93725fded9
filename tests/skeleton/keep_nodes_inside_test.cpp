#include <cosk/core/errors.h>
#include <cosk/mesh/points_inside_closed_mesh.h>
#include <cosk/skeleton/keep_nodes_inside.h>
#include <cosk/synth/shapes.h>

#include <gtest/gtest.h>

#include <limits>

using namespace cosk;

namespace {

/// A three-node path along a capsule's axis (x from -1 to 1) whose middle node is lifted by `lift`;
/// every vertex maps to its nearest node along x.
Skeleton axis_path(const Mesh& capsule, double lift) {
  Skeleton s;
  s.nodes.resize(3, 3);
  s.nodes << -1.0, 0, 0,  //
      0.0, lift, 0,       //
      1.0, 0, 0;
  s.edges.resize(2, 2);
  s.edges << 0, 1, 1, 2;
  s.vertex_to_node.resize(capsule.V.rows());
  for (Eigen::Index v = 0; v < capsule.V.rows(); ++v)
    s.vertex_to_node(v) = capsule.V(v, 0) < -0.5 ? 0 : capsule.V(v, 0) > 0.5 ? 2 : 1;
  return s;
}

}  // namespace

TEST(KeepNodesInside, MovesAnOutsideNodeInsideAndLeavesTheOthers) {
  const Mesh capsule = make_capsule(1.0, 0.3, 0.08);
  const Skeleton before = axis_path(capsule, 0.6);  // 0.3 above the surface
  ASSERT_FALSE(points_inside_closed_mesh(capsule, before.nodes.middleRows(1, 1))[0]);
  const Skeleton after = keep_nodes_inside(capsule, before);
  const std::vector<bool> inside = points_inside_closed_mesh(capsule, after.nodes);
  EXPECT_TRUE(inside[0] && inside[1] && inside[2]);
  EXPECT_EQ(after.nodes.row(0), before.nodes.row(0));
  EXPECT_EQ(after.nodes.row(2), before.nodes.row(2));
  EXPECT_LT(after.nodes(1, 1), 0.3);  // pulled toward the centre of its ring of vertices
  EXPECT_EQ(after.edges, before.edges);
  EXPECT_EQ(after.vertex_to_node, before.vertex_to_node);
}

TEST(KeepNodesInside, WithoutCorrespondenceUsesTheNeighbours) {
  const Mesh capsule = make_capsule(1.0, 0.3, 0.08);
  Skeleton s = axis_path(capsule, 0.6);
  s.vertex_to_node.resize(0);
  const Skeleton after = keep_nodes_inside(capsule, s);
  EXPECT_TRUE(points_inside_closed_mesh(capsule, after.nodes.middleRows(1, 1))[0]);
}

TEST(KeepNodesInside, InsideSkeletonIsUnchanged) {
  const Mesh capsule = make_capsule(1.0, 0.3, 0.08);
  const Skeleton s = axis_path(capsule, 0.05);
  EXPECT_EQ(keep_nodes_inside(capsule, s).nodes, s.nodes);
}

TEST(KeepNodesInside, RejectsBadInput) {
  const Mesh capsule = make_capsule(1.0, 0.3, 0.08);
  Skeleton bad_edge = axis_path(capsule, 0.0);
  bad_edge.edges(1, 1) = 7;
  EXPECT_THROW(keep_nodes_inside(capsule, bad_edge), InvalidInput);
  Skeleton bad_map = axis_path(capsule, 0.0);
  bad_map.vertex_to_node(0) = 3;
  EXPECT_THROW(keep_nodes_inside(capsule, bad_map), InvalidInput);
  Skeleton short_map = axis_path(capsule, 0.0);
  short_map.vertex_to_node.conservativeResize(5);
  EXPECT_THROW(keep_nodes_inside(capsule, short_map), InvalidInput);
  Skeleton nan_node = axis_path(capsule, 0.0);
  nan_node.nodes(1, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(keep_nodes_inside(capsule, nan_node), InvalidInput);
}
