#include <cosk/core/errors.h>
#include <cosk/mesh/points_inside_closed_mesh.h>
#include <cosk/mesh/points_inside_mesh.h>
#include <cosk/synth/shapes.h>

#include <gtest/gtest.h>

#include <limits>
#include <random>

using namespace cosk;

namespace {

MatX3d random_points_in_box(const Mesh& m, int count, unsigned seed) {
  const Vec3 lo = m.V.colwise().minCoeff().transpose().array() - 0.1;
  const Vec3 hi = m.V.colwise().maxCoeff().transpose().array() + 0.1;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  MatX3d p(count, 3);
  for (int i = 0; i < count; ++i)
    for (int k = 0; k < 3; ++k) p(i, k) = lo(k) + unit(rng) * (hi(k) - lo(k));
  return p;
}

}  // namespace

TEST(PointsInsideClosedMesh, AgreesWithTheWindingNumberOnRandomPoints) {
  for (const Mesh& m : {make_icosphere(3, 1.0, Vec3(1, 2, 3)), make_torus(1.0, 0.3, 0.08),
                        make_tripod(1.0, 0.22, 0.08)}) {
    const MatX3d p = random_points_in_box(m, 2000, 7);
    EXPECT_EQ(points_inside_closed_mesh(m, p), points_inside_mesh(m, p));
  }
}

TEST(PointsInsideClosedMesh, RaysThroughVerticesAndEdgesCountOnce) {
  // Points with the (y, z) of a vertex or of an edge midpoint of a unit sphere: their +x rays
  // pass exactly through that vertex or edge. At x = 0 they are inside (those off the sphere's
  // silhouette, y^2 + z^2 < 0.8); at x = -3 outside, their rays crossing the sphere twice.
  const Mesh m = make_icosphere(2);
  std::vector<Vec3> ties;
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) ties.push_back(m.V.row(v));
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    for (int c = 0; c < 3; ++c)
      ties.push_back(0.5 * (m.V.row(m.F(f, c)) + m.V.row(m.F(f, (c + 1) % 3))).transpose());
  std::erase_if(ties, [](const Vec3& t) { return t.y() * t.y() + t.z() * t.z() >= 0.8; });
  ASSERT_GT(ties.size(), 100u);
  MatX3d p(2 * static_cast<Eigen::Index>(ties.size()), 3);
  std::vector<bool> expected;
  for (size_t i = 0; i < ties.size(); ++i) {
    p.row(static_cast<Eigen::Index>(2 * i)) << 0.0, ties[i].y(), ties[i].z();
    p.row(static_cast<Eigen::Index>(2 * i + 1)) << -3.0, ties[i].y(), ties[i].z();
    expected.push_back(true);
    expected.push_back(false);
  }
  EXPECT_EQ(points_inside_closed_mesh(m, p), expected);
  // and the grid of an axis-aligned cube, whose rays run along its edges and through its corners
  Mesh cube;
  cube.V.resize(8, 3);
  cube.V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1;
  cube.F.resize(12, 3);
  cube.F << 0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6,
      3, 0, 4, 3, 4, 7;
  MatX3d q(6, 3);
  q << 0.5, 0.5, 0.5,  // centre: the ray leaves through the diagonal of the +x face
      0.5, 0.0, 0.5,   // on the -y face: boundary, either answer, but one answer
      -1, 0.5, 0.5,    // in front: enters and leaves
      0.5, 0.25, 0.75, 2, 0.5, 0.5, 0.5, 0.5, 2;
  const std::vector<bool> got = points_inside_closed_mesh(cube, q);
  EXPECT_TRUE(got[0]);
  EXPECT_FALSE(got[2]);
  EXPECT_TRUE(got[3]);
  EXPECT_FALSE(got[4]);
  EXPECT_FALSE(got[5]);
}

TEST(PointsInsideClosedMesh, TwoOverlappingSpheresAreOneSolid) {
  // a self-intersecting closed surface: the union of two spheres' triangles, inside where the
  // winding number is positive (1 in either ball, 2 in both)
  const Mesh a = make_icosphere(3, 1.0), b = make_icosphere(3, 1.0, Vec3(1, 0, 0));
  Mesh both;
  both.V.resize(a.V.rows() + b.V.rows(), 3);
  both.V << a.V, b.V;
  both.F.resize(a.F.rows() + b.F.rows(), 3);
  both.F << a.F, (b.F.array() + static_cast<int>(a.V.rows())).matrix();
  MatX3d p(4, 3);
  p << -0.5, 0, 0, 0.5, 0, 0, 1.5, 0, 0, 3, 0, 0;
  EXPECT_EQ(points_inside_closed_mesh(both, p), (std::vector<bool>{true, true, true, false}));
}

TEST(PointsInsideClosedMesh, HugeAndTinyFacesTogether) {
  // a 12-triangle box of side 20 around a fine sphere: the box's faces cover the whole grid; the
  // answers are still the winding number's (inside the box, outside or inside the sphere: the
  // sphere is a second shell, so its inside has winding number 2)
  Mesh box;
  box.V.resize(8, 3);
  box.V << -10, -10, -10, 10, -10, -10, 10, 10, -10, -10, 10, -10, -10, -10, 10, 10, -10, 10, 10, 10,
      10, -10, 10, 10;
  box.F.resize(12, 3);
  box.F << 0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6,
      3, 0, 4, 3, 4, 7;
  const Mesh sphere = make_icosphere(4, 1.0);
  Mesh both;
  both.V.resize(box.V.rows() + sphere.V.rows(), 3);
  both.V << box.V, sphere.V;
  both.F.resize(box.F.rows() + sphere.F.rows(), 3);
  both.F << box.F, (sphere.F.array() + 8).matrix();
  const MatX3d p = random_points_in_box(both, 3000, 11);
  EXPECT_EQ(points_inside_closed_mesh(both, p), points_inside_mesh(both, p));
}

TEST(PointsInsideClosedMesh, RejectsNonFiniteVertices) {
  Mesh m = make_icosphere(1);
  m.V(3, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(points_inside_closed_mesh(m, MatX3d::Zero(1, 3)), InvalidInput);
}

TEST(PointsInsideClosedMesh, RejectsBadFaces) {
  Mesh m = make_icosphere(1);
  m.F(0, 0) = 99999;
  EXPECT_THROW(points_inside_closed_mesh(m, MatX3d::Zero(1, 3)), InvalidInput);
}
