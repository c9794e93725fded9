#pragma once
/// \file
/// Combinatorial summary of a skeleton graph: degrees, leaves, branch nodes, components, cycles.

#include <cosk/core/types.h>

namespace cosk {

/// Degrees and counts of a skeleton graph.
struct SkeletonTopology {
  Eigen::VectorXi degree;  ///< `#N` number of incident edges of every node
  int leaves = 0;          ///< nodes of degree 1
  int joints = 0;          ///< nodes of degree 2
  int branch_nodes = 0;    ///< nodes of degree >= 3
  int isolated = 0;        ///< nodes of degree 0
  int components = 0;      ///< connected components (isolated nodes count as components)
  int cycles = 0;          ///< independent cycles, E - N + components (first Betti number)
  bool connected() const { return components == 1; }
};

/// Degrees, leaf/joint/branch counts, components and cycle count of `skeleton`'s graph.
/// \throws InvalidInput when an edge refers to a node outside [0, #N) or is a self-loop.
SkeletonTopology skeleton_topology(const Skeleton& skeleton);

/// The branch of every edge: branches are the maximal paths whose interior nodes have degree 2
/// (between leaves and branch nodes; a cycle of degree-2 nodes is one branch). Two edges meeting
/// at a degree-2 node share a branch. Branches are numbered 0, 1, ... by their lowest edge.
/// \return `#E` branch ids.
/// \throws InvalidInput when an edge refers to a node outside [0, #N) or is a self-loop.
Eigen::VectorXi skeleton_branches(const Skeleton& skeleton);

/// How far every edge lies from the skeleton's tips: the length of the shortest skeleton path
/// (Euclidean edge lengths) from the edge's midpoint to the nearest leaf node, divided by the
/// largest such distance of the skeleton, so values are in [0, 1] and invariant to scale. Edges
/// of a component without leaves (a closed loop) get 1: as far from a tip as the skeleton goes.
/// A skeleton without leaves at all (or whose edges all have length 0) gives 1 everywhere.
///
/// Why: along a limb the descriptors change steadily from its tip to the torso, so a part is a
/// curve in descriptor space; this coordinate lets `refine_clusters` model that trend.
/// \return `#E` values in [0, 1]
/// \throws InvalidInput when an edge refers to a node outside [0, #N) or is a self-loop.
Eigen::VectorXd edge_tip_distance(const Skeleton& skeleton);

}  // namespace cosk
