#include <cosk/mesh/points_inside_mesh.h>

#include <cosk/core/errors.h>

#include <cosk/core/parallel_for.h>

#include <cmath>
#include <numbers>
#include <string>

namespace cosk {

std::vector<bool> points_inside_mesh(const Mesh& mesh, const MatX3d& points) {
  const Eigen::Index nv = mesh.V.rows();
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int c = 0; c < 3; ++c)
      if (mesh.F(f, c) < 0 || mesh.F(f, c) >= nv)
        throw InvalidInput("points_inside_mesh: face " + std::to_string(f) +
                           " has a vertex index out of range");
  std::vector<char> inside(static_cast<size_t>(points.rows()), 0);
  cosk::parallel_for(Eigen::Index{0}, points.rows(), [&](Eigen::Index p) {
    const Vec3 q = points.row(p).transpose();
    double solid = 0;  // summed in face order: fixed order, no parallel reduction
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
      const Vec3 a = mesh.V.row(mesh.F(f, 0)).transpose() - q;
      const Vec3 b = mesh.V.row(mesh.F(f, 1)).transpose() - q;
      const Vec3 c = mesh.V.row(mesh.F(f, 2)).transpose() - q;
      const double la = a.norm(), lb = b.norm(), lc = c.norm();
      // Van Oosterom & Strackee 1983: tan(omega / 2) = det / denominator.
      const double det = a.dot(b.cross(c));
      const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
      solid += 2.0 * std::atan2(det, den);
    }
    inside[static_cast<size_t>(p)] = solid / (4.0 * std::numbers::pi) > 0.5;
  });
  return {inside.begin(), inside.end()};
}

}  // namespace cosk
