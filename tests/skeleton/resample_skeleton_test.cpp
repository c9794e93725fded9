#include <cosk/core/errors.h>
#include <cosk/skeleton/resample_skeleton.h>
#include <cosk/skeleton/skeleton_topology.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

using namespace cosk;

namespace {

/// Builds a skeleton from polylines of points; consecutive points joined, shared points merged by
/// exact position. vertex_to_node: one "vertex" per node.
Skeleton from_polylines(const std::vector<std::vector<Vec3>>& lines) {
  std::vector<Vec3> nodes;
  std::vector<std::array<int, 2>> edges;
  const auto id = [&](const Vec3& p) {
    for (size_t i = 0; i < nodes.size(); ++i)
      if (nodes[i] == p) return static_cast<int>(i);
    nodes.push_back(p);
    return static_cast<int>(nodes.size() - 1);
  };
  for (const auto& line : lines)
    for (size_t k = 1; k < line.size(); ++k) edges.push_back({id(line[k - 1]), id(line[k])});
  Skeleton s;
  s.nodes.resize(static_cast<Eigen::Index>(nodes.size()), 3);
  for (size_t i = 0; i < nodes.size(); ++i) s.nodes.row(static_cast<Eigen::Index>(i)) = nodes[i];
  s.edges.resize(static_cast<Eigen::Index>(edges.size()), 2);
  for (size_t e = 0; e < edges.size(); ++e)
    s.edges.row(static_cast<Eigen::Index>(e)) << edges[e][0], edges[e][1];
  s.vertex_to_node = Eigen::VectorXi::LinSpaced(static_cast<Eigen::Index>(nodes.size()), 0,
                                                static_cast<int>(nodes.size()) - 1);
  return s;
}

std::vector<Vec3> segment(const Vec3& a, const Vec3& b, int pieces) {
  std::vector<Vec3> out;
  for (int k = 0; k <= pieces; ++k) out.push_back(a + (b - a) * (double(k) / pieces));
  return out;
}

std::vector<Vec3> arc(const Vec3& centre, double r, double from, double to, int pieces) {
  std::vector<Vec3> out;
  for (int k = 0; k <= pieces; ++k) {
    const double t = from + (to - from) * k / pieces;
    out.push_back(centre + r * Vec3(std::cos(t), std::sin(t), 0));
  }
  return out;
}

double total_length(const Skeleton& s) {
  double l = 0;
  for (Eigen::Index e = 0; e < s.edges.rows(); ++e)
    l += (s.nodes.row(s.edges(e, 0)) - s.nodes.row(s.edges(e, 1))).norm();
  return l;
}

void expect_valid(const Skeleton& s) {
  std::set<std::pair<int, int>> seen;
  for (Eigen::Index e = 0; e < s.edges.rows(); ++e) {
    const int a = s.edges(e, 0), b = s.edges(e, 1);
    EXPECT_NE(a, b);
    EXPECT_TRUE(seen.insert({std::min(a, b), std::max(a, b)}).second) << "repeated edge";
  }
  for (Eigen::Index v = 0; v < s.vertex_to_node.size(); ++v) {
    EXPECT_GE(s.vertex_to_node(v), 0);
    EXPECT_LT(s.vertex_to_node(v), s.nodes.rows());
  }
}

}  // namespace

TEST(ResampleSkeleton, PathGetsAboutTargetEdgesAndKeepsItsEnds) {
  const Skeleton path = from_polylines({arc(Vec3::Zero(), 1.0, 0, 2.0, 37)});
  const Skeleton r = resample_skeleton(path, {.target_edges = 100});
  const SkeletonTopology t = skeleton_topology(r);
  EXPECT_EQ(r.edges.rows(), 100);
  EXPECT_EQ(t.leaves, 2);
  EXPECT_TRUE(t.connected());
  EXPECT_NEAR(total_length(r), total_length(path), 1e-3 * total_length(path));
  // The two leaves keep their positions.
  std::vector<Vec3> leaves;
  for (Eigen::Index n = 0; n < r.nodes.rows(); ++n)
    if (t.degree(n) == 1) leaves.push_back(r.nodes.row(n));
  ASSERT_EQ(leaves.size(), 2u);
  EXPECT_LT(std::min((leaves[0] - Vec3(1, 0, 0)).norm(), (leaves[1] - Vec3(1, 0, 0)).norm()), 1e-12);
  expect_valid(r);
}

TEST(ResampleSkeleton, StarKeepsBranchNodeAndSplitsEdgesByLength) {
  const Skeleton star = from_polylines({segment(Vec3::Zero(), Vec3(3, 0, 0), 5),
                                        segment(Vec3::Zero(), Vec3(0, 1, 0), 40),
                                        segment(Vec3::Zero(), Vec3(0, 0, 0.01), 1)});
  const Skeleton r = resample_skeleton(star, {.target_edges = 40});
  const SkeletonTopology t = skeleton_topology(r);
  EXPECT_EQ(t.leaves, 3);
  EXPECT_EQ(t.branch_nodes, 1);
  EXPECT_EQ(t.cycles, 0);
  EXPECT_NEAR(static_cast<double>(r.edges.rows()), 40.0, 2.0);
  expect_valid(r);
}

