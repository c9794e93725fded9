#include <cosk/segment/cosegment.h>

#include <cosk/core/errors.h>
#include <cosk/mesh/measures.h>
#include <cosk/mesh/topology.h>
#include <cosk/segment/alpha_expansion.h>

#include <oneapi/tbb/blocked_range.h>
#include <cosk/core/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace cosk {
namespace {

void check_input(const Mesh& mesh, const CoSkeleton& cs, int parts, const CosegmentParams& pr) {
  const std::string& ctx = pr.name;
  const Skeleton& s = cs.skeleton;
  const Eigen::Index nf = mesh.F.rows(), ne = s.edges.rows(), nn = s.nodes.rows();
  if (nf == 0) throw InvalidInput(with_context(ctx, "cosegment: mesh has no faces"));
  if (parts < 1) throw InvalidInput(with_context(ctx, "cosegment: parts must be >= 1"));
  if (ne == 0) throw InvalidInput(with_context(ctx, "cosegment: co-skeleton has no edges"));
  if (mesh.F.minCoeff() < 0 || mesh.F.maxCoeff() >= mesh.V.rows())
    throw InvalidInput(with_context(ctx, "cosegment: face index out of range"));
  if (!mesh.V.allFinite() || !s.nodes.allFinite())
    throw InvalidInput(with_context(ctx, "cosegment: non-finite vertex or node position"));
  if (s.edges.minCoeff() < 0 || s.edges.maxCoeff() >= nn)
    throw InvalidInput(with_context(ctx, "cosegment: skeleton edge refers to a missing node"));
  if (s.face_to_edge.size() != nf)
    throw InvalidInput(with_context(ctx, "cosegment: face_to_edge has " +
                                             std::to_string(s.face_to_edge.size()) +
                                             " entries for " + std::to_string(nf) + " faces"));
  if (s.face_to_edge.minCoeff() < 0 || s.face_to_edge.maxCoeff() >= ne)
    throw InvalidInput(with_context(ctx, "cosegment: face_to_edge refers to a missing edge"));
  if (cs.edge_label.size() != ne)
    throw InvalidInput(with_context(ctx, "cosegment: " + std::to_string(cs.edge_label.size()) +
                                             " edge labels for " + std::to_string(ne) +
                                             " edges"));
  if (cs.edge_label.minCoeff() < 0 || cs.edge_label.maxCoeff() >= parts)
    throw InvalidInput(with_context(ctx, "cosegment: edge label outside [0, " +
                                             std::to_string(parts) + ")"));
  if (pr.max_cycles < 1 || !(pr.smoothness >= 0) || !(pr.distance_weight >= 0) ||
      !(pr.own_label_weight >= 0) || !(pr.max_distance_cost > 0) || !(pr.convex_factor >= 0))
    throw InvalidInput(with_context(ctx, "cosegment: invalid parameters"));
}

}  // namespace

