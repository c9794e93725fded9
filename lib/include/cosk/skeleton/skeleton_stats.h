#pragma once
/// \file
/// Counts describing a skeleton graph: nodes, edges, leaves (degree 1), joints (degree 2),
/// branch nodes (degree >= 3), connected components and independent cycles.

#include <cosk/core/types.h>

namespace cosk {

struct SkeletonStats {
  int nodes = 0;
  int edges = 0;
  int leaves = 0;      ///< degree-1 nodes
  int joints = 0;      ///< degree-2 nodes
  int branches = 0;    ///< degree >= 3 nodes
  int components = 0;  ///< connected components (isolated nodes count)
  int cycles = 0;      ///< edges - nodes + components (first Betti number)
};

/// Degree statistics and topology of `skeleton`'s graph.
SkeletonStats skeleton_stats(const Skeleton& skeleton);

}  // namespace cosk
