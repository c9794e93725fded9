#include <cosk/skeleton/extract_skeleton_contraction.h>

#include <cosk/core/errors.h>
#include <cosk/mesh/laplacian.h>
#include <cosk/mesh/measures.h>
#include <cosk/skeleton/collapse_to_graph.h>

#include "skeleton/detail/move_nodes_inside.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace cosk {
namespace {

void check_params(const ContractionParams& p) {
  const auto fail = [&](const std::string& what) {
    throw InvalidInput(with_context(p.name, "extract_skeleton_contraction: " + what));
  };
  if (!(p.laplacian_weight > 0)) fail("laplacian_weight must be > 0");
  if (!(p.laplacian_scale >= 1)) fail("laplacian_scale must be >= 1");
  if (!(p.max_laplacian_weight > 0)) fail("max_laplacian_weight must be > 0");
  if (!(p.attraction_weight > 0)) fail("attraction_weight must be > 0");
  if (!(p.max_attraction_weight >= p.attraction_weight))
    fail("max_attraction_weight must be >= attraction_weight");
  if (!(p.area_ratio_stop >= 0)) fail("area_ratio_stop must be >= 0");
  if (p.max_iterations < 0) fail("max_iterations must be >= 0");
  if (!(p.cotangent_clamp > 0)) fail("cotangent_clamp must be > 0");
}

void check_mesh(const Mesh& mesh, const std::string& name) {
  const auto fail = [&](const std::string& what) {
    throw InvalidInput(with_context(name, "extract_skeleton_contraction: " + what));
  };
  if (mesh.V.rows() == 0 || mesh.F.rows() == 0) fail("empty mesh");
  if (!mesh.V.allFinite()) fail("non-finite vertex positions");
  if (mesh.F.minCoeff() < 0 || mesh.F.maxCoeff() >= mesh.V.rows())
    fail("face vertex index out of range");
}

/// Removes leaf branches whose leaf lies inside the (enlarged) maximal ball of their junction:
/// closer to the junction than `ball_factor` times the junction's distance to the nearest
/// surface vertex. Such branches are contraction noise (forked caps), not shape features.
/// Shortest branches go first; a junction never drops below degree 2, so connectivity and
/// cycles are unchanged.
Skeleton prune_spurs(const Skeleton& in, const MatX3d& surface, double ball_factor) {
  Skeleton s = in;
  for (int round = 0; round < 8; ++round) {
    const auto n = static_cast<int>(s.nodes.rows());
    std::vector<std::vector<int>> adj(static_cast<size_t>(n));
    for (Eigen::Index e = 0; e < s.edges.rows(); ++e) {
      adj[s.edges(e, 0)].push_back(s.edges(e, 1));
      adj[s.edges(e, 1)].push_back(s.edges(e, 0));
    }
    struct Spur {
      double length;
      int leaf, junction;
      std::vector<int> path;  // leaf .. last node before the junction
    };
    std::vector<Spur> spurs;
    for (int leaf = 0; leaf < n; ++leaf) {
      if (adj[leaf].size() != 1) continue;
      Spur sp{0.0, leaf, -1, {leaf}};
      int prev = leaf, cur = adj[leaf][0];
      sp.length = (s.nodes.row(cur) - s.nodes.row(prev)).norm();
      while (adj[cur].size() == 2) {
        sp.path.push_back(cur);
        const int next = adj[cur][0] == prev ? adj[cur][1] : adj[cur][0];
        sp.length += (s.nodes.row(next) - s.nodes.row(cur)).norm();
        prev = cur;
        cur = next;
      }
      if (adj[cur].size() < 3) continue;  // the whole graph is a path
      sp.junction = cur;
      spurs.push_back(std::move(sp));
    }
    std::sort(spurs.begin(), spurs.end(), [](const Spur& a, const Spur& b) {
      return a.length != b.length ? a.length < b.length : a.leaf < b.leaf;
    });
    std::vector<int> degree(static_cast<size_t>(n));
    for (int v = 0; v < n; ++v) degree[v] = static_cast<int>(adj[v].size());
    std::vector<int> merged_into(static_cast<size_t>(n), -1);
    bool changed = false;
    for (const Spur& sp : spurs) {
      if (degree[sp.junction] < 3) continue;
      const double radius =
          std::sqrt((surface.rowwise() - s.nodes.row(sp.junction)).rowwise().squaredNorm().minCoeff());
      const double reach = (s.nodes.row(sp.leaf) - s.nodes.row(sp.junction)).norm();
      if (!(reach < ball_factor * radius)) continue;
      for (int v : sp.path) merged_into[v] = sp.junction;
      --degree[sp.junction];
      changed = true;
    }
    if (!changed) break;
    std::vector<int> new_index(static_cast<size_t>(n), -1);
    int kept = 0;
    for (int v = 0; v < n; ++v)
      if (merged_into[v] < 0) new_index[v] = kept++;
    Skeleton next;
    next.nodes.resize(kept, 3);
    for (int v = 0; v < n; ++v)
      if (new_index[v] >= 0) next.nodes.row(new_index[v]) = s.nodes.row(v);
    std::vector<std::array<int, 2>> edges;
    for (Eigen::Index e = 0; e < s.edges.rows(); ++e) {
      const int a = new_index[s.edges(e, 0)], b = new_index[s.edges(e, 1)];
      if (a >= 0 && b >= 0) edges.push_back({a, b});
    }
    next.edges.resize(static_cast<Eigen::Index>(edges.size()), 2);
    for (size_t e = 0; e < edges.size(); ++e)
      next.edges.row(static_cast<Eigen::Index>(e)) << edges[e][0], edges[e][1];
    next.vertex_to_node.resize(s.vertex_to_node.size());
    for (Eigen::Index v = 0; v < s.vertex_to_node.size(); ++v) {
      const int node = s.vertex_to_node(v);
      next.vertex_to_node(v) = new_index[merged_into[node] >= 0 ? merged_into[node] : node];
    }
    s = std::move(next);
  }
  return s;
}

/// Splits long skeleton edges so the graph has about `wanted` nodes, each new node owning the
/// vertices (mapped to the edge's end nodes) whose contracted positions project onto its part
/// of the edge. Nodes without vertices are never created, so every node stays used; the
/// refinement then centres the new nodes in their own mesh regions instead of leaving them on
/// the chord. Topology is unchanged (edges are only subdivided).
Skeleton densify(const Skeleton& in, const MatX3d& contracted, int wanted) {
  const auto nn = static_cast<int>(in.nodes.rows());
  const auto ne = static_cast<int>(in.edges.rows());
  double total = 0;
  for (int e = 0; e < ne; ++e)
    total += (in.nodes.row(in.edges(e, 1)) - in.nodes.row(in.edges(e, 0))).norm();
  if (ne == 0 || wanted <= nn || !(total > 0)) return in;
  const double spacing = total / wanted;
  std::vector<std::vector<int>> incident(static_cast<size_t>(nn));
  for (int e = 0; e < ne; ++e) {
    incident[in.edges(e, 0)].push_back(e);
    incident[in.edges(e, 1)].push_back(e);
  }
  // Each vertex goes to the incident edge of its node it projects onto most closely, with its
  // parameter t measured from edges(e,0) to edges(e,1).
  const auto nv = in.vertex_to_node.size();
  std::vector<int> vertex_edge(static_cast<size_t>(nv), -1);
  std::vector<double> vertex_t(static_cast<size_t>(nv), 0.0);
  for (Eigen::Index v = 0; v < nv; ++v) {
    const Vec3 p = contracted.row(v).transpose();
    double best = INFINITY;
    for (int e : incident[in.vertex_to_node(v)]) {
      const Vec3 a = in.nodes.row(in.edges(e, 0)).transpose();
      const Vec3 d = in.nodes.row(in.edges(e, 1)).transpose() - a;
      const double len2 = d.squaredNorm();
      if (!(len2 > 0)) continue;
      const double t = (p - a).dot(d) / len2;
      if (t <= 0 || t >= 1) continue;
      const double dist = (p - (a + t * d)).squaredNorm();
      if (dist < best) best = dist, vertex_edge[v] = e, vertex_t[v] = t;
    }
  }
  std::vector<std::vector<Eigen::Index>> edge_vertices(static_cast<size_t>(ne));
  for (Eigen::Index v = 0; v < nv; ++v)
    if (vertex_edge[v] >= 0) edge_vertices[vertex_edge[v]].push_back(v);

  std::vector<Vec3> nodes;
  for (int n = 0; n < nn; ++n) nodes.push_back(in.nodes.row(n).transpose());
  Eigen::VectorXi v2n = in.vertex_to_node;
  std::vector<std::array<int, 2>> edges;
  for (int e = 0; e < ne; ++e) {
    const int a = in.edges(e, 0), b = in.edges(e, 1);
    const Vec3 pa = nodes[a], pb = nodes[b];
    const int pieces = static_cast<int>(std::floor((pb - pa).norm() / spacing));
    if (pieces < 2) {
      edges.push_back({a, b});
      continue;
    }
    // Bin k in [0, pieces]: 0 stays with a, `pieces` with b, the others become new nodes.
    std::vector<std::vector<Eigen::Index>> bins(static_cast<size_t>(pieces + 1));
    for (Eigen::Index v : edge_vertices[e]) {
      const int k = std::clamp(static_cast<int>(std::lround(vertex_t[v] * pieces)), 0, pieces);
      bins[k].push_back(v);
    }
    int prev = a;
    for (int k = 1; k < pieces; ++k) {
      if (bins[k].empty()) continue;
      double t = 0;
      for (Eigen::Index v : bins[k]) t += vertex_t[v];
      t /= static_cast<double>(bins[k].size());
      const int id = static_cast<int>(nodes.size());
      nodes.push_back(pa + t * (pb - pa));
      for (Eigen::Index v : bins[k]) v2n(v) = id;
      edges.push_back({prev, id});
      prev = id;
    }
    for (Eigen::Index v : bins[0]) v2n(v) = a;
    for (Eigen::Index v : bins[pieces]) v2n(v) = b;
    edges.push_back({prev, b});
  }
  // A vertex re-binned to the other end node keeps every old node used only if that node still
  // owns its own survivor; the survivor's t is 0 or 1 (it sits on the node), so it never moves.
  Skeleton out;
  out.nodes.resize(static_cast<Eigen::Index>(nodes.size()), 3);
  for (size_t i = 0; i < nodes.size(); ++i) out.nodes.row(static_cast<Eigen::Index>(i)) = nodes[i];
  out.edges.resize(static_cast<Eigen::Index>(edges.size()), 2);
  for (size_t e = 0; e < edges.size(); ++e)
    out.edges.row(static_cast<Eigen::Index>(e)) << edges[e][0], edges[e][1];
  out.vertex_to_node = v2n;
  return out;
}

}  // namespace

