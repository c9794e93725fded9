#include <cosk/skeleton/keep_nodes_inside.h>

#include <cosk/core/errors.h>

#include "skeleton/detail/move_nodes_inside.h"

#include <string>
#include <vector>

namespace cosk {

Skeleton keep_nodes_inside(const Mesh& mesh, Skeleton skeleton) {
  const Eigen::Index nn = skeleton.nodes.rows();
  for (Eigen::Index e = 0; e < skeleton.edges.rows(); ++e)
    for (int c = 0; c < 2; ++c)
      if (skeleton.edges(e, c) < 0 || skeleton.edges(e, c) >= nn)
        throw InvalidInput("keep_nodes_inside: edge " + std::to_string(e) + " has node index " +
                           std::to_string(skeleton.edges(e, c)) + " out of range [0, " +
                           std::to_string(nn) + ")");
  const bool mapped = skeleton.vertex_to_node.size() > 0;
  if (mapped && skeleton.vertex_to_node.size() != mesh.V.rows())
    throw InvalidInput("keep_nodes_inside: vertex_to_node has " +
                       std::to_string(skeleton.vertex_to_node.size()) + " entries for " +
                       std::to_string(mesh.V.rows()) + " vertices");
  if (mapped && (skeleton.vertex_to_node.minCoeff() < 0 || skeleton.vertex_to_node.maxCoeff() >= nn))
    throw InvalidInput("keep_nodes_inside: vertex_to_node entry out of range [0, " +
                       std::to_string(nn) + ")");
  if (!skeleton.nodes.allFinite())
    throw InvalidInput("keep_nodes_inside: non-finite node positions");

  Eigen::VectorXd count;
  const MatX3d centre = mapped ? skeleton_detail::mean_per_node(skeleton.vertex_to_node, mesh.V, nn, {}, count)
                               : MatX3d::Zero(nn, 3);
  if (!mapped) count = Eigen::VectorXd::Zero(nn);
  std::vector<std::vector<int>> neighbours(static_cast<size_t>(nn));
  for (Eigen::Index e = 0; e < skeleton.edges.rows(); ++e) {
    neighbours[static_cast<size_t>(skeleton.edges(e, 0))].push_back(skeleton.edges(e, 1));
    neighbours[static_cast<size_t>(skeleton.edges(e, 1))].push_back(skeleton.edges(e, 0));
  }
  const MatX3d before = skeleton.nodes;  // candidates refer to the unmoved neighbours
  constexpr int steps = 4;
  skeleton_detail::move_outside_nodes_inside(
      skeleton.nodes, mesh, [&](Eigen::Index n, const Vec3& position, std::vector<Vec3>& out) {
        if (count(n) > 0) skeleton_detail::append_toward(out, position, centre.row(n).transpose(), steps);
        for (int m : neighbours[static_cast<size_t>(n)])
          skeleton_detail::append_toward(out, position, before.row(m).transpose(), steps);
      });
  return skeleton;
}

}  // namespace cosk
