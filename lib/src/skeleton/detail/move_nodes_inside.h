#pragma once
// Private helper shared by the MCF and mesh-contraction skeletonisers: nodes that ended outside
// the shape are moved to the first inside one of a list of candidate positions. Never installed.

#include <cosk/core/types.h>

#include <functional>
#include <vector>

namespace cosk::skeleton_detail {

/// Candidate positions of node `n` (currently at `position`), in order of preference.
using NodeCandidates = std::function<void(Eigen::Index n, const Vec3& position, std::vector<Vec3>& out)>;

/// Moves every node of `nodes` outside the closed mesh `shape` to the first of its candidates
/// that is inside (`points_inside_closed_mesh`, one batch for all); a node none of whose
/// candidates is inside stays where it is.
void move_outside_nodes_inside(MatX3d& nodes, const Mesh& shape, const NodeCandidates& candidates);

/// Appends `steps` evenly spaced points from `from` (excluded) to `to` (included).
void append_toward(std::vector<Vec3>& out, const Vec3& from, const Vec3& to, int steps);

/// Mean of the rows of `values` over the vertices `vertex_to_node` maps to each of `node_count`
/// nodes, counting only vertices where `use` is true (all when `use` is empty); `count` receives
/// how many were averaged (a node with none gets a zero row). Sums run in vertex order.
MatX3d mean_per_node(const Eigen::VectorXi& vertex_to_node, const MatX3d& values, Eigen::Index node_count,
                     const std::vector<char>& use, Eigen::VectorXd& count);

}  // namespace cosk::skeleton_detail
