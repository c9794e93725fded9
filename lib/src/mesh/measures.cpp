#include <cosk/mesh/measures.h>

namespace cosk {

namespace {
Vec3 corner(const Mesh& mesh, int f, int c) { return mesh.V.row(mesh.F(f, c)).transpose(); }
}  // namespace

Eigen::VectorXd face_areas(const Mesh& mesh) {
  Eigen::VectorXd A(mesh.F.rows());
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const Vec3 a = corner(mesh, f, 0), b = corner(mesh, f, 1), c = corner(mesh, f, 2);
    A(f) = 0.5 * (b - a).cross(c - a).norm();
  }
  return A;
}

MatX3d face_normals(const Mesh& mesh) {
  MatX3d N(mesh.F.rows(), 3);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const Vec3 a = corner(mesh, f, 0), b = corner(mesh, f, 1), c = corner(mesh, f, 2);
    const Vec3 n = (b - a).cross(c - a);
    const double len = n.norm();
    N.row(f) = (len > 0 ? Vec3(n / len) : Vec3::Zero()).transpose();
  }
  return N;
}

MatX3d face_centroids(const Mesh& mesh) {
  MatX3d C(mesh.F.rows(), 3);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    C.row(f) = (corner(mesh, f, 0) + corner(mesh, f, 1) + corner(mesh, f, 2)).transpose() / 3.0;
  return C;
}

Eigen::AlignedBox3d bounding_box(const Mesh& mesh) {
  Eigen::AlignedBox3d box;
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) box.extend(mesh.V.row(v).transpose());
  return box;
}

double bounding_box_diagonal(const Mesh& mesh) {
  if (mesh.V.rows() == 0) return 0.0;
  return bounding_box(mesh).diagonal().norm();
}

double surface_area(const Mesh& mesh) { return face_areas(mesh).sum(); }

double signed_volume(const Mesh& mesh) {
  double volume = 0.0;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    volume += corner(mesh, f, 0).dot(corner(mesh, f, 1).cross(corner(mesh, f, 2)));
  return volume / 6.0;
}

}  // namespace cosk
