#include <cosk/mesh/measures.h>
#include <cosk/synth/shapes.h>

#include <gtest/gtest.h>

#include <numbers>

using namespace cosk;

TEST(Measures, SphereAreaAndVolumeApproachTheExactValues) {
  const Mesh sphere = make_icosphere(4, 2.0);
  EXPECT_NEAR(surface_area(sphere), 4 * std::numbers::pi * 4.0, 0.02 * 16 * std::numbers::pi);
  EXPECT_NEAR(signed_volume(sphere), 4.0 / 3.0 * std::numbers::pi * 8.0, 0.03 * 33.5);
}

TEST(Measures, NormalsPointOutwardOnASphere) {
  const Mesh sphere = make_icosphere(2);
  const MatX3d N = face_normals(sphere);
  const MatX3d C = face_centroids(sphere);
  for (Eigen::Index f = 0; f < N.rows(); ++f) EXPECT_GT(N.row(f).dot(C.row(f)), 0.9);
}

TEST(Measures, BoundingBoxDiagonalOfUnitSphereIsTwoRootThree) {
  EXPECT_NEAR(bounding_box_diagonal(make_icosphere(3)), 2 * std::sqrt(3.0), 0.05);
  EXPECT_EQ(bounding_box_diagonal(Mesh{}), 0.0);
}
