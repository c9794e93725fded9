#include "skeleton/fixtures.h"

#include <cosk/core/errors.h>
#include <cosk/skeleton/collapse_to_graph.h>
#include <cosk/skeleton/feature_transform.h>
#include <cosk/skeleton/resample_skeleton.h>
#include <cosk/synth/shapes.h>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

using namespace cosk;

namespace {

Skeleton tripod_skeleton(const Mesh& tripod) {
  return resample_skeleton(collapse_to_graph(test::contracted_tripod(tripod, 1.0)),
                           {.target_edges = 30});
}

}  // namespace

TEST(FeatureTransform, MapsEveryFaceToAnEdgeAtItsOwnNodes) {
  const Mesh tripod = make_tripod(1.0, 0.22, 0.06);
  const Skeleton s = feature_transform(tripod, tripod_skeleton(tripod));
  ASSERT_EQ(s.face_to_edge.size(), tripod.F.rows());
  for (Eigen::Index f = 0; f < tripod.F.rows(); ++f) {
    const int e = s.face_to_edge(f);
    ASSERT_GE(e, 0);
    ASSERT_LT(e, s.edges.rows());
    bool touches = false;
    for (int c = 0; c < 3; ++c) {
      const int n = s.vertex_to_node(tripod.F(f, c));
      touches |= s.edges(e, 0) == n || s.edges(e, 1) == n;
    }
    EXPECT_TRUE(touches) << "face " << f;
  }
}

TEST(FeatureTransform, PicksTheNearestCandidateEdge) {
  // Two-edge skeleton along x; one triangle whose vertices all map to the middle node.
  Skeleton s;
  s.nodes.resize(3, 3);
  s.nodes << -1, 0, 0, 0, 0, 0, 1, 0, 0;
  s.edges.resize(2, 2);
  s.edges << 0, 1, 1, 2;
  Mesh m;
  m.V.resize(3, 3);
  m.V << 0.5, 1, 0, 0.7, 1, 0.1, 0.6, 1, -0.1;
  m.F.resize(1, 3);
  m.F << 0, 1, 2;
  s.vertex_to_node = Eigen::VectorXi::Constant(3, 1);
  EXPECT_EQ(feature_transform(m, s).face_to_edge(0), 1);
  m.V.col(0) *= -1;
  EXPECT_EQ(feature_transform(m, s).face_to_edge(0), 0);
  // Equidistant: the lower edge index wins.
  m.V.col(0).setZero();
  EXPECT_EQ(feature_transform(m, s).face_to_edge(0), 0);
}

TEST(FeatureTransform, SameResultAtAnyThreadCount) {
  const Mesh tripod = make_tripod(1.0, 0.22, 0.06);
  const Skeleton s = tripod_skeleton(tripod);
  Eigen::VectorXi one, two;
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
    one = feature_transform(tripod, s).face_to_edge;
  }
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
    two = feature_transform(tripod, s).face_to_edge;
  }
  EXPECT_EQ(one, two);
}

TEST(FeatureTransform, RejectsBadInput) {
  const Mesh sphere = make_icosphere(1);
  Skeleton none;
  none.nodes = MatX3d::Zero(1, 3);
  none.vertex_to_node = Eigen::VectorXi::Zero(sphere.V.rows());
  EXPECT_THROW(feature_transform(sphere, none), InvalidInput);
  Skeleton s = collapse_to_graph(sphere);
  Skeleton short_map = s;
  short_map.vertex_to_node.conservativeResize(3);
  EXPECT_THROW(feature_transform(sphere, short_map), InvalidInput);
  Skeleton bad = s;
  bad.vertex_to_node(0) = -1;
  EXPECT_THROW(feature_transform(sphere, bad), InvalidInput);
}
