#include <cosk/mesh/points_inside_closed_mesh.h>

#include <cosk/core/parallel_for.h>

#include "mesh/detail/surface.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace cosk {
namespace {

// Points are projected on (u, v) = (y, z); the ray runs along +x. (y, z, x) is a cyclic order of
// the axes, so a face's projected signed area has the sign of its normal's x component.
constexpr int U = 1, V = 2, X = 0;

/// Sign of orient2d(a, b, p + (e, e^2)) for an infinitesimal e > 0, exactly (integer
/// coordinates below 2^29, so the products fit in 64 bits): the sign of orient2d when it is non-zero, else that of the
/// first non-vanishing perturbation term. Zero only for a = b. Exactness is what makes the two
/// faces of an edge the ray passes through agree on which of them it crosses.
int perturbed_side(std::int64_t au, std::int64_t av, std::int64_t bu, std::int64_t bv, std::int64_t pu,
                   std::int64_t pv) {
  const std::int64_t du = bu - au, dv = bv - av;
  const std::int64_t o = du * (pv - av) - dv * (pu - au);
  if (o != 0) return o > 0 ? 1 : -1;
  if (dv != 0) return dv < 0 ? 1 : -1;  // d/de: -dv
  if (du != 0) return du > 0 ? 1 : -1;  // d/de^2: du
  return 0;
}

/// (u, v) snapped to a 2^29 integer grid over the mesh's (u, v) box: the predicates are exact
/// on the snapped coordinates (a shift of at most 1e-9 of the box).
struct Snap {
  double min_u, min_v, scale;
  std::int64_t u(double x) const { return std::llround((x - min_u) * scale); }
  std::int64_t v(double x) const { return std::llround((x - min_v) * scale); }
};

/// Uniform grid over the (u, v) boxes of the faces; each cell lists the faces whose box meets it.
struct FaceGrid {
  double min_u = 0, min_v = 0, max_u = 0, max_v = 0, cell = 1;
  int nu = 1, nv = 1;
  std::vector<std::int64_t> start;  // CSR offsets, nu * nv + 1
  std::vector<int> faces;

  int cell_u(double u) const { return std::clamp(static_cast<int>(std::floor((u - min_u) / cell)), 0, nu - 1); }
  int cell_v(double v) const { return std::clamp(static_cast<int>(std::floor((v - min_v) / cell)), 0, nv - 1); }
};

FaceGrid build_grid(const Mesh& mesh) {
  FaceGrid g;
  const Eigen::Index nf = mesh.F.rows();
  const double min_u = mesh.V.col(U).minCoeff(), max_u = mesh.V.col(U).maxCoeff();
  const double min_v = mesh.V.col(V).minCoeff(), max_v = mesh.V.col(V).maxCoeff();
  const double extent = std::max({max_u - min_u, max_v - min_v, 1e-300});
  g.min_u = min_u;
  g.min_v = min_v;
  g.max_u = max_u;
  g.max_v = max_v;
  // (u, v) box of every face
  std::vector<std::array<double, 4>> box(static_cast<size_t>(nf));
  for (Eigen::Index f = 0; f < nf; ++f) {
    auto& b = box[static_cast<size_t>(f)];
    b = {mesh.V(mesh.F(f, 0), U), mesh.V(mesh.F(f, 0), U), mesh.V(mesh.F(f, 0), V), mesh.V(mesh.F(f, 0), V)};
    for (int c = 1; c < 3; ++c) {
      b[0] = std::min(b[0], mesh.V(mesh.F(f, c), U));
      b[1] = std::max(b[1], mesh.V(mesh.F(f, c), U));
      b[2] = std::min(b[2], mesh.V(mesh.F(f, c), V));
      b[3] = std::max(b[3], mesh.V(mesh.F(f, c), V));
    }
  }
  auto set_cell = [&](double cell) {
    g.cell = cell;
    g.nu = std::max(1, static_cast<int>((max_u - min_u) / g.cell) + 1);
    g.nv = std::max(1, static_cast<int>((max_v - min_v) / g.cell) + 1);
  };
  auto entries = [&] {
    std::int64_t n = 0;
    for (const auto& b : box)
      n += std::int64_t{g.cell_u(b[1]) - g.cell_u(b[0]) + 1} * (g.cell_v(b[3]) - g.cell_v(b[2]) + 1);
    return n;
  };
  // about one face per cell on average, so a ray meets O(1) faces per crossing; coarser while
  // large faces would fill too many cells (bounded memory on any input)
  set_cell(std::max(std::sqrt((max_u - min_u) * (max_v - min_v) / std::max<double>(1.0, static_cast<double>(nf))),
                    extent / 2048.0));
  const std::int64_t budget = 16 * static_cast<std::int64_t>(nf) + 4096;
  while (entries() > budget && g.cell < extent) set_cell(2 * g.cell);
  g.start.assign(static_cast<size_t>(g.nu) * static_cast<size_t>(g.nv) + 1, 0);
  auto for_cells = [&](Eigen::Index f, auto&& visit) {
    const auto& b = box[static_cast<size_t>(f)];
    for (int i = g.cell_u(b[0]); i <= g.cell_u(b[1]); ++i)
      for (int j = g.cell_v(b[2]); j <= g.cell_v(b[3]); ++j)
        visit(static_cast<size_t>(i) * static_cast<size_t>(g.nv) + static_cast<size_t>(j));
  };
  for (Eigen::Index f = 0; f < nf; ++f) for_cells(f, [&](size_t c) { ++g.start[c + 1]; });
  for (size_t c = 1; c < g.start.size(); ++c) g.start[c] += g.start[c - 1];
  g.faces.resize(static_cast<size_t>(g.start.back()));
  std::vector<std::int64_t> fill(g.start.begin(), g.start.end() - 1);
  for (Eigen::Index f = 0; f < nf; ++f)
    for_cells(f, [&](size_t c) { g.faces[static_cast<size_t>(fill[c]++)] = static_cast<int>(f); });
  return g;
}

}  // namespace

