#include <cosk/skeleton/extract_skeleton_mcf.h>

#include <cosk/core/errors.h>
#include <cosk/mesh/measures.h>
#include <cosk/mesh/points_inside_closed_mesh.h>

#include <cosk/skeleton/collapse_to_graph.h>

#include "skeleton/detail/move_nodes_inside.h"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <nanoflann.hpp>
#include <cosk/core/parallel_for.h>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace cosk {
namespace {

struct MeshTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  VertexAttributes(OpenMesh::Attributes::Status);
  EdgeAttributes(OpenMesh::Attributes::Status);
  HalfedgeAttributes(OpenMesh::Attributes::Status);
  FaceAttributes(OpenMesh::Attributes::Status);
};
using OMesh = OpenMesh::TriMesh_ArrayKernelT<MeshTraits>;
using VH = OMesh::VertexHandle;
using HH = OMesh::HalfedgeHandle;
using EH = OMesh::EdgeHandle;
using FH = OMesh::FaceHandle;

Vec3 to_eigen(const OpenMesh::Vec3d& p) { return {p[0], p[1], p[2]}; }
OpenMesh::Vec3d to_om(const Vec3& p) { return {p.x(), p.y(), p.z()}; }

// ---- medial points: shrinking balls (Ma, Bae, Kobbelt 2012) --------------------------------

struct PointCloud {
  const MatX3d* P;
  size_t kdtree_get_point_count() const { return static_cast<size_t>(P->rows()); }
  double kdtree_get_pt(size_t i, size_t d) const {
    return (*P)(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(d));
  }
  template <class B>
  bool kdtree_get_bbox(B&) const {
    return false;
  }
};
using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointCloud>,
                                                   PointCloud, 3, size_t>;

/// Medial point of every vertex of `mesh` (unit-diagonal coordinates). `ok(i)` false where the
/// ball could not be shrunk (the vertex then gets no medial attraction).
MatX3d shrinking_ball_poles(const Mesh& mesh, double separation_angle, std::vector<char>& ok) {
  const Eigen::Index nv = mesh.V.rows(), nf = mesh.F.rows();
  const MatX3d fn = face_normals(mesh);
  const Eigen::VectorXd fa = face_areas(mesh);
  MatX3d vn = MatX3d::Zero(nv, 3);
  for (Eigen::Index f = 0; f < nf; ++f)
    for (int c = 0; c < 3; ++c) vn.row(mesh.F(f, c)) += fa(f) * fn.row(f);
  // samples: the vertices with their area-weighted normals
  MatX3d S = mesh.V, SN = vn;
  for (Eigen::Index i = 0; i < S.rows(); ++i) {
    const double l = SN.row(i).norm();
    if (l > 0) SN.row(i) /= l;
  }
  PointCloud cloud{&S};
  KdTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  tree.buildIndex();

  MatX3d poles(nv, 3);
  ok.assign(static_cast<size_t>(nv), 0);
  constexpr double initial_radius = 0.5;  // no medial ball is wider than half the diagonal
  const double cos_separation = std::cos(separation_angle * std::numbers::pi / 180.0);
  cosk::parallel_for(Eigen::Index{0}, nv, [&](Eigen::Index i) {
    const Vec3 p = S.row(i);
    const Vec3 n = SN.row(i);
    poles.row(i) = p;
    if (n.squaredNorm() == 0) return;
    double r = initial_radius;
    Vec3 c = p - r * n;
    bool converged = false;
    for (int it = 0; it < 64; ++it) {
      std::array<size_t, 2> idx{};
      std::array<double, 2> d2{};
      const double q[3] = {c.x(), c.y(), c.z()};
      const size_t found = tree.knnSearch(q, 2, idx.data(), d2.data());
      // nearest sample other than p itself (or a copy of p)
      size_t k = 0;
      while (k < found && (S.row(static_cast<Eigen::Index>(idx[k])).transpose() - p).squaredNorm() <
                              1e-24)
        ++k;
      if (k == found) {
        converged = true;
        break;
      }
      const Vec3 s = S.row(static_cast<Eigen::Index>(idx[k]));
      if (std::sqrt(d2[k]) >= r * (1.0 - 1e-9)) {
        converged = true;
        break;
      }
      const Vec3 ps = p - s;
      const double denom = 2.0 * n.dot(ps);
      if (denom <= 0) break;
      const double r_new = ps.squaredNorm() / denom;
      if (!(r_new < r)) {
        converged = true;
        break;
      }
      // denoising (Ma et al. 2012): a sample that sees p under a small angle from the new
      // centre is surface noise next to p; keep the current ball
      const Vec3 c_new = p - r_new * n;
      const double cos_sep = (p - c_new).dot(s - c_new) / (r_new * r_new);
      if (cos_sep > cos_separation && r < initial_radius) {
        converged = true;
        break;
      }
      r = r_new;
      c = c_new;
    }
    if (converged && r < initial_radius) {
      poles.row(i) = c;
      ok[static_cast<size_t>(i)] = 1;
    }
  });
  return poles;
}

