#include <cosk/mesh/mesh_info.h>

#include <cosk/mesh/measures.h>
#include <cosk/mesh/topology.h>

#include "mesh/detail/surface.h"

#include <algorithm>

namespace cosk {

MeshInfo mesh_info(const Mesh& mesh) {
  mesh_detail::check_indices_and_coordinates(mesh, "");
  MeshInfo info;
  info.vertices = mesh.V.rows();
  info.faces = mesh.F.rows();
  info.bbox = bounding_box(mesh);
  if (mesh.F.rows() == 0) {
    info.unused_vertices = info.vertices;
    return info;
  }
  info.area = surface_area(mesh);
  info.volume = signed_volume(mesh);

  const mesh_detail::Sides sides = mesh_detail::build_sides(mesh.F);
  info.edges = sides.edges();
  info.boundary_edges = std::count(sides.face_count.begin(), sides.face_count.end(), 1);
  info.non_manifold_edges = std::count_if(sides.face_count.begin(), sides.face_count.end(),
                                          [](int n) { return n > 2; });
  info.non_manifold_vertices = mesh_detail::non_manifold_vertex_count(mesh.F, mesh.V.rows(), sides);
  info.closed = info.boundary_edges == 0 && info.non_manifold_edges == 0;

  const std::vector<bool> repeated = mesh_detail::repeated_index_faces(mesh.F);
  const Eigen::VectorXd areas = face_areas(mesh);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    if (repeated[static_cast<std::size_t>(f)] || areas(f) <= 0.0) ++info.degenerate_faces;
  const std::vector<bool> duplicate = mesh_detail::duplicate_faces(mesh.F);
  info.duplicate_faces = std::count(duplicate.begin(), duplicate.end(), true);

  // Per component: referenced vertices, edges (by the component of their first face), faces.
  const Eigen::VectorXi component = face_components(mesh);
  info.components = component.maxCoeff() + 1;
  const auto nc = static_cast<std::size_t>(info.components);
  std::vector<std::int64_t> v_count(nc, 0), e_count(nc, 0), f_count(nc, 0);
  std::vector<int> vertex_component(static_cast<std::size_t>(mesh.V.rows()), -1);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const int c = component(f);
    ++f_count[static_cast<std::size_t>(c)];
    for (int k = 0; k < 3; ++k) {
      int& vc = vertex_component[static_cast<std::size_t>(mesh.F(f, k))];
      if (vc < 0) {
        vc = c;
        ++v_count[static_cast<std::size_t>(c)];
      }
    }
  }
  for (std::size_t e = 0; e < sides.face_count.size(); ++e)
    ++e_count[static_cast<std::size_t>(component(sides.first_side[e] / 3))];
  info.unused_vertices = std::count(vertex_component.begin(), vertex_component.end(), -1);
  std::int64_t chi = 0;
  int genus = 0;
  bool genus_defined = info.closed && info.non_manifold_vertices == 0;
  for (std::size_t c = 0; c < nc; ++c) {
    const std::int64_t chi_c = v_count[c] - e_count[c] + f_count[c];
    chi += chi_c;
    if (chi_c > 2 || (2 - chi_c) % 2 != 0) genus_defined = false;
    else genus += static_cast<int>((2 - chi_c) / 2);
  }
  info.euler_characteristic = static_cast<int>(chi);
  info.genus = genus_defined ? genus : -1;
  return info;
}

}  // namespace cosk
