#include <cosk/mesh/laplacian.h>

#include <algorithm>
#include <vector>

namespace cosk {

Eigen::SparseMatrix<double> cotangent_laplacian(const Mesh& mesh, double clamp_cotangent) {
  const Eigen::Index nv = mesh.V.rows();
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(static_cast<size_t>(mesh.F.rows()) * 12);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    for (int c = 0; c < 3; ++c) {
      // Corner c is opposite the side (i, j).
      const int i = mesh.F(f, (c + 1) % 3), j = mesh.F(f, (c + 2) % 3), k = mesh.F(f, c);
      const Vec3 u = mesh.V.row(i) - mesh.V.row(k);
      const Vec3 v = mesh.V.row(j) - mesh.V.row(k);
      const double sin_angle = u.cross(v).norm();
      double cot = sin_angle > 0 ? u.dot(v) / sin_angle : clamp_cotangent;
      cot = std::clamp(cot, -clamp_cotangent, clamp_cotangent);
      const double w = 0.5 * cot;
      triplets.emplace_back(i, j, w);
      triplets.emplace_back(j, i, w);
      triplets.emplace_back(i, i, -w);
      triplets.emplace_back(j, j, -w);
    }
  }
  Eigen::SparseMatrix<double> L(nv, nv);
  L.setFromTriplets(triplets.begin(), triplets.end());
  return L;
}

Eigen::VectorXd vertex_areas(const Mesh& mesh) {
  Eigen::VectorXd area = Eigen::VectorXd::Zero(mesh.V.rows());
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const Vec3 a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)),
               c = mesh.V.row(mesh.F(f, 2));
    const double third = (b - a).cross(c - a).norm() / 6.0;
    for (int k = 0; k < 3; ++k) area(mesh.F(f, k)) += third;
  }
  return area;
}

Eigen::SparseMatrix<double> mass_matrix(const Mesh& mesh) {
  const Eigen::VectorXd area = vertex_areas(mesh);
  Eigen::SparseMatrix<double> M(area.size(), area.size());
  M.reserve(Eigen::VectorXi::Ones(area.size()));
  for (Eigen::Index v = 0; v < area.size(); ++v) M.insert(v, v) = area(v);
  M.makeCompressed();
  return M;
}

}  // namespace cosk