// ---- the flow state ------------------------------------------------------------------------

struct Flow {
  OMesh m;
  std::vector<char> fixed;     // per OpenMesh vertex index
  std::vector<char> has_pole;  // medial attraction on (original vertices with a pole)
  std::vector<Vec3> pole;
  std::vector<int> parent;     // vertex this one collapsed into (itself while alive)
};

double triangle_area(const OMesh& m, FH f) {
  auto h = m.halfedge_handle(f);
  const Vec3 a = to_eigen(m.point(m.from_vertex_handle(h)));
  const Vec3 b = to_eigen(m.point(m.to_vertex_handle(h)));
  const Vec3 c = to_eigen(m.point(m.to_vertex_handle(m.next_halfedge_handle(h))));
  return 0.5 * (b - a).cross(c - a).norm();
}

double total_area(const OMesh& m) {
  double a = 0;
  for (auto f : m.faces()) a += triangle_area(m, f);
  return a;
}

/// The live vertices and faces of `m` as compact arrays; `compact` maps OpenMesh vertex indices
/// to rows of V (-1 for deleted vertices).
Mesh compact_mesh(const OMesh& m, std::vector<int>& compact) {
  compact.assign(m.n_vertices(), -1);
  int count = 0;
  for (auto v : m.vertices()) compact[static_cast<size_t>(v.idx())] = count++;
  Mesh out;
  out.V.resize(count, 3);
  for (auto v : m.vertices()) out.V.row(compact[static_cast<size_t>(v.idx())]) = to_eigen(m.point(v)).transpose();
  out.F.resize(static_cast<Eigen::Index>(m.n_faces()), 3);
  Eigen::Index nf = 0;
  for (auto f : m.faces()) {
    int k = 0;
    for (auto v : m.fv_range(f)) out.F(nf, k++) = compact[static_cast<size_t>(v.idx())];
    ++nf;
  }
  out.F.conservativeResize(nf, 3);
  return out;
}

/// Which free vertices are attracted to their medial point: original vertices whose medial point
/// is still strictly inside the current (contracted) surface, as in CGAL. Once a region has thinned
/// onto its medial sheet the points of the sheet are no longer inside it; releasing them lets the
/// flow collapse the sheet to a curve instead of holding it open (on FourLeg 381: 12 iterations
/// instead of 53, the same count as CGAL's).
std::vector<char> attracted_vertices(const Flow& s, const std::vector<int>& free_vertices) {
  std::vector<char> attracted(free_vertices.size(), 0);
  std::vector<int> candidates;
  for (size_t i = 0; i < free_vertices.size(); ++i)
    if (s.has_pole[static_cast<size_t>(free_vertices[i])]) candidates.push_back(static_cast<int>(i));
  if (candidates.empty()) return attracted;
  std::vector<int> compact;
  const Mesh current = compact_mesh(s.m, compact);
  MatX3d poles(static_cast<Eigen::Index>(candidates.size()), 3);
  for (size_t k = 0; k < candidates.size(); ++k)
    poles.row(static_cast<Eigen::Index>(k)) =
        s.pole[static_cast<size_t>(free_vertices[static_cast<size_t>(candidates[k])])].transpose();
  const std::vector<bool> inside = points_inside_closed_mesh(current, poles);
  for (size_t k = 0; k < candidates.size(); ++k)
    attracted[static_cast<size_t>(candidates[k])] = inside[k] ? 1 : 0;
  return attracted;
}

