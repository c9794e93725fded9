#include <cosk/descriptors/heat_geodesics.h>

#include "descriptors/detail/heat_geodesic_data.h"

#include <cosk/core/errors.h>
#include <cosk/mesh/laplacian.h>
#include <cosk/mesh/topology.h>

#include <cmath>
#include <string>
#include <vector>

namespace cosk {

namespace {

using SpMat = Eigen::SparseMatrix<double>;

void check_mesh(const Mesh& mesh, const std::string& name) {
  const Eigen::Index nv = mesh.V.rows(), nf = mesh.F.rows();
  if (nv == 0 || nf == 0) throw InvalidInput(with_context(name, "empty mesh"));
  if (!mesh.V.allFinite()) throw InvalidInput(with_context(name, "non-finite vertex coordinates"));
  if (mesh.F.minCoeff() < 0 || mesh.F.maxCoeff() >= nv)
    throw InvalidInput(with_context(name, "face index out of range"));
  std::vector<char> used(static_cast<size_t>(nv), 0);
  for (Eigen::Index f = 0; f < nf; ++f)
    for (int c = 0; c < 3; ++c) used[static_cast<size_t>(mesh.F(f, c))] = 1;
  Eigen::Index unused = 0;
  for (char u : used) unused += u ? 0 : 1;
  if (unused > 0)
    throw InvalidInput(with_context(name, std::to_string(unused) + " unused vertices"));
  const int components = component_count(mesh);
  if (components != 1)
    throw InvalidInput(with_context(
        name, std::to_string(components) + " connected components; geodesics need one"));
}

}  // namespace

Eigen::Index HeatGeodesicSolver::vertex_count() const { return data_ ? data_->nv : 0; }
double HeatGeodesicSolver::time_step() const { return data_ ? data_->t : 0.0; }
double HeatGeodesicSolver::mean_edge_length() const { return data_ ? data_->h : 0.0; }

HeatGeodesicSolver precompute_heat_geodesics(const Mesh& mesh, const HeatParams& params) {
  const std::string& name = params.name;
  check_mesh(mesh, name);
  if (!(params.time_factor > 0.0) || !std::isfinite(params.time_factor))
    throw InvalidInput(with_context(name, "heat time_factor must be positive"));

  auto data = std::make_shared<detail::HeatGeodesicData>();
  const Eigen::Index nv = mesh.V.rows(), nf = mesh.F.rows();
  data->nv = nv;
  data->name = name;

  // Mean edge length over face sides (each interior edge counted twice: same mean).
  double edge_sum = 0.0;
  for (Eigen::Index f = 0; f < nf; ++f)
    for (int c = 0; c < 3; ++c)
      edge_sum += (mesh.V.row(mesh.F(f, c)) - mesh.V.row(mesh.F(f, (c + 1) % 3))).norm();
  data->h = edge_sum / static_cast<double>(3 * nf);
  if (!(data->h > 0.0)) throw InvalidInput(with_context(name, "all edges have zero length"));
  data->t = params.time_factor * data->h * data->h;

  // Gradient of the hat functions per face: grad phi_i = (N x e_i) / (2A), e_i the side opposite
  // corner i, counter-clockwise. Degenerate faces get a zero gradient.
  data->F = mesh.F;
  data->grad_basis.setZero(nf, 9);
  data->face_area.resize(nf);
  double total_area = 0.0;
  for (Eigen::Index f = 0; f < nf; ++f) {
    const Vec3 p[3] = {mesh.V.row(mesh.F(f, 0)), mesh.V.row(mesh.F(f, 1)),
                       mesh.V.row(mesh.F(f, 2))};
    const Vec3 cross = (p[1] - p[0]).cross(p[2] - p[0]);
    const double twice_area = cross.norm();
    data->face_area(f) = 0.5 * twice_area;
    total_area += 0.5 * twice_area;
    if (!(twice_area > 0.0)) continue;
    const Vec3 n = cross / twice_area;
    for (int c = 0; c < 3; ++c) {
      const Vec3 g = n.cross(p[(c + 2) % 3] - p[(c + 1) % 3]) / twice_area;
      data->grad_basis.block<1, 3>(f, 3 * c) = g.transpose();
    }
  }
  if (!(total_area > 0.0)) throw InvalidInput(with_context(name, "mesh has zero area"));

  const SpMat L = cotangent_laplacian(mesh);
  const SpMat M = mass_matrix(mesh);
  const SpMat heat_matrix = SpMat(M - data->t * L);
  data->heat.compute(heat_matrix);
  if (data->heat.info() != Eigen::Success)
    throw SolverError(with_context(name, "heat-method factorisation of (M - tL) failed"));

  // Poisson system -L phi = -div X on all vertices but the pinned one (held at 0).
  data->pinned = 0;
  std::vector<Eigen::Triplet<double>> p_triplets;
  p_triplets.reserve(static_cast<size_t>(L.nonZeros()));
  for (Eigen::Index col = 0; col < L.outerSize(); ++col)
    for (SpMat::InnerIterator it(L, col); it; ++it) {
      if (it.row() == data->pinned || it.col() == data->pinned) continue;
      p_triplets.emplace_back(static_cast<int>(it.row() - 1), static_cast<int>(it.col() - 1),
                              -it.value());
    }
  SpMat poisson_matrix(nv - 1, nv - 1);
  poisson_matrix.setFromTriplets(p_triplets.begin(), p_triplets.end());
  if (nv > 1) {
    data->poisson.compute(poisson_matrix);
    if (data->poisson.info() != Eigen::Success)
      throw SolverError(with_context(name, "heat-method factorisation of the Laplacian failed"));
  }

  HeatGeodesicSolver solver;
  solver.data_ = std::move(data);
  return solver;
}

Eigen::VectorXd heat_geodesic_distance(const HeatGeodesicSolver& solver,
                                       std::span<const int> source_vertices) {
  const detail::HeatGeodesicData* d = solver.data();
  if (d == nullptr) throw InvalidInput("heat_geodesic_distance: solver was never precomputed");
  if (source_vertices.empty())
    throw InvalidInput(with_context(d->name, "heat_geodesic_distance: no source vertices"));
  const Eigen::Index nv = d->nv;
  Eigen::VectorXd u0 = Eigen::VectorXd::Zero(nv);
  for (int s : source_vertices) {
    if (s < 0 || s >= nv)
      throw InvalidInput(with_context(d->name, "heat_geodesic_distance: source vertex " +
                                                   std::to_string(s) + " out of range [0, " +
                                                   std::to_string(nv) + ")"));
    u0(s) = 1.0;
  }
  if (nv == 1) return Eigen::VectorXd::Zero(1);

  // 1. Heat flow for time t (one backward Euler step).
  const Eigen::VectorXd u = d->heat.solve(u0);
  // 2. Normalised negative gradient X per face, 3. its integrated divergence at the vertices:
  // div(i) = -sum_f A_f grad phi_i . X_f (so that div(grad phi) = L phi).
  Eigen::VectorXd div = Eigen::VectorXd::Zero(nv);
  const Eigen::Index nf = d->F.rows();
  for (Eigen::Index f = 0; f < nf; ++f) {
    const int i0 = d->F(f, 0), i1 = d->F(f, 1), i2 = d->F(f, 2);
    const auto b = d->grad_basis.row(f);
    const Vec3 g = u(i0) * b.segment<3>(0).transpose() + u(i1) * b.segment<3>(3).transpose() +
                   u(i2) * b.segment<3>(6).transpose();
    const double norm = g.norm();
    if (!(norm > 0.0) || !std::isfinite(norm)) continue;
    const Vec3 X = -g / norm;
    const double a = d->face_area(f);
    div(i0) -= a * b.segment<3>(0).dot(X.transpose());
    div(i1) -= a * b.segment<3>(3).dot(X.transpose());
    div(i2) -= a * b.segment<3>(6).dot(X.transpose());
  }
  // 4. Poisson problem L phi = div X, vertex `pinned` held at 0.
  Eigen::VectorXd rhs(nv - 1);
  for (Eigen::Index v = 0, r = 0; v < nv; ++v)
    if (v != d->pinned) rhs(r++) = -div(v);
  const Eigen::VectorXd reduced = d->poisson.solve(rhs);
  Eigen::VectorXd phi(nv);
  for (Eigen::Index v = 0, r = 0; v < nv; ++v) phi(v) = v == d->pinned ? 0.0 : reduced(r++);
  if (!phi.allFinite())
    throw SolverError(with_context(d->name, "heat-method solve produced non-finite distances"));

  // Shift so the sources are at 0 (their mean), clamp the small negative dips around them.
  double shift = 0.0;
  for (int s : source_vertices) shift += phi(s);
  shift /= static_cast<double>(source_vertices.size());
  phi = (phi.array() - shift).cwiseMax(0.0);
  for (int s : source_vertices) phi(s) = 0.0;
  return phi;
}

}  // namespace cosk