std::vector<bool> points_inside_closed_mesh(const Mesh& mesh, const MatX3d& points) {
  mesh_detail::check_indices_and_coordinates(mesh, "points_inside_closed_mesh");
  const Eigen::Index nv = mesh.V.rows();
  std::vector<char> inside(static_cast<size_t>(points.rows()), 0);
  if (mesh.F.rows() == 0 || points.rows() == 0) return {inside.begin(), inside.end()};
  const FaceGrid grid = build_grid(mesh);
  const double max_u = grid.max_u, max_v = grid.max_v;
  const double extent = std::max({max_u - grid.min_u, max_v - grid.min_v, 1e-300});
  // a point this close to a face along its ray is on the surface: not (strictly) inside
  const double surface_tolerance = 1e-12 * std::max(extent, mesh.V.col(X).maxCoeff() - mesh.V.col(X).minCoeff());
  const Snap snap{grid.min_u, grid.min_v, 536870912.0 / extent};  // 2^29
  std::vector<std::int64_t> su(static_cast<size_t>(nv)), sv(static_cast<size_t>(nv));
  for (Eigen::Index i = 0; i < nv; ++i) {
    su[static_cast<size_t>(i)] = snap.u(mesh.V(i, U));
    sv[static_cast<size_t>(i)] = snap.v(mesh.V(i, V));
  }
  cosk::parallel_for(Eigen::Index{0}, points.rows(), [&](Eigen::Index p) {
    const double pu = points(p, U), pv = points(p, V), px = points(p, X);
    if (!(pu >= grid.min_u && pu <= max_u && pv >= grid.min_v && pv <= max_v)) return;
    const size_t c = static_cast<size_t>(grid.cell_u(pu)) * static_cast<size_t>(grid.nv) +
                     static_cast<size_t>(grid.cell_v(pv));
    const std::int64_t qu = snap.u(pu), qv = snap.v(pv);
    int winding = 0;
    bool on_surface = false;
    for (std::int64_t k = grid.start[c]; k < grid.start[c + 1]; ++k) {
      const int f = grid.faces[static_cast<size_t>(k)];
      const auto ia = static_cast<size_t>(mesh.F(f, 0)), ib = static_cast<size_t>(mesh.F(f, 1)),
                 id = static_cast<size_t>(mesh.F(f, 2));
      const int s0 = perturbed_side(su[ib], sv[ib], su[id], sv[id], qu, qv);
      const int s1 = perturbed_side(su[id], sv[id], su[ia], sv[ia], qu, qv);
      const int s2 = perturbed_side(su[ia], sv[ia], su[ib], sv[ib], qu, qv);
      if (s0 == 0 || s0 != s1 || s1 != s2) continue;  // the (perturbed) ray misses the face
      // depth of the crossing, from the barycentric weights of (pu, pv) in the projection
      const auto a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), d = mesh.V.row(mesh.F(f, 2));
      const double w0 = (d(U) - b(U)) * (pv - b(V)) - (d(V) - b(V)) * (pu - b(U));
      const double w1 = (a(U) - d(U)) * (pv - d(V)) - (a(V) - d(V)) * (pu - d(U));
      const double w2 = (b(U) - a(U)) * (pv - a(V)) - (b(V) - a(V)) * (pu - a(U));
      const double sum = w0 + w1 + w2;
      const double depth = sum != 0 ? (w0 * a(X) + w1 * b(X) + w2 * d(X)) / sum
                                    : std::max({a(X), b(X), d(X)});  // a sliver: any of its x
      if (std::abs(depth - px) <= surface_tolerance) on_surface = true;
      if (depth > px) winding += s0;  // +1 where the ray leaves through an outward face
    }
    inside[static_cast<size_t>(p)] = winding > 0 && !on_surface;
  });
  return {inside.begin(), inside.end()};
}

}  // namespace cosk
