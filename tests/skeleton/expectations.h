#pragma once
// Expectations shared by the skeletonisers' tests (MCF, contraction, the graph collapse).

#include <cosk/core/types.h>
#include <cosk/io/read_mesh.h>
#include <cosk/mesh/topology.h>
#include <cosk/skeleton/skeleton_topology.h>

#include "support/test_data.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

namespace cosk::test {

/// Every mesh vertex maps to a node of `s`; with `every_node_used`, every node holds a vertex.
inline void expect_total_correspondence(const Mesh& mesh, const Skeleton& s, bool every_node_used = true) {
  ASSERT_EQ(s.vertex_to_node.size(), mesh.V.rows());
  std::vector<int> used(static_cast<size_t>(s.nodes.rows()), 0);
  for (Eigen::Index v = 0; v < s.vertex_to_node.size(); ++v) {
    ASSERT_GE(s.vertex_to_node(v), 0);
    ASSERT_LT(s.vertex_to_node(v), s.nodes.rows());
    ++used[static_cast<size_t>(s.vertex_to_node(v))];
  }
  if (every_node_used) {
    for (size_t n = 0; n < used.size(); ++n) EXPECT_GT(used[n], 0) << "node " << n << " unused";
  }
}

/// Every mesh of the six skeleton categories (FourLeg, Human, Octopus, Ant, Hand, Teddy) that has
/// handles (a hand on a hip, touching arms or tentacles) gets a connected skeleton with one cycle
/// per handle from `skeletonise(mesh, name)`. Skips without the Princeton data.
template <class Skeletonise>
void expect_princeton_handles_kept(Skeletonise skeletonise) {
  const std::vector<std::pair<std::string, int>> shapes = {
      {"Human", 5}, {"Human", 16}, {"Octopus", 121}, {"Octopus", 133}, {"Ant", 93}, {"Hand", 187}, {"Teddy", 163}};
  for (const auto& [category, id] : shapes) {
    const auto paths = psb_meshes(category, {id});
    COSK_SKIP_WITHOUT(paths, "Princeton " + category);
    const Mesh mesh = read_mesh(paths->front());
    const std::string name = category + "/" + std::to_string(id);
    const int genus = (2 - euler_characteristic(mesh)) / 2;
    ASSERT_GE(genus, 1) << name;
    const SkeletonTopology t = skeleton_topology(skeletonise(mesh, name));
    EXPECT_TRUE(t.connected()) << name;
    EXPECT_EQ(t.cycles, genus) << name;
  }
}

}  // namespace cosk::test
