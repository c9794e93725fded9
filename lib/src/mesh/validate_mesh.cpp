#include <cosk/mesh/validate_mesh.h>
#include <cosk/mesh/validate_mesh_mapped.h>

#include <cosk/core/errors.h>
#include <cosk/mesh/measures.h>
#include <cosk/mesh/topology.h>

#include "mesh/detail/surface.h"

#include <algorithm>
#include <cmath>
#include <deque>

namespace cosk {

namespace {

using mesh_detail::Sides;

std::string plural(std::int64_t n, const std::string& one, const std::string& many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

MatX3i keep_rows(const MatX3i& F, const std::vector<bool>& drop, std::vector<int>& source) {
  const auto kept = static_cast<Eigen::Index>(std::count(drop.begin(), drop.end(), false));
  MatX3i out(kept, 3);
  Eigen::Index r = 0;
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    if (!drop[static_cast<std::size_t>(f)]) {
      source[static_cast<std::size_t>(r)] = source[static_cast<std::size_t>(f)];
      out.row(r++) = F.row(f);
    }
  source.resize(static_cast<std::size_t>(kept));
  return out;
}

/// Flips faces so that every two-face edge is traversed in opposite directions.
void orient_consistently(MatX3i& F, const Sides& sides, const std::string& name) {
  const auto nf = static_cast<std::size_t>(F.rows());
  auto directed = [&](int s) {
    const int f = s / 3, c = s % 3;
    return std::pair<int, int>(F(f, (c + 1) % 3), F(f, (c + 2) % 3));
  };
  // Neighbour across each side and whether the two faces traverse the edge the same way.
  std::vector<int> across(3 * nf, -1);
  std::vector<char> same(3 * nf, 0);
  for (std::size_t e = 0; e < sides.face_count.size(); ++e) {
    if (sides.face_count[e] != 2) continue;
    const int s1 = sides.first_side[e], s2 = sides.second_side[e];
    const char equal = directed(s1) == directed(s2);
    across[static_cast<std::size_t>(s1)] = s2 / 3;
    across[static_cast<std::size_t>(s2)] = s1 / 3;
    same[static_cast<std::size_t>(s1)] = same[static_cast<std::size_t>(s2)] = equal;
  }
  std::vector<signed char> flip(nf, -1);
  std::deque<int> queue;
  for (std::size_t start = 0; start < nf; ++start) {
    if (flip[start] >= 0) continue;
    flip[start] = 0;
    queue.push_back(static_cast<int>(start));
    while (!queue.empty()) {
      const int f = queue.front();
      queue.pop_front();
      for (int c = 0; c < 3; ++c) {
        const auto s = static_cast<std::size_t>(3 * f + c);
        const int g = across[s];
        if (g < 0) continue;
        const signed char want = static_cast<signed char>(flip[static_cast<std::size_t>(f)] ^ same[s]);
        if (flip[static_cast<std::size_t>(g)] < 0) {
          flip[static_cast<std::size_t>(g)] = want;
          queue.push_back(g);
        } else if (flip[static_cast<std::size_t>(g)] != want) {
          throw InvalidInput(with_context(name, "non-orientable surface (faces " + std::to_string(f) +
                                                    " and " + std::to_string(g) +
                                                    " cannot be oriented consistently)"));
        }
      }
    }
  }
  for (std::size_t f = 0; f < nf; ++f)
    if (flip[f] == 1) std::swap(F(static_cast<Eigen::Index>(f), 1), F(static_cast<Eigen::Index>(f), 2));
}

/// Boundary loops of a consistently oriented manifold mesh, each as its vertex sequence.
std::vector<std::vector<int>> boundary_loops(const MatX3i& F, const Sides& sides, Eigen::Index nv) {
  std::vector<int> next(static_cast<std::size_t>(nv), -1);
  std::vector<int> starts;
  for (std::size_t e = 0; e < sides.face_count.size(); ++e) {
    if (sides.face_count[e] != 1) continue;
    const int s = sides.first_side[e], f = s / 3, c = s % 3;
    const int a = F(f, (c + 1) % 3), b = F(f, (c + 2) % 3);
    next[static_cast<std::size_t>(a)] = b;  // unique: vertices are manifold
    starts.push_back(a);
  }
  std::sort(starts.begin(), starts.end());
  std::vector<bool> seen(static_cast<std::size_t>(nv), false);
  std::vector<std::vector<int>> loops;
  for (int start : starts) {
    if (seen[static_cast<std::size_t>(start)]) continue;
    std::vector<int> loop;
    for (int v = start; v >= 0 && !seen[static_cast<std::size_t>(v)]; v = next[static_cast<std::size_t>(v)]) {
      seen[static_cast<std::size_t>(v)] = true;
      loop.push_back(v);
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

}  // namespace

ValidatedMesh validate_mesh_mapped(const Mesh& mesh, const std::string& name, const ValidateParams& params) {
  auto fail = [&](const std::string& what) { throw InvalidInput(with_context(name, what)); };
  if (mesh.V.rows() == 0) fail("no vertices");
  if (mesh.F.rows() == 0) fail("no faces");
  if (mesh.F.rows() > params.max_faces)
    fail(plural(mesh.F.rows(), "face", "faces") + ", more than the limit of " +
         std::to_string(params.max_faces));
  mesh_detail::check_indices_and_coordinates(mesh, name);
  const Eigen::Index input_faces = mesh.F.rows();

  Mesh out;
  out.V = mesh.V;
  out.F = mesh.F;
  std::vector<int> face_source(static_cast<std::size_t>(mesh.F.rows()));
  for (std::size_t f = 0; f < face_source.size(); ++f) face_source[f] = static_cast<int>(f);

  // 1. merge exactly coincident vertices
  if (params.merge_coincident_vertices) {
    const std::vector<int> rep = mesh_detail::coincident_representatives(out.V);
    for (Eigen::Index f = 0; f < out.F.rows(); ++f)
      for (int c = 0; c < 3; ++c) out.F(f, c) = rep[static_cast<std::size_t>(out.F(f, c))];
  }
  // 2-3. faces with repeated indices, duplicate faces
  out.F = keep_rows(out.F, mesh_detail::repeated_index_faces(out.F), face_source);
  if (out.F.rows() == 0)
    fail("all " + plural(input_faces, "face is", "faces are") + " degenerate (repeated vertex indices)");
  out.F = keep_rows(out.F, mesh_detail::duplicate_faces(out.F), face_source);
  {
    const Eigen::VectorXd areas = face_areas(out);
    if ((areas.array() <= 0.0).all())
      fail("all " + plural(input_faces, "face has", "faces have") + " zero area");
  }

  // 4. components
  {
    const Eigen::VectorXi component = face_components(out);
    const int count = component.maxCoeff() + 1;
    if (count > 1) {
      std::vector<std::int64_t> size(static_cast<std::size_t>(count), 0);
      for (Eigen::Index f = 0; f < component.size(); ++f) ++size[static_cast<std::size_t>(component(f))];
      const auto largest = static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
      if (!params.keep_largest_component)
        fail(std::to_string(count) + " components (the largest has " +
             std::to_string(size[static_cast<std::size_t>(largest)]) + " of " +
             std::to_string(out.F.rows()) + " faces)");
      std::vector<bool> drop(static_cast<std::size_t>(out.F.rows()));
      for (Eigen::Index f = 0; f < component.size(); ++f) drop[static_cast<std::size_t>(f)] = component(f) != largest;
      out.F = keep_rows(out.F, drop, face_source);
    }
  }

  // manifoldness
  Sides sides = mesh_detail::build_sides(out.F);
  {
    const auto bad_edges = std::count_if(sides.face_count.begin(), sides.face_count.end(),
                                         [](int n) { return n > 2; });
    if (bad_edges > 0)
      fail("non-manifold: " + plural(bad_edges, "edge", "edges") + " shared by more than 2 faces");
    const std::int64_t bad_vertices = mesh_detail::non_manifold_vertex_count(out.F, out.V.rows(), sides);
    if (bad_vertices > 0)
      fail("non-manifold: " + plural(bad_vertices, "vertex", "vertices") +
           " where separate sheets of faces touch");
  }

  // 5. orientation
  orient_consistently(out.F, sides, name);
  sides = mesh_detail::build_sides(out.F);  // same edges; directions changed

  // 6. boundaries
  const auto boundary = std::count(sides.face_count.begin(), sides.face_count.end(), 1);
  if (boundary > 0) {
    const auto loops = boundary_loops(out.F, sides, out.V.rows());
    std::size_t longest = 0;
    for (const auto& loop : loops) longest = std::max(longest, loop.size());
    if (params.max_hole_edges <= 0 || longest > static_cast<std::size_t>(params.max_hole_edges))
      fail("open mesh, " + plural(boundary, "boundary edge", "boundary edges") + " in " +
           plural(static_cast<std::int64_t>(loops.size()), "hole", "holes") +
           (params.max_hole_edges > 0 ? " (the largest has " + std::to_string(longest) +
                                            " edges, more than max_hole_edges)"
                                      : ""));
    std::vector<Eigen::RowVector3i> added_faces;
    std::vector<Eigen::RowVector3d> added_vertices;
    for (const auto& loop : loops) {
      const auto k = loop.size();
      if (k == 3) {
        added_faces.emplace_back(loop[2], loop[1], loop[0]);
        continue;
      }
      Eigen::RowVector3d centre = Eigen::RowVector3d::Zero();
      for (int v : loop) centre += out.V.row(v);
      centre /= static_cast<double>(k);
      const int m = static_cast<int>(out.V.rows() + static_cast<Eigen::Index>(added_vertices.size()));
      added_vertices.push_back(centre);
      for (std::size_t i = 0; i < k; ++i) added_faces.emplace_back(loop[(i + 1) % k], loop[i], m);
    }
    const Eigen::Index nv = out.V.rows(), nf = out.F.rows();
    out.V.conservativeResize(nv + static_cast<Eigen::Index>(added_vertices.size()), 3);
    for (std::size_t i = 0; i < added_vertices.size(); ++i) out.V.row(nv + static_cast<Eigen::Index>(i)) = added_vertices[i];
    out.F.conservativeResize(nf + static_cast<Eigen::Index>(added_faces.size()), 3);
    for (std::size_t i = 0; i < added_faces.size(); ++i) out.F.row(nf + static_cast<Eigen::Index>(i)) = added_faces[i];
    face_source.resize(face_source.size() + added_faces.size(), -1);
    // A filled 3-loop may duplicate an existing face (a lone triangle): re-check the result.
    sides = mesh_detail::build_sides(out.F);
    if (std::count_if(sides.face_count.begin(), sides.face_count.end(), [](int n) { return n != 2; }) > 0 ||
        mesh_detail::non_manifold_vertex_count(out.F, out.V.rows(), sides) > 0)
      fail("open mesh, " + plural(boundary, "boundary edge", "boundary edges") +
           "; filling the holes does not give a manifold surface");
  }

  // 7. outward orientation
  const double volume = signed_volume(out);
  const double diagonal = bounding_box_diagonal(out);
  if (!(std::abs(volume) > 1e-12 * diagonal * diagonal * diagonal))
    fail("the closed surface encloses no volume (flat or doubled sheet)");
  if (volume < 0) out.F.col(1).swap(out.F.col(2));

  // 8. unused vertices
  std::vector<int> new_index(static_cast<std::size_t>(out.V.rows()), -1);
  for (Eigen::Index f = 0; f < out.F.rows(); ++f)
    for (int c = 0; c < 3; ++c) new_index[static_cast<std::size_t>(out.F(f, c))] = 0;
  int used = 0;
  for (int& i : new_index)
    if (i == 0) i = used++;
  ValidatedMesh result;
  result.mesh.V.resize(used, 3);
  result.vertex_source.resize(used);
  for (Eigen::Index v = 0; v < out.V.rows(); ++v)
    if (const int k = new_index[static_cast<std::size_t>(v)]; k >= 0) {
      result.mesh.V.row(k) = out.V.row(v);
      result.vertex_source(k) = v < mesh.V.rows() ? static_cast<int>(v) : -1;
    }
  for (Eigen::Index f = 0; f < out.F.rows(); ++f)
    for (int c = 0; c < 3; ++c) out.F(f, c) = new_index[static_cast<std::size_t>(out.F(f, c))];
  result.mesh.F = std::move(out.F);
  result.face_source = Eigen::Map<const Eigen::VectorXi>(face_source.data(), static_cast<Eigen::Index>(face_source.size()));
  return result;
}

Mesh validate_mesh(const Mesh& mesh, const std::string& name, const ValidateParams& params) {
  return validate_mesh_mapped(mesh, name, params).mesh;
}

}  // namespace cosk
