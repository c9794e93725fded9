#pragma once
// Private: contracted (meso-skeleton) triangle mesh -> 1-D graph by collapsing, shortest first,
// the edges that still bound a triangle (Au et al. 2008 connectivity surgery, plain edge-length
// cost, as CGAL's Curve_skeleton). Deterministic: ties broken by vertex indices.

#include <cosk/core/types.h>

#include <array>
#include <vector>

namespace cosk::detail {

struct ContractedGraph {
  MatX3d nodes;                    // #N x 3: mean of the contracted vertices merged into a node
  MatX2i edges;                    // #E x 2, each edge once, ascending
  Eigen::VectorXi vertex_to_node;  // #V of the contracted mesh
};

ContractedGraph contracted_to_graph(const MatX3d& V, const std::vector<std::array<int, 3>>& F);

}  // namespace cosk::detail