Skeleton extract_skeleton_contraction(const Mesh& mesh, const ContractionParams& params) {
  check_params(params);
  check_mesh(mesh, params.name);
  const std::string& name = params.name;

  // Work on a copy centred at the vertex mean and scaled to unit surface area: both are
  // invariant under rotation (a bounding box is not), so rigid motions and scalings of the input
  // give the same flow.
  const double diagonal = std::sqrt(surface_area(mesh));
  if (!(diagonal > 0))
    throw InvalidInput(with_context(name, "extract_skeleton_contraction: zero-size mesh"));
  const Vec3 centre = mesh.V.colwise().mean().transpose();
  Mesh work;
  work.F = mesh.F;
  work.V = (mesh.V.rowwise() - centre.transpose()) / diagonal;
  const MatX3d original = work.V;

  const Eigen::VectorXd area0 = vertex_areas(work);
  const double surface0 = area0.sum();
  if (!(surface0 > 0) || (area0.array() <= 0).any())
    throw InvalidInput(with_context(
        name, "extract_skeleton_contraction: degenerate mesh (a vertex has zero one-ring area)"));
  const double mean_face_area = surface0 / static_cast<double>(mesh.F.rows());

  const Eigen::Index nv = work.V.rows();
  double wl = params.laplacian_weight / std::sqrt(mean_face_area);
  Eigen::VectorXd wh = Eigen::VectorXd::Constant(nv, params.attraction_weight);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  bool analysed = false;
  double last_area = surface0;
  for (int it = 0; it < params.max_iterations; ++it) {
    const Eigen::SparseMatrix<double> L = cotangent_laplacian(work, params.cotangent_clamp);
    Eigen::SparseMatrix<double> A = (wl * wl) * (L * L);  // L is symmetric: L^T L = L L
    Eigen::VectorXd wh2 = wh.array().square();
    for (Eigen::Index v = 0; v < nv; ++v) A.coeffRef(v, v) += wh2(v);
    A.makeCompressed();
    if (!analysed) {
      solver.analyzePattern(A);
      analysed = true;
    }
    solver.factorize(A);
    if (solver.info() != Eigen::Success) {
      // The pattern can change when cotangents cancel exactly; retry with a fresh analysis.
      solver.compute(A);
      if (solver.info() != Eigen::Success)
        throw SolverError(with_context(name, "extract_skeleton_contraction: factorisation failed "
                                             "at iteration " + std::to_string(it)));
    }
    const MatX3d rhs = wh2.asDiagonal() * work.V;
    MatX3d next(nv, 3);
    for (int c = 0; c < 3; ++c) {
      next.col(c) = solver.solve(Eigen::VectorXd(rhs.col(c)));
      if (solver.info() != Eigen::Success)
        throw SolverError(with_context(name, "extract_skeleton_contraction: solve failed at "
                                             "iteration " + std::to_string(it)));
    }
    if (!next.allFinite())
      throw SolverError(with_context(name, "extract_skeleton_contraction: contraction diverged "
                                           "(non-finite positions) at iteration " +
                                           std::to_string(it)));
    Mesh trial{next, work.F};
    const Eigen::VectorXd area = vertex_areas(trial);
    // The flow is only trusted while it shrinks the surface: on a nearly degenerate mesh the
    // clamped cotangents can make it expand or fold; keep the last shrinking iterate then.
    if (area.sum() >= last_area) break;
    last_area = area.sum();
    work.V = std::move(trial.V);
    if (area.sum() / surface0 < params.area_ratio_stop) break;
    wl = std::min(wl * params.laplacian_scale, params.max_laplacian_weight);
    for (Eigen::Index v = 0; v < nv; ++v) {
      const double ratio = area(v) > 0 ? std::sqrt(area0(v) / area(v)) : INFINITY;
      wh(v) = std::min(params.attraction_weight * ratio, params.max_attraction_weight);
    }
  }

  Skeleton skeleton = collapse_to_graph(
      work, {.shape_weight = params.shape_weight, .sampling_weight = params.sampling_weight,
             .name = name});
  if (params.densify_nodes > 0) skeleton = densify(skeleton, work.V, params.densify_nodes);

  if (params.refine_embedding) {
    const auto nn = skeleton.nodes.rows();
    MatX3d shift = MatX3d::Zero(nn, 3);
    Eigen::VectorXd weight = Eigen::VectorXd::Zero(nn);
    for (Eigen::Index v = 0; v < nv; ++v) {  // fixed (vertex) order: deterministic sums
      const int n = skeleton.vertex_to_node(v);
      shift.row(n) += area0(v) * (original.row(v) - work.V.row(v));
      weight(n) += area0(v);
    }
    const MatX3d contracted_nodes = skeleton.nodes;
    for (Eigen::Index n = 0; n < nn; ++n)
      if (weight(n) > 0) skeleton.nodes.row(n) += shift.row(n) / weight(n);
    if (params.keep_nodes_inside) {
      // A node whose region is a small surface patch (a spur's tip) can be shifted onto or past
      // the surface, and a contracted curve can cut a corner outside: try, in order, points from
      // the refined toward the contracted position, the centroid of the node's original
      // vertices, and from that centroid toward the contracted position; first one inside wins.
      const Mesh shape{original, work.F};
      Eigen::VectorXd count;
      const MatX3d middle = skeleton_detail::mean_per_node(skeleton.vertex_to_node, original, nn, {}, count);
      constexpr int steps = 4;
      skeleton_detail::move_outside_nodes_inside(
          skeleton.nodes, shape, [&](Eigen::Index n, const Vec3& refined, std::vector<Vec3>& out) {
            const Vec3 contracted = contracted_nodes.row(n).transpose(), centre = middle.row(n).transpose();
            skeleton_detail::append_toward(out, refined, contracted, steps);
            out.push_back(centre);
            skeleton_detail::append_toward(out, centre, contracted, steps);
          });
    }
  }
  if (params.spur_ball_factor > 0)
    skeleton = prune_spurs(skeleton, original, params.spur_ball_factor);
  skeleton.nodes = (skeleton.nodes * diagonal).rowwise() + centre.transpose();
  return skeleton;
}

}  // namespace cosk
