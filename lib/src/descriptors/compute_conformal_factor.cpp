#include <cosk/descriptors/compute_conformal_factor.h>

#include <cosk/core/errors.h>
#include <cosk/mesh/laplacian.h>

#include "descriptors/detail/check_mesh.h"

#include <Eigen/SparseCholesky>

#include <cmath>
#include <numbers>

namespace cosk {

namespace {

/// `#V` angle defect: 2 pi minus the sum of the corner angles at each vertex.
Eigen::VectorXd angle_defects(const Mesh& mesh) {
  Eigen::VectorXd K = Eigen::VectorXd::Constant(mesh.V.rows(), 2.0 * std::numbers::pi);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int c = 0; c < 3; ++c) {
      const int i = mesh.F(f, c);
      const Vec3 u = (mesh.V.row(mesh.F(f, (c + 1) % 3)) - mesh.V.row(i)).transpose();
      const Vec3 v = (mesh.V.row(mesh.F(f, (c + 2) % 3)) - mesh.V.row(i)).transpose();
      K(i) -= std::atan2(u.cross(v).norm(), u.dot(v));
    }
  return K;
}

}  // namespace

Eigen::VectorXd compute_conformal_factor(const Mesh& mesh, const ConformalFactorParams& params) {
  detail::check_descriptor_input(mesh, params.name, "conformal factor");
  if (!(params.clamp_cotangent > 0))
    throw InvalidInput(with_context(params.name, "conformal factor: clamp_cotangent must be > 0"));
  const Eigen::Index n = mesh.V.rows();
  if (n < 4) throw InvalidInput(with_context(params.name, "conformal factor: fewer than 4 vertices"));

  const Eigen::VectorXd K = angle_defects(mesh);
  const Eigen::VectorXd area = vertex_areas(mesh);
  const double total_area = area.sum();
  if (!(total_area > 0))
    throw InvalidInput(with_context(params.name, "conformal factor: zero surface area"));
  const Eigen::VectorXd rhs = K.sum() * area / total_area - K;

  // -L is positive semi-definite with the constants as kernel (connected mesh): pin the last
  // vertex to 0, which leaves a positive definite system.
  const Eigen::SparseMatrix<double> A = -cotangent_laplacian(mesh, params.clamp_cotangent);
  const Eigen::SparseMatrix<double> reduced = A.topLeftCorner(n - 1, n - 1);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(reduced);
  if (solver.info() != Eigen::Success)
    throw SolverError(with_context(params.name, "conformal factor: factorisation failed"));
  Eigen::VectorXd phi = Eigen::VectorXd::Zero(n);
  phi.head(n - 1) = solver.solve(rhs.head(n - 1));
  if (solver.info() != Eigen::Success || !phi.allFinite())
    throw SolverError(with_context(params.name, "conformal factor: solve failed"));
  // A pinned vertex is exact only when the residual at it vanishes; a disconnected mesh (more
  // kernel) leaves a singular system that LDLT may not flag, so check the residual.
  const double residual = (A * phi - rhs).norm();
  if (!(residual <= 1e-4 * std::max(1.0, rhs.norm())))
    throw SolverError(with_context(
        params.name, "conformal factor: Poisson solve inaccurate (residual " +
                         std::to_string(residual) + "; is the mesh connected?)"));
  phi.array() -= phi.dot(area) / total_area;

  Eigen::VectorXd per_face(mesh.F.rows());
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    per_face(f) = (phi(mesh.F(f, 0)) + phi(mesh.F(f, 1)) + phi(mesh.F(f, 2))) / 3.0;
  return per_face;
}

}  // namespace cosk
