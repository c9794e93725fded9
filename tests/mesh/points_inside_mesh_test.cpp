#include <cosk/core/errors.h>
#include <cosk/mesh/points_inside_mesh.h>
#include <cosk/synth/shapes.h>

#include <gtest/gtest.h>

using namespace cosk;

TEST(PointsInsideMesh, ClassifiesPointsAroundASphereAndATorus) {
  const Mesh sphere = make_icosphere(3, 1.0, Vec3(1, 2, 3));
  MatX3d p(4, 3);
  p << 1, 2, 3, 1.9, 2, 3, 2.1, 2, 3, 10, 10, 10;
  EXPECT_EQ(points_inside_mesh(sphere, p), (std::vector<bool>{true, true, false, false}));
  const Mesh torus = make_torus(1.0, 0.3, 0.08);
  MatX3d q(3, 3);
  q << 0, 0, 0, 1, 0, 0, 0, -1, 0.2;
  EXPECT_EQ(points_inside_mesh(torus, q), (std::vector<bool>{false, true, true}));
}

TEST(PointsInsideMesh, RejectsBadFaces) {
  Mesh m = make_icosphere(1);
  m.F(0, 0) = 99999;
  EXPECT_THROW(points_inside_mesh(m, MatX3d::Zero(1, 3)), InvalidInput);
}