TEST(ResampleSkeleton, CyclesSurviveATinyTarget) {
  // A ring, a theta graph (three parallel branches) and a lollipop (loop on a branch node).
  auto circle = arc(Vec3::Zero(), 1.0, 0, 2 * std::numbers::pi, 30);
  circle.back() = circle.front();
  const Skeleton ring = from_polylines({circle});
  ASSERT_EQ(skeleton_topology(ring).cycles, 1);
  const Skeleton r1 = resample_skeleton(ring, {.target_edges = 1});
  EXPECT_EQ(skeleton_topology(r1).cycles, 1);
  EXPECT_GE(r1.edges.rows(), 3);
  expect_valid(r1);

  const Vec3 a(0, 0, 0), b(2, 0, 0);
  const Skeleton theta = from_polylines(
      {segment(a, b, 4), {a, Vec3(1, 1, 0), b}, {a, Vec3(1, -1, 0), Vec3(1.5, -1, 0), b}});
  ASSERT_EQ(skeleton_topology(theta).cycles, 2);
  const Skeleton r2 = resample_skeleton(theta, {.target_edges = 1});
  const SkeletonTopology t2 = skeleton_topology(r2);
  EXPECT_EQ(t2.cycles, 2);
  EXPECT_EQ(t2.branch_nodes, 2);
  expect_valid(r2);

  auto loop = arc(Vec3(1, 0, 0), 1.0, std::numbers::pi, 3 * std::numbers::pi, 12);
  loop.back() = loop.front();
  const Skeleton lollipop = from_polylines({segment(Vec3(-2, 0, 0), loop.front(), 3), loop});
  const SkeletonTopology t3 = skeleton_topology(lollipop);
  ASSERT_EQ(t3.cycles, 1);
  ASSERT_EQ(t3.branch_nodes, 1);
  const Skeleton r3 = resample_skeleton(lollipop, {.target_edges = 2});
  const SkeletonTopology u3 = skeleton_topology(r3);
  EXPECT_EQ(u3.cycles, 1);
  EXPECT_EQ(u3.leaves, 1);
  EXPECT_EQ(u3.branch_nodes, 1);
  expect_valid(r3);
}

TEST(ResampleSkeleton, OldNodesGoToTheNearestNewNodeAlongTheirBranch) {
  const Skeleton line = from_polylines({segment(Vec3::Zero(), Vec3(10, 0, 0), 100)});
  const Skeleton r = resample_skeleton(line, {.target_edges = 10});
  ASSERT_EQ(r.edges.rows(), 10);
  for (Eigen::Index v = 0; v < line.vertex_to_node.size(); ++v) {
    const Vec3 old = line.nodes.row(line.vertex_to_node(v));
    const Vec3 now = r.nodes.row(r.vertex_to_node(v));
    double nearest = INFINITY;
    for (Eigen::Index n = 0; n < r.nodes.rows(); ++n)
      nearest = std::min(nearest, (r.nodes.row(n).transpose() - old).norm());
    EXPECT_LE((now - old).norm(), nearest + 1e-9) << "vertex " << v;
  }
}

TEST(ResampleSkeleton, IsDeterministic) {
  const Skeleton star = from_polylines({segment(Vec3::Zero(), Vec3(3, 0, 0), 5),
                                        arc(Vec3(0, 1, 0), 1.0, -std::numbers::pi / 2, 1.0, 9)});
  const Skeleton a = resample_skeleton(star), b = resample_skeleton(star);
  EXPECT_EQ(a.nodes, b.nodes);
  EXPECT_EQ(a.edges, b.edges);
  EXPECT_EQ(a.vertex_to_node, b.vertex_to_node);
}

TEST(ResampleSkeleton, RejectsBadInput) {
  const Skeleton line = from_polylines({segment(Vec3::Zero(), Vec3(1, 0, 0), 3)});
  EXPECT_THROW(resample_skeleton(line, {.target_edges = 0}), InvalidInput);
  Skeleton looped = line;
  looped.edges(0, 1) = looped.edges(0, 0);
  EXPECT_THROW(resample_skeleton(looped), InvalidInput);
  Skeleton repeated = line;
  repeated.edges.row(1) = repeated.edges.row(0).reverse();
  EXPECT_THROW(resample_skeleton(repeated), InvalidInput);
  Skeleton out_of_range = line;
  out_of_range.vertex_to_node(0) = 99;
  EXPECT_THROW(resample_skeleton(out_of_range), InvalidInput);
}

TEST(SkeletonBranches, EdgesMeetingAtDegreeTwoNodesShareABranch) {
  // A "Y": node 0 is the branch node, three arms of 3, 2 and 1 edges.
  Skeleton y;
  y.nodes = MatX3d::Zero(7, 3);
  y.edges.resize(6, 2);
  y.edges << 0, 1, 1, 2, 2, 3,  // arm a: edges 0-2
      0, 4, 4, 5,               // arm b: edges 3-4
      0, 6;                     // arm c: edge 5
  const Eigen::VectorXi branch = skeleton_branches(y);
  ASSERT_EQ(branch.size(), 6);
  EXPECT_EQ(branch(0), 0);
  EXPECT_EQ(branch(1), 0);
  EXPECT_EQ(branch(2), 0);
  EXPECT_EQ(branch(3), 1);
  EXPECT_EQ(branch(4), 1);
  EXPECT_EQ(branch(5), 2);
}

TEST(SkeletonBranches, APureCycleIsOneBranchAndBadEdgesThrow) {
  Skeleton ring;
  ring.nodes = MatX3d::Zero(4, 3);
  ring.edges.resize(4, 2);
  ring.edges << 0, 1, 1, 2, 2, 3, 3, 0;
  EXPECT_EQ(skeleton_branches(ring), Eigen::VectorXi::Zero(4));
  ring.edges(3, 1) = 9;
  EXPECT_THROW(skeleton_branches(ring), InvalidInput);
}
