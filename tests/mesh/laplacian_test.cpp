#include <cosk/mesh/laplacian.h>
#include <cosk/mesh/measures.h>
#include <cosk/synth/shapes.h>

#include <gtest/gtest.h>

using namespace cosk;

TEST(Laplacian, RowsSumToZeroAndMatrixIsSymmetric) {
  const Mesh sphere = make_icosphere(2);
  const Eigen::SparseMatrix<double> L = cotangent_laplacian(sphere);
  const Eigen::VectorXd row_sums = L * Eigen::VectorXd::Ones(L.cols());
  EXPECT_LT(row_sums.cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_LT((Eigen::SparseMatrix<double>(L.transpose()) - L).norm(), 1e-10);
}

TEST(Laplacian, MeanCurvatureNormalOfSpherePointsInward) {
  // L x = -2 H n A on a sphere of radius 1: the Laplacian of positions points to the centre.
  const Mesh sphere = make_icosphere(3);
  const Eigen::SparseMatrix<double> L = cotangent_laplacian(sphere);
  const Eigen::MatrixXd Hn = L * sphere.V;
  const Eigen::VectorXd area = vertex_areas(sphere);
  double magnitude = 0.0;
  for (Eigen::Index v = 0; v < sphere.V.rows(); ++v) {
    const Vec3 hn = Hn.row(v).transpose();
    EXPECT_LT(hn.dot(sphere.V.row(v).transpose()), 0.0);
    magnitude += hn.norm();
  }
  // |mean curvature normal| = 2H = 2/r, on average over the area (barycentric cells are not
  // exact at the icosahedron's valence-5 vertices).
  EXPECT_NEAR(magnitude / area.sum(), 2.0, 0.1);
}

TEST(Laplacian, MassMatrixSumsToSurfaceArea) {
  const Mesh sphere = make_icosphere(2);
  EXPECT_NEAR(mass_matrix(sphere).sum(), surface_area(sphere), 1e-9);
}
