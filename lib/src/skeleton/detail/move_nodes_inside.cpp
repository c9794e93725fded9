#include "skeleton/detail/move_nodes_inside.h"

#include <cosk/mesh/points_inside_closed_mesh.h>

#include <algorithm>

namespace cosk::skeleton_detail {

void move_outside_nodes_inside(MatX3d& nodes, const Mesh& shape, const NodeCandidates& candidates) {
  const std::vector<bool> inside = points_inside_closed_mesh(shape, nodes);
  std::vector<Eigen::Index> outside;
  std::vector<size_t> first{0};  // candidates of outside[k]: [first[k], first[k + 1])
  std::vector<Vec3> points;
  for (Eigen::Index n = 0; n < nodes.rows(); ++n) {
    if (inside[static_cast<size_t>(n)]) continue;
    outside.push_back(n);
    candidates(n, nodes.row(n).transpose(), points);
    first.push_back(points.size());
  }
  if (points.empty()) return;
  MatX3d batch(static_cast<Eigen::Index>(points.size()), 3);
  for (size_t c = 0; c < points.size(); ++c) batch.row(static_cast<Eigen::Index>(c)) = points[c].transpose();
  const std::vector<bool> ok = points_inside_closed_mesh(shape, batch);
  for (size_t k = 0; k < outside.size(); ++k)
    for (size_t c = first[k]; c < first[k + 1]; ++c)
      if (ok[c]) {
        nodes.row(outside[k]) = points[c].transpose();
        break;
      }
}

void append_toward(std::vector<Vec3>& out, const Vec3& from, const Vec3& to, int steps) {
  for (int t = 1; t <= steps; ++t) out.push_back(from + (static_cast<double>(t) / steps) * (to - from));
}

MatX3d mean_per_node(const Eigen::VectorXi& vertex_to_node, const MatX3d& values, Eigen::Index node_count,
                     const std::vector<char>& use, Eigen::VectorXd& count) {
  MatX3d sum = MatX3d::Zero(node_count, 3);
  count = Eigen::VectorXd::Zero(node_count);
  for (Eigen::Index v = 0; v < vertex_to_node.size(); ++v) {
    if (!use.empty() && !use[static_cast<size_t>(v)]) continue;
    sum.row(vertex_to_node(v)) += values.row(v);
    count(vertex_to_node(v)) += 1;
  }
  for (Eigen::Index n = 0; n < node_count; ++n) sum.row(n) /= std::max(1.0, count(n));
  return sum;
}

}  // namespace cosk::skeleton_detail