/// One implicit contraction step.
void contract_geometry(Flow& s, const McfParams& p) {
  OMesh& m = s.m;
  const int nv_all = static_cast<int>(m.n_vertices());
  std::vector<int> free_id(static_cast<size_t>(nv_all), -1);
  std::vector<int> free_vertices;
  for (auto v : m.vertices())
    if (!s.fixed[static_cast<size_t>(v.idx())]) {
      free_id[static_cast<size_t>(v.idx())] = static_cast<int>(free_vertices.size());
      free_vertices.push_back(v.idx());
    }
  const int n = static_cast<int>(free_vertices.size());
  if (n == 0) return;

  // cotangent of the angle opposite every halfedge, computed per face independently
  std::vector<double> cot(m.n_halfedges(), 0.0);
  const int nf_all = static_cast<int>(m.n_faces());
  cosk::parallel_for(0, nf_all, [&](int fi) {
    const FH f(fi);
    if (m.status(f).deleted()) return;
    HH h = m.halfedge_handle(f);
    for (int k = 0; k < 3; ++k, h = m.next_halfedge_handle(h)) {
      const Vec3 a = to_eigen(m.point(m.from_vertex_handle(h)));
      const Vec3 b = to_eigen(m.point(m.to_vertex_handle(h)));
      const Vec3 o = to_eigen(m.point(m.to_vertex_handle(m.next_halfedge_handle(h))));
      const Vec3 u = a - o, w = b - o;
      const double lu = u.norm(), lw = w.norm();
      double c = 0;  // degenerate corner: no weight
      if (lu > 0 && lw > 0) {
        const double cs = std::clamp(u.dot(w) / (lu * lw), -p.max_cosine, p.max_cosine);
        c = std::max(0.0, cs / std::sqrt(1.0 - cs * cs));  // clamped, non-negative (as CGAL)
      }
      cot[static_cast<size_t>(h.idx())] = c;
    }
  });

  // rows of L for free vertices: weights w_ij = cot a + cot b (CGAL's convention)
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(static_cast<size_t>(n) * 8);
  MatX3d lfc = MatX3d::Zero(n, 3);
  for (int i = 0; i < n; ++i) {
    const VH v(free_vertices[static_cast<size_t>(i)]);
    double diag = 0;
    for (auto h : m.voh_range(v)) {
      const double w = cot[static_cast<size_t>(h.idx())] +
                       cot[static_cast<size_t>(m.opposite_halfedge_handle(h).idx())];
      const VH u = m.to_vertex_handle(h);
      const int j = free_id[static_cast<size_t>(u.idx())];
      if (j >= 0)
        trip.emplace_back(i, j, w);
      else
        lfc.row(i) += w * to_eigen(m.point(u)).transpose();
      diag -= w;
    }
    trip.emplace_back(i, i, diag);
  }
  // Quasi-definite augmented system [[-I, L], [L^T, D]] [y; x] = [-L_fc x_c; D b]: the same
  // solution as the normal equations (L^T L + D) x = D b - L^T L_fc x_c, with the 1-ring
  // sparsity of L instead of the 2-ring of L^T L (far less fill in the factorisation); a
  // quasi-definite matrix has an LDL^T factorisation under any symmetric ordering.
  const double wh2 = p.omega_h * p.omega_h, wp2 = p.omega_p * p.omega_p;
  const std::vector<char> attracted =
      p.medially_centred ? attracted_vertices(s, free_vertices) : std::vector<char>(free_vertices.size(), 0);
  std::vector<Eigen::Triplet<double>> big;
  big.reserve(2 * trip.size() + 2 * static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) big.emplace_back(i, i, -1.0);
  for (const auto& t : trip) {
    big.emplace_back(t.row(), n + t.col(), t.value());  // L
    big.emplace_back(n + t.col(), t.row(), t.value());  // L^T
  }
  Eigen::MatrixXd B(2 * n, 3);
  B.topRows(n) = -lfc;
  for (int i = 0; i < n; ++i) {
    const int vi = free_vertices[static_cast<size_t>(i)];
    double d = wh2;
    Vec3 b = wh2 * to_eigen(m.point(VH(vi)));
    if (attracted[static_cast<size_t>(i)]) {
      d += wp2;
      b += wp2 * s.pole[static_cast<size_t>(vi)];
    }
    big.emplace_back(n + i, n + i, d);
    B.row(n + i) = b.transpose();
  }
  Eigen::SparseMatrix<double> K(2 * n, 2 * n);
  K.setFromTriplets(big.begin(), big.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(K);
  if (solver.info() != Eigen::Success)
    throw SolverError(with_context(p.name, "mean curvature flow: factorisation failed"));
  const Eigen::MatrixXd Y = solver.solve(B);
  if (solver.info() != Eigen::Success || !Y.allFinite())
    throw SolverError(with_context(p.name, "mean curvature flow: solve failed"));
  const auto X = Y.bottomRows(n);
  for (int i = 0; i < n; ++i)
    m.set_point(VH(free_vertices[static_cast<size_t>(i)]), {X(i, 0), X(i, 1), X(i, 2)});
}

bool should_collapse(const Flow& s, EH e, double min_len) {
  const OMesh& m = s.m;
  const HH h = m.halfedge_handle(e, 0);
  const VH a = m.from_vertex_handle(h), b = m.to_vertex_handle(h);
  if (s.fixed[static_cast<size_t>(a.idx())] && s.fixed[static_cast<size_t>(b.idx())]) return false;
  return (m.point(a) - m.point(b)).sqrnorm() < min_len * min_len;
}

/// Median length of the edges of `m` (no edge deleted yet).
double median_edge_length(const OMesh& m) {
  std::vector<double> length;
  length.reserve(m.n_edges());
  for (auto e : m.edges()) {
    const HH h = m.halfedge_handle(e, 0);
    length.push_back((m.point(m.from_vertex_handle(h)) - m.point(m.to_vertex_handle(h))).norm());
  }
  if (length.empty()) return 0.0;
  const auto mid = length.begin() + static_cast<std::ptrdiff_t>(length.size() / 2);
  std::nth_element(length.begin(), mid, length.end());
  return *mid;
}

/// Collapses short edges to their midpoint, in index order, until none is collapsible.
int collapse_short_edges(Flow& s, double min_len) {
  OMesh& m = s.m;
  int total = 0;
  size_t alive = 0;
  for (auto v : m.vertices()) alive += v.is_valid() ? 1 : 0;
  for (;;) {
    int count = 0;
    const int ne = static_cast<int>(m.n_edges());
    for (int ei = 0; ei < ne; ++ei) {
      const EH e(ei);
      if (m.status(e).deleted() || !should_collapse(s, e, min_len)) continue;
      if (alive <= 4) return total + count;
      HH h = m.halfedge_handle(e, 0);
      if (!m.is_collapse_ok(h)) {
        h = m.halfedge_handle(e, 1);
        if (!m.is_collapse_ok(h)) continue;
      }
      const VH gone = m.from_vertex_handle(h), kept = m.to_vertex_handle(h);
      const auto gi = static_cast<size_t>(gone.idx()), ki = static_cast<size_t>(kept.idx());
      const OpenMesh::Vec3d mid = 0.5 * (m.point(gone) + m.point(kept));
      m.set_point(kept, mid);
      if (s.fixed[gi]) s.fixed[ki] = 1;
      // the kept vertex keeps whichever medial point is nearer to it (CGAL's update_pole)
      if (s.has_pole[gi] || s.has_pole[ki]) {
        const Vec3 pk = to_eigen(mid);
        if (!s.has_pole[ki] ||
            (s.has_pole[gi] && (s.pole[gi] - pk).squaredNorm() < (s.pole[ki] - pk).squaredNorm())) {
          s.pole[ki] = s.pole[gi];
          s.has_pole[ki] = 1;
        }
      }
      s.parent[gi] = kept.idx();
      m.collapse(h);
      --alive;
      ++count;
    }
    total += count;
    if (count == 0) return total;
  }
}

/// Splits edges whose two opposite angles exceed the threshold (CGAL's split_flat_triangles).
int split_flat_triangles(Flow& s, double alpha, int max_passes) {
  OMesh& m = s.m;
  const double cos_alpha = std::cos(alpha);
  int total = 0;
  for (int pass = 0; pass < max_passes; ++pass) {
    // cosine of the angle opposite halfedge h (2: no angle, never split)
    auto opposite_cos = [&](HH h) {
      if (m.is_boundary(h)) return 2.0;
      const Vec3 a = to_eigen(m.point(m.from_vertex_handle(h)));
      const Vec3 b = to_eigen(m.point(m.to_vertex_handle(h)));
      const Vec3 o = to_eigen(m.point(m.to_vertex_handle(m.next_halfedge_handle(h))));
      const double la = (a - o).squaredNorm(), lb = (b - o).squaredNorm();
      if (la < 1e-14 || lb < 1e-14 || (a - b).squaredNorm() < 1e-14) return 2.0;
      return (a - o).dot(b - o) / std::sqrt(la * lb);
    };
    struct Split {
      EH e;
      double t;  // distance along the edge from its first vertex
    };
    std::vector<Split> todo;
    for (auto e : m.edges()) {
      const HH h0 = m.halfedge_handle(e, 0), h1 = m.halfedge_handle(e, 1);
      const double c0 = opposite_cos(h0);
      if (c0 > cos_alpha) continue;
      const double c1 = opposite_cos(h1);
      if (c1 > cos_alpha) continue;
      const HH hk = c0 < c1 ? h0 : h1;  // the larger angle
      const Vec3 ps = to_eigen(m.point(m.from_vertex_handle(h0)));
      const Vec3 pt = to_eigen(m.point(m.to_vertex_handle(h0)));
      const Vec3 pk = to_eigen(m.point(m.to_vertex_handle(m.next_halfedge_handle(hk))));
      const Vec3 dir = (pt - ps).normalized();
      todo.push_back({e, dir.dot(pk - ps)});
    }
    if (todo.empty()) break;
    for (const auto& sp : todo) {
      const HH h0 = m.halfedge_handle(sp.e, 0);
      const VH vs = m.from_vertex_handle(h0), vt = m.to_vertex_handle(h0);
      const Vec3 ps = to_eigen(m.point(vs)), pt = to_eigen(m.point(vt));
      const Vec3 pn = ps + sp.t * (pt - ps).normalized();
      const Vec3 pole_s = s.pole[static_cast<size_t>(vs.idx())];
      const Vec3 pole_t = s.pole[static_cast<size_t>(vt.idx())];
      const Vec3 d = pole_t - pole_s;
      const Vec3 pole_n = d.squaredNorm() > 0 ? Vec3(pole_s + sp.t * d.normalized()) : pole_s;
      const VH vn = m.split(sp.e, to_om(pn));
      const auto ni = static_cast<size_t>(vn.idx());
      s.fixed.resize(ni + 1, 0);
      s.has_pole.resize(ni + 1, 0);  // split vertices get no medial attraction (as CGAL)
      s.pole.resize(ni + 1, Vec3::Zero());
      s.parent.resize(ni + 1, -1);
      s.fixed[ni] = 0;
      s.has_pole[ni] = 0;
      s.pole[ni] = pole_n;
      s.parent[ni] = vn.idx();
      ++total;
    }
  }
  return total;
}

/// A vertex is degenerate when the mesh within `radius` of it is not a disk (Euler char != 1).
bool is_degenerate(const OMesh& m, VH root, double radius) {
  std::vector<int> disk{root.idx()};
  const auto root_p = m.point(root);
  const double r2 = radius * radius;
  for (size_t q = 0; q < disk.size(); ++q) {
    for (auto u : m.vv_range(VH(disk[q]))) {
      if (std::find(disk.begin(), disk.end(), u.idx()) != disk.end()) continue;
      if ((m.point(u) - root_p).sqrnorm() < r2) disk.push_back(u.idx());
      if (disk.size() > 4096) return false;  // a huge disk is no collapsed line
    }
  }
  std::sort(disk.begin(), disk.end());
  auto in = [&](VH v) { return std::binary_search(disk.begin(), disk.end(), v.idx()); };
  long edges = 0, faces = 0;
  for (int vi : disk) {
    for (auto h : m.voh_range(VH(vi))) {
      const VH u = m.to_vertex_handle(h);
      if (u.idx() > vi && in(u)) ++edges;
      const FH f = m.face_handle(h);
      if (!f.is_valid()) continue;
      // count each face once: at its smallest vertex
      const VH b = m.to_vertex_handle(h), c = m.to_vertex_handle(m.next_halfedge_handle(h));
      if (vi < b.idx() && vi < c.idx() && in(b) && in(c)) ++faces;
    }
  }
  return static_cast<long>(disk.size()) - edges + faces != 1;
}

int detect_degeneracies(Flow& s, double radius) {
  const OMesh& m = s.m;
  const int nv = static_cast<int>(m.n_vertices());
  std::vector<char> now(static_cast<size_t>(nv), 0);
  cosk::parallel_for(0, nv, [&](int vi) {
    const VH v(vi);
    if (m.status(v).deleted() || s.fixed[static_cast<size_t>(vi)]) return;
    now[static_cast<size_t>(vi)] = is_degenerate(m, v, radius) ? 1 : 0;
  });
  int count = 0;
  for (int vi = 0; vi < nv; ++vi)
    if (now[static_cast<size_t>(vi)]) {
      s.fixed[static_cast<size_t>(vi)] = 1;
      ++count;
    }
  return count;
}

/// Moves the nodes of `sk` that lie outside `shape` inside, where it can: toward the mean medial
/// point of the node's original vertices, then toward their centroid (the first candidate inside
/// wins, nearest to the node first). On coarse meshes a thin limb's contracted curve can leave
/// the shape at a bend (FourLeg 386: 22 % of the nodes outside, CGAL's 24 %). `has_pole` flags
/// the vertices whose medial point in `poles` is valid.
void move_nodes_inside(Skeleton& sk, const Mesh& shape, const MatX3d& poles, const std::vector<char>& has_pole) {
  const Eigen::Index nn = sk.nodes.rows();
  Eigen::VectorXd pole_count, count;
  const MatX3d pole_mean = skeleton_detail::mean_per_node(sk.vertex_to_node, poles, nn, has_pole, pole_count);
  const MatX3d centroid = skeleton_detail::mean_per_node(sk.vertex_to_node, shape.V, nn, {}, count);
  constexpr int steps = 4;
  skeleton_detail::move_outside_nodes_inside(
      sk.nodes, shape, [&](Eigen::Index n, const Vec3& node, std::vector<Vec3>& out) {
        if (pole_count(n) > 0) skeleton_detail::append_toward(out, node, pole_mean.row(n).transpose(), steps);
        if (count(n) > 0) skeleton_detail::append_toward(out, node, centroid.row(n).transpose(), steps);
      });
}

void check_input(const Mesh& mesh, const McfParams& p) {
  if (mesh.V.rows() < 4 || mesh.F.rows() < 4)
    throw InvalidInput(with_context(p.name, "skeleton (mcf): mesh has fewer than 4 vertices/faces"));
  if (!mesh.V.allFinite())
    throw InvalidInput(with_context(p.name, "skeleton (mcf): non-finite vertex coordinates"));
  if (mesh.F.minCoeff() < 0 || mesh.F.maxCoeff() >= mesh.V.rows())
    throw InvalidInput(with_context(p.name, "skeleton (mcf): face index out of range"));
  if (!(p.omega_h > 0) || !(p.omega_p >= 0) || !(p.min_edge_length > 0) ||
      !(p.min_edge_length < 1) || !(p.max_triangle_angle > 60 && p.max_triangle_angle < 180) ||
      !(p.area_variation >= 0) || p.max_iterations < 1 || !(p.max_cosine > 0 && p.max_cosine < 1) ||
      p.degeneracy_delay < 0)
    throw InvalidInput(with_context(p.name, "skeleton (mcf): parameter out of range"));
}

}  // namespace

