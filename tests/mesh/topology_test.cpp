#include <cosk/mesh/topology.h>
#include <cosk/synth/shapes.h>

#include <gtest/gtest.h>

using namespace cosk;

TEST(Topology, ClosedSphereHasEveryEdgeOnTwoFaces) {
  const Mesh sphere = make_icosphere(2);
  const EdgeTopology topo = edge_topology(sphere);
  EXPECT_EQ(topo.edges.rows(), sphere.F.rows() * 3 / 2);
  for (const auto& faces : topo.faces) EXPECT_EQ(faces.size(), 2u);
  EXPECT_EQ(euler_characteristic(sphere), 2);
}

TEST(Topology, FaceEdgesPointAtTheOppositeSide) {
  const Mesh sphere = make_icosphere(1);
  const EdgeTopology topo = edge_topology(sphere);
  for (Eigen::Index f = 0; f < sphere.F.rows(); ++f)
    for (int c = 0; c < 3; ++c) {
      const int e = topo.face_edges(f, c);
      const int a = sphere.F(f, (c + 1) % 3), b = sphere.F(f, (c + 2) % 3);
      EXPECT_EQ(topo.edges(e, 0), std::min(a, b));
      EXPECT_EQ(topo.edges(e, 1), std::max(a, b));
    }
}

TEST(Topology, TwoSpheresAreTwoComponents) {
  const Mesh a = make_icosphere(1), b = make_icosphere(1, 1.0, Vec3(5, 0, 0));
  Mesh both;
  both.V.resize(a.V.rows() + b.V.rows(), 3);
  both.V << a.V, b.V;
  both.F.resize(a.F.rows() + b.F.rows(), 3);
  both.F << a.F, (b.F.array() + static_cast<int>(a.V.rows())).matrix();
  EXPECT_EQ(component_count(both), 2);
  EXPECT_EQ(component_count(a), 1);
  EXPECT_EQ(component_count(Mesh{}), 0);
}

TEST(Topology, FaceAdjacencyOfAClosedMeshHasThreeNeighbours) {
  for (const auto& list : face_adjacency(make_icosphere(2))) EXPECT_EQ(list.size(), 3u);
}
