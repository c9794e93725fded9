#include <cosk/mesh/measures.h>
#include <cosk/mesh/topology.h>
#include <cosk/synth/implicit.h>
#include <cosk/synth/polygonize.h>
#include <cosk/synth/shapes.h>

#include <gtest/gtest.h>

#include <numbers>

using namespace cosk;

namespace {
void expect_closed_manifold_oriented(const Mesh& mesh, int genus) {
  ASSERT_GT(mesh.F.rows(), 0);
  const EdgeTopology topo = edge_topology(mesh);
  for (const auto& faces : topo.faces) ASSERT_EQ(faces.size(), 2u);
  EXPECT_EQ(component_count(mesh), 1);
  EXPECT_EQ(euler_characteristic(mesh), 2 - 2 * genus);
  EXPECT_GT(signed_volume(mesh), 0.0);
  EXPECT_GT(face_areas(mesh).minCoeff(), 0.0);
}
}  // namespace

TEST(Polygonize, SphereIsClosedOrientedAndAccurate) {
  const Mesh mesh = polygonize([](const Vec3& p) { return implicit::sphere(p, Vec3::Zero(), 1.0); },
                               Eigen::AlignedBox3d(Vec3::Constant(-1), Vec3::Constant(1)),
                               {.cell_size = 0.1});
  expect_closed_manifold_oriented(mesh, 0);
  EXPECT_NEAR(signed_volume(mesh), 4.0 / 3.0 * std::numbers::pi, 0.05);
}

TEST(Polygonize, FixtureShapesHaveTheirGenus) {
  expect_closed_manifold_oriented(make_capsule(), 0);
  expect_closed_manifold_oriented(make_tripod(), 0);
  expect_closed_manifold_oriented(make_torus(), 1);
}

TEST(Polygonize, IsDeterministic) {
  const Mesh a = make_tripod(), b = make_tripod();
  EXPECT_EQ(a.V, b.V);
  EXPECT_EQ(a.F, b.F);
}

TEST(Polygonize, RejectsNonPositiveCellSize) {
  EXPECT_THROW(polygonize([](const Vec3&) { return 1.0; }, Eigen::AlignedBox3d(Vec3::Zero(), Vec3::Ones()),
                          {.cell_size = 0}),
               std::invalid_argument);
}