Segmentation cosegment(const Mesh& mesh, const CoSkeleton& coskeleton, int parts,
                       const CosegmentParams& params) {
  check_input(mesh, coskeleton, parts, params);
  const Skeleton& skel = coskeleton.skeleton;
  const auto nf = static_cast<int>(mesh.F.rows());
  const auto ne = static_cast<int>(skel.edges.rows());

  // Labels present on the co-skeleton, densely renumbered.
  std::vector<int> present;
  for (int e = 0; e < ne; ++e) present.push_back(coskeleton.edge_label(e));
  std::sort(present.begin(), present.end());
  present.erase(std::unique(present.begin(), present.end()), present.end());
  const auto nl = static_cast<int>(present.size());
  std::vector<int> dense(static_cast<size_t>(parts), -1);
  for (int k = 0; k < nl; ++k) dense[static_cast<size_t>(present[static_cast<size_t>(k)])] = k;

  const Eigen::VectorXd area = face_areas(mesh);
  const MatX3d centroid = face_centroids(mesh);
  const MatX3d normal = face_normals(mesh);

  // d_l(f): distance of each face centroid to the nearest edge of each label.
  Eigen::MatrixXd dist(nf, nl);
  cosk::parallel_for(oneapi::tbb::blocked_range<int>(0, nf), [&](const auto& range) {
    for (int f = range.begin(); f < range.end(); ++f) {
      const Vec3 c = centroid.row(f).transpose();
      dist.row(f).setConstant(std::numeric_limits<double>::infinity());
      for (int e = 0; e < ne; ++e) {
        const int k = dense[static_cast<size_t>(coskeleton.edge_label(e))];
        const double d = std::sqrt(point_segment_distance2(c, skel.nodes.row(skel.edges(e, 0)).transpose(),
                                                skel.nodes.row(skel.edges(e, 1)).transpose()));
        dist(f, k) = std::min(dist(f, k), d);
      }
    }
  });
  const Eigen::VectorXd nearest = dist.rowwise().minCoeff();
  // r: area-weighted mean distance of the surface to the skeleton, the length unit below.
  double radius = 0.0;
  const double total_area = area.sum();
  for (int f = 0; f < nf; ++f) radius += (total_area > 0 ? area(f) : 1.0) * nearest(f);
  radius /= total_area > 0 ? total_area : nf;
  if (!(radius > 0)) radius = std::max(1e-12, 1e-3 * bounding_box_diagonal(mesh));
  const double unit_area = radius * radius;

  PottsProblem problem;
  problem.data_cost.resize(nf, nl);
  for (int f = 0; f < nf; ++f) {
    const int own = dense[static_cast<size_t>(coskeleton.edge_label(skel.face_to_edge(f)))];
    for (int k = 0; k < nl; ++k) {
      const double d = std::min((dist(f, k) - nearest(f)) / radius, params.max_distance_cost);
      const double cost = params.distance_weight * d + (k == own ? 0.0 : params.own_label_weight);
      problem.data_cost(f, k) = (total_area > 0 ? area(f) / unit_area : 1.0) * cost;
    }
  }

  // Smoothness on the face adjacency graph.
  const EdgeTopology topo = edge_topology(mesh);
  std::vector<std::array<int, 2>> pairs;
  std::vector<double> length, angular;
  for (size_t e = 0; e < topo.faces.size(); ++e) {
    const auto& fs = topo.faces[e];
    const auto ei = static_cast<Eigen::Index>(e);
    const double len = (mesh.V.row(topo.edges(ei, 0)) - mesh.V.row(topo.edges(ei, 1))).norm();
    for (size_t i = 0; i < fs.size(); ++i)
      for (size_t j = i + 1; j < fs.size(); ++j) {
        const int f = fs[i], g = fs[j];
        const double cos_theta = std::clamp(normal.row(f).dot(normal.row(g)), -1.0, 1.0);
        const bool concave = normal.row(f).dot(centroid.row(g) - centroid.row(f)) > 0;
        const double eta = concave ? 1.0 : params.convex_factor;
        pairs.push_back({f, g});
        length.push_back(len);
        angular.push_back(eta * (1.0 - cos_theta));
      }
  }
  const auto nq = static_cast<Eigen::Index>(pairs.size());
  double mean_angular = 0.0;
  for (Eigen::Index q = 0; q < nq; ++q) mean_angular += angular[static_cast<size_t>(q)];
  mean_angular = nq > 0 ? mean_angular / static_cast<double>(nq) : 0.0;
  problem.edges.resize(nq, 2);
  problem.edge_weight.resize(nq);
  for (Eigen::Index q = 0; q < nq; ++q) {
    const auto qi = static_cast<size_t>(q);
    problem.edges(q, 0) = pairs[qi][0];
    problem.edges(q, 1) = pairs[qi][1];
    const double a = mean_angular > 0 ? angular[qi] / mean_angular : 0.0;
    const double l = total_area > 0 ? length[qi] / radius : 1.0;
    problem.edge_weight(q) = params.smoothness * l * std::exp(-a);
  }

  AlphaExpansionResult solved;
  try {
    solved = alpha_expansion(problem, {.max_cycles = params.max_cycles});
  } catch (const SolverError& e) {
    throw SolverError(with_context(params.name, e.what()));
  }
  Segmentation result;
  result.face_label.resize(nf);
  for (int f = 0; f < nf; ++f) result.face_label(f) = present[static_cast<size_t>(solved.label(f))];
  return result;
}

}  // namespace cosk