Skeleton extract_skeleton_mcf(const Mesh& mesh, const McfParams& p) {
  check_input(mesh, p);
  // normalise to unit bounding-box diagonal around the box centre
  const Eigen::AlignedBox3d box = bounding_box(mesh);
  const double diag = box.diagonal().norm();
  if (!(diag > 0)) throw InvalidInput(with_context(p.name, "skeleton (mcf): zero-size mesh"));
  const Vec3 centre = box.center();
  Mesh unit{(mesh.V.rowwise() - centre.transpose()) / diag, mesh.F};

  Flow s;
  const auto nv = static_cast<size_t>(unit.V.rows());
  s.m.reserve(nv, 3 * nv, static_cast<size_t>(unit.F.rows()));
  for (Eigen::Index i = 0; i < unit.V.rows(); ++i) s.m.add_vertex(to_om(unit.V.row(i)));
  for (Eigen::Index f = 0; f < unit.F.rows(); ++f) {
    const FH fh = s.m.add_face(VH(unit.F(f, 0)), VH(unit.F(f, 1)), VH(unit.F(f, 2)));
    if (!fh.is_valid())
      throw InvalidInput(with_context(p.name, "skeleton (mcf): face " + std::to_string(f) +
                                                  " is non-manifold or duplicated"));
  }
  for (auto h : s.m.halfedges())
    if (s.m.is_boundary(h))
      throw InvalidInput(with_context(p.name, "skeleton (mcf): open mesh (boundary edges)"));
  for (auto v : s.m.vertices())
    if (s.m.is_isolated(v))
      throw InvalidInput(with_context(p.name, "skeleton (mcf): unused vertex " +
                                                  std::to_string(v.idx())));

  s.fixed.assign(nv, 0);
  s.parent.resize(nv);
  for (size_t i = 0; i < nv; ++i) s.parent[i] = static_cast<int>(i);
  s.pole.assign(nv, Vec3::Zero());
  s.has_pole.assign(nv, 0);
  // medial points: for the attraction, and (when the flow is not medially centred too) for
  // moving nodes that ended outside the shape back in
  std::vector<char> original_has_pole;
  MatX3d original_poles;
  if ((p.medially_centred && p.omega_p > 0) || p.keep_nodes_inside)
    original_poles = shrinking_ball_poles(unit, p.separation_angle, original_has_pole);
  if (p.medially_centred && p.omega_p > 0) {
    s.has_pole = original_has_pole;
    for (size_t i = 0; i < nv; ++i) s.pole[i] = original_poles.row(static_cast<Eigen::Index>(i));
  }

  const double alpha = p.max_triangle_angle * std::numbers::pi / 180.0;
  const double original_area = total_area(s.m);
  if (!(original_area > 0))
    throw InvalidInput(with_context(p.name, "skeleton (mcf): mesh has zero area"));
  double last_area = 0;
  // An input within a factor of two of the working resolution (median edge below twice
  // min_edge_length: the first steps take most of its edges below it) is coarsened to it before
  // the first step, and the degeneracy test waits `degeneracy_delay` steps (see McfParams).
  // Coarser inputs (every Princeton mesh: median 2.3-10 x min_edge_length) take CGAL's path.
  const bool fine_input = median_edge_length(s.m) < 2.0 * p.min_edge_length;
  if (fine_input) collapse_short_edges(s, p.min_edge_length);
  const int delay = fine_input ? p.degeneracy_delay : 0;
  for (int it = 0; it < p.max_iterations; ++it) {
    contract_geometry(s, p);
    collapse_short_edges(s, p.min_edge_length);
    split_flat_triangles(s, alpha, 10);
    if (it >= delay) detect_degeneracies(s, p.min_edge_length);
    const double area = total_area(s.m);
    if (!std::isfinite(area))
      throw SolverError(with_context(p.name, "mean curvature flow diverged"));
    if (std::abs(last_area - area) / original_area < p.area_variation) break;
    last_area = area;
  }

  // contracted mesh -> compact arrays -> 1-D graph
  std::vector<int> compact;
  const Mesh contracted = compact_mesh(s.m, compact);
  const Skeleton g = collapse_to_graph(contracted, {.name = p.name});
  if (g.nodes.rows() < 2 || g.edges.rows() < 1)
    throw SolverError(with_context(p.name, "mean curvature flow: skeleton degenerated to a point"));

  Skeleton sk;
  sk.nodes = g.nodes;
  sk.edges = g.edges;
  sk.vertex_to_node.resize(static_cast<Eigen::Index>(nv));
  for (size_t i = 0; i < nv; ++i) {
    int r = static_cast<int>(i);
    while (s.parent[static_cast<size_t>(r)] != r) r = s.parent[static_cast<size_t>(r)];
    sk.vertex_to_node(static_cast<Eigen::Index>(i)) = g.vertex_to_node(compact[static_cast<size_t>(r)]);
  }
  if (p.keep_nodes_inside) move_nodes_inside(sk, unit, original_poles, original_has_pole);
  sk.nodes = (sk.nodes * diag).rowwise() + centre.transpose();
  return sk;
}

}  // namespace cosk
