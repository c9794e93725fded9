#include <cosk/skeleton/skeleton_stats.h>

#include <numeric>
#include <vector>

namespace cosk {

SkeletonStats skeleton_stats(const Skeleton& skeleton) {
  const int n = static_cast<int>(skeleton.nodes.rows());
  SkeletonStats stats{.nodes = n, .edges = static_cast<int>(skeleton.edges.rows())};
  std::vector<int> degree(static_cast<size_t>(n), 0);
  std::vector<int> parent(static_cast<size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int x) {
    while (parent[static_cast<size_t>(x)] != x) x = parent[static_cast<size_t>(x)] =
        parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
    return x;
  };
  int components = n;
  for (Eigen::Index e = 0; e < skeleton.edges.rows(); ++e) {
    const int a = skeleton.edges(e, 0), b = skeleton.edges(e, 1);
    ++degree[static_cast<size_t>(a)];
    ++degree[static_cast<size_t>(b)];
    const int ra = root(a), rb = root(b);
    if (ra != rb) {
      parent[static_cast<size_t>(ra)] = rb;
      --components;
    }
  }
  for (int d : degree) {
    if (d == 1) ++stats.leaves;
    else if (d == 2) ++stats.joints;
    else if (d >= 3) ++stats.branches;
  }
  stats.components = components;
  stats.cycles = stats.edges - stats.nodes + components;
  return stats;
}

}  // namespace cosk
