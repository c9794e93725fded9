#include "descriptors/detail/geodesic_sampling.h"

#include <cosk/mesh/laplacian.h>
#include <cosk/mesh/measures.h>

#include <oneapi/tbb/blocked_range.h>
#include <cosk/core/parallel_for.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace cosk::detail {

namespace {

// Compressed vertex adjacency with Euclidean edge lengths.
struct Graph {
  std::vector<int> offset, target;
  std::vector<double> length;
};

Graph edge_graph(const Mesh& mesh) {
  const Eigen::Index nv = mesh.V.rows();
  std::vector<std::pair<int, int>> arcs;
  arcs.reserve(static_cast<size_t>(mesh.F.rows()) * 6);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int c = 0; c < 3; ++c) {
      const int a = mesh.F(f, c), b = mesh.F(f, (c + 1) % 3);
      arcs.emplace_back(a, b);
      arcs.emplace_back(b, a);
    }
  std::sort(arcs.begin(), arcs.end());
  arcs.erase(std::unique(arcs.begin(), arcs.end()), arcs.end());
  Graph g;
  g.offset.assign(static_cast<size_t>(nv) + 1, 0);
  for (const auto& [a, b] : arcs) ++g.offset[static_cast<size_t>(a) + 1];
  for (size_t v = 0; v < static_cast<size_t>(nv); ++v) g.offset[v + 1] += g.offset[v];
  g.target.reserve(arcs.size());
  g.length.reserve(arcs.size());
  for (const auto& [a, b] : arcs) {
    g.target.push_back(b);
    g.length.push_back((mesh.V.row(a) - mesh.V.row(b)).norm());
  }
  return g;
}

}  // namespace

FarthestPointSample farthest_point_sample(const Mesh& mesh, int count) {
  const Eigen::Index nv = mesh.V.rows();
  FarthestPointSample sample;
  sample.nearest = Eigen::VectorXi::Constant(nv, -1);
  if (nv == 0 || count <= 0) {
    sample.cell_area.resize(0);
    return sample;
  }
  const Graph g = edge_graph(mesh);

  // Seed: the vertex nearest the area-weighted surface centroid (moves with the mesh).
  const Eigen::VectorXd area = face_areas(mesh);
  const MatX3d centroids = face_centroids(mesh);
  Vec3 centre = Vec3::Zero();
  double total = 0.0;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    centre += area(f) * centroids.row(f).transpose();
    total += area(f);
  }
  centre = total > 0.0 ? Vec3(centre / total) : Vec3(mesh.V.colwise().mean().transpose());
  int seed = 0;
  double best = std::numeric_limits<double>::infinity();
  for (Eigen::Index v = 0; v < nv; ++v) {
    const double d = (mesh.V.row(v).transpose() - centre).squaredNorm();
    if (d < best) {
      best = d;
      seed = static_cast<int>(v);
    }
  }

  std::vector<double> dist(static_cast<size_t>(nv), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  int next = seed;
  while (static_cast<int>(sample.sources.size()) < count) {
    const int label = static_cast<int>(sample.sources.size());
    sample.sources.push_back(next);
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    dist[static_cast<size_t>(next)] = 0.0;
    sample.nearest(next) = label;
    queue.emplace(0.0, next);
    while (!queue.empty()) {
      const auto [d, v] = queue.top();
      queue.pop();
      if (d > dist[static_cast<size_t>(v)]) continue;
      for (int k = g.offset[static_cast<size_t>(v)]; k < g.offset[static_cast<size_t>(v) + 1];
           ++k) {
        const int w = g.target[static_cast<size_t>(k)];
        const double nd = d + g.length[static_cast<size_t>(k)];
        if (nd < dist[static_cast<size_t>(w)]) {
          dist[static_cast<size_t>(w)] = nd;
          sample.nearest(w) = label;
          queue.emplace(nd, w);
        }
      }
    }
    // Farthest vertex from all sources so far (lowest index on ties); unreachable ones first.
    double far = -1.0;
    next = -1;
    for (Eigen::Index v = 0; v < nv; ++v)
      if (dist[static_cast<size_t>(v)] > far) {
        far = dist[static_cast<size_t>(v)];
        next = static_cast<int>(v);
      }
    if (next < 0 || far <= 0.0) break;
  }

  const Eigen::VectorXd vertex_area = vertex_areas(mesh);
  sample.cell_area = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(sample.sources.size()));
  for (Eigen::Index v = 0; v < nv; ++v)
    if (sample.nearest(v) >= 0) sample.cell_area(sample.nearest(v)) += vertex_area(v);
  return sample;
}

Eigen::MatrixXd distances_from_each(const HeatGeodesicSolver& solver,
                                    std::span<const int> sources) {
  Eigen::MatrixXd D(solver.vertex_count(), static_cast<Eigen::Index>(sources.size()));
  cosk::parallel_for(oneapi::tbb::blocked_range<size_t>(0, sources.size()),
                            [&](const oneapi::tbb::blocked_range<size_t>& range) {
                              for (size_t j = range.begin(); j != range.end(); ++j)
                                D.col(static_cast<Eigen::Index>(j)) =
                                    heat_geodesic_distance(solver, sources.subspan(j, 1));
                            });
  return D;
}

Eigen::VectorXd weighted_row_mean(const Eigen::MatrixXd& D, const Eigen::VectorXd& weights) {
  const double total = weights.sum();
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(D.rows());
  for (Eigen::Index j = 0; j < D.cols(); ++j) mean += weights(j) * D.col(j);
  return total > 0.0 ? Eigen::VectorXd(mean / total) : mean;
}

Eigen::VectorXd vertex_to_face_mean(const Mesh& mesh, const Eigen::VectorXd& per_vertex) {
  Eigen::VectorXd out(mesh.F.rows());
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    out(f) = (per_vertex(mesh.F(f, 0)) + per_vertex(mesh.F(f, 1)) + per_vertex(mesh.F(f, 2))) /
             3.0;
  return out;
}

}  // namespace cosk::detail
