#include "skeleton/expectations.h"
#include "skeleton/fixtures.h"

#include <cosk/core/errors.h>
#include <cosk/mesh/topology.h>
#include <cosk/skeleton/collapse_to_graph.h>
#include <cosk/skeleton/skeleton_topology.h>
#include <cosk/synth/shapes.h>

#include <gtest/gtest.h>

#include <array>
#include <map>
#include <vector>

using namespace cosk;
using test::expect_total_correspondence;

namespace {

/// The boundary of a plate of unit voxels, `2 holes + 1` long, 3 wide and `thickness` thick, with
/// `holes` one-voxel holes through it along its middle row: a closed, blocky genus-`holes`
/// surface (two triangles per exposed voxel face, outward).
Mesh holed_plate(int holes, int thickness = 1) {
  const int nx = 2 * holes + 1, ny = 3, nz = thickness;
  auto solid = [&](int x, int y, int z) {
    if (x < 0 || y < 0 || z < 0 || x >= nx || y >= ny || z >= nz) return false;
    return !(y == 1 && x % 2 == 1);
  };
  std::map<std::array<int, 3>, int> index;
  std::vector<Vec3> points;
  auto vertex = [&](int x, int y, int z) {
    const auto [it, fresh] = index.emplace(std::array<int, 3>{x, y, z}, static_cast<int>(points.size()));
    if (fresh) points.emplace_back(x, y, z);
    return it->second;
  };
  std::vector<std::array<int, 3>> tris;
  for (int x = 0; x < nx; ++x)
    for (int y = 0; y < ny; ++y)
      for (int z = 0; z < nz; ++z) {
        if (!solid(x, y, z)) continue;
        for (int axis = 0; axis < 3; ++axis)
          for (int side : {0, 1}) {
            std::array<int, 3> n = {x, y, z};
            n[axis] += side ? 1 : -1;
            if (solid(n[0], n[1], n[2])) continue;
            // the face's corners, counter-clockwise seen from outside
            const int u = (axis + 1) % 3, w = (axis + 2) % 3;
            std::array<std::array<int, 3>, 4> c;
            for (int k = 0; k < 4; ++k) {
              c[k] = {x, y, z};
              c[k][axis] += side;
              c[k][u] += (k == 1 || k == 2) ? 1 : 0;
              c[k][w] += (k >= 2) ? 1 : 0;
            }
            std::array<int, 4> id;
            for (int k = 0; k < 4; ++k) id[k] = vertex(c[k][0], c[k][1], c[k][2]);
            if (side) {
              tris.push_back({id[0], id[1], id[2]});
              tris.push_back({id[0], id[2], id[3]});
            } else {
              tris.push_back({id[0], id[2], id[1]});
              tris.push_back({id[0], id[3], id[2]});
            }
          }
      }
  Mesh m;
  m.V.resize(static_cast<Eigen::Index>(points.size()), 3);
  for (size_t i = 0; i < points.size(); ++i) m.V.row(static_cast<Eigen::Index>(i)) = points[i].transpose();
  m.F.resize(static_cast<Eigen::Index>(tris.size()), 3);
  for (size_t i = 0; i < tris.size(); ++i)
    for (int c = 0; c < 3; ++c) m.F(static_cast<Eigen::Index>(i), c) = tris[i][c];
  return m;
}

}  // namespace

TEST(CollapseToGraph, ContractedCapsuleBecomesAPath) {
  const Mesh capsule = make_capsule(1.0, 0.3, 0.08);
  const Mesh contracted = test::contracted_capsule(capsule, 1.0);
  const Skeleton s = collapse_to_graph(contracted);
  const SkeletonTopology t = skeleton_topology(s);
  EXPECT_TRUE(t.connected());
  EXPECT_EQ(t.cycles, 0);
  EXPECT_EQ(t.leaves, 2);
  EXPECT_EQ(t.branch_nodes, 0);
  EXPECT_EQ(s.face_to_edge.size(), 0);
  expect_total_correspondence(capsule, s);
}

TEST(CollapseToGraph, ContractedTripodHasThreeLeaves) {
  const Mesh tripod = make_tripod(1.0, 0.22, 0.06);
  const Skeleton s = collapse_to_graph(test::contracted_tripod(tripod, 1.0));
  const SkeletonTopology t = skeleton_topology(s);
  EXPECT_TRUE(t.connected());
  EXPECT_EQ(t.cycles, 0);
  EXPECT_EQ(t.leaves, 3);
  EXPECT_GE(t.branch_nodes, 1);
  expect_total_correspondence(tripod, s);
}

TEST(CollapseToGraph, ContractedTorusKeepsOneCycle) {
  const Mesh torus = make_torus(1.0, 0.3, 0.08);
  ASSERT_EQ(euler_characteristic(torus), 0);
  const Skeleton s = collapse_to_graph(test::contracted_torus(torus, 1.0));
  const SkeletonTopology t = skeleton_topology(s);
  EXPECT_TRUE(t.connected());
  EXPECT_EQ(t.cycles, 1);
  EXPECT_EQ(t.leaves, 0);
  expect_total_correspondence(torus, s);
}

// The surgery must not depend on the contraction having thinned the handle: on the raw surface
// of a torus, thin or fat, the short loops around the tube and the pinches are contracted but
// one loop around the hole survives (the collapse budget allows one non-bounding loop per handle).
TEST(CollapseToGraph, UncontractedTorusKeepsOneCycle) {
  for (const double minor : {0.3, 0.6, 0.8}) {
    const Mesh torus = make_torus(1.0, minor, 0.08);
    ASSERT_EQ(euler_characteristic(torus), 0);
    const Skeleton s = collapse_to_graph(torus);
    const SkeletonTopology t = skeleton_topology(s);
    EXPECT_TRUE(t.connected()) << minor;
    EXPECT_EQ(t.cycles, 1) << "minor radius " << minor;
    expect_total_correspondence(torus, s);
  }
}

// Blocky surfaces of genus 2 and 6, uncontracted: the guarded collapse can get stuck on a few
// faces (every remaining collapse would lose a handle's cycle); the stuck faces are then removed
// without changing the cycles instead of falling back to the unguarded pass.
TEST(CollapseToGraph, HoledPlatesKeepEveryHandle) {
  for (const int holes : {2, 6})
    for (const int thickness : {1, 2}) {
      const Mesh plate = holed_plate(holes, thickness);
      ASSERT_EQ(euler_characteristic(plate), 2 - 2 * holes);
      const Skeleton s = collapse_to_graph(plate);
      const SkeletonTopology t = skeleton_topology(s);
      EXPECT_TRUE(t.connected()) << holes << " holes";
      EXPECT_EQ(t.cycles, holes) << holes << " holes, thickness " << thickness;
      expect_total_correspondence(plate, s);
    }
}

TEST(CollapseToGraph, UncontractedSphereStillGivesAConnectedTree) {
  const Mesh sphere = make_icosphere(3);
  const Skeleton s = collapse_to_graph(sphere);
  const SkeletonTopology t = skeleton_topology(s);
  EXPECT_TRUE(t.connected());
  EXPECT_EQ(t.cycles, 0);
  expect_total_correspondence(sphere, s);
}

TEST(CollapseToGraph, NodesAreContractedPositionsOfSurvivors) {
  const Mesh capsule = make_capsule(1.0, 0.3, 0.08);
  const Mesh contracted = test::contracted_capsule(capsule, 1.0);
  const Skeleton s = collapse_to_graph(contracted);
  // Every node coincides with one of the contracted vertices mapped to it.
  for (Eigen::Index n = 0; n < s.nodes.rows(); ++n) {
    bool found = false;
    for (Eigen::Index v = 0; v < contracted.V.rows() && !found; ++v)
      found = s.vertex_to_node(v) == n && (contracted.V.row(v) - s.nodes.row(n)).norm() == 0.0;
    EXPECT_TRUE(found) << "node " << n;
  }
}

TEST(CollapseToGraph, IsDeterministic) {
  const Mesh tripod = test::contracted_tripod(make_tripod(1.0, 0.22, 0.06), 1.0);
  const Skeleton a = collapse_to_graph(tripod);
  const Skeleton b = collapse_to_graph(tripod);
  EXPECT_EQ(a.nodes, b.nodes);
  EXPECT_EQ(a.edges, b.edges);
  EXPECT_EQ(a.vertex_to_node, b.vertex_to_node);
}

TEST(CollapseToGraph, RejectsBadInput) {
  EXPECT_THROW(collapse_to_graph(Mesh{}), InvalidInput);
  Mesh two = make_icosphere(1);
  const Mesh other = make_icosphere(1, 1.0, Vec3(4, 0, 0));
  const Eigen::Index nv = two.V.rows(), nf = two.F.rows();
  two.V.conservativeResize(2 * nv, 3);
  two.V.bottomRows(nv) = other.V;
  two.F.conservativeResize(2 * nf, 3);
  two.F.bottomRows(nf) = other.F.array() + static_cast<int>(nv);
  EXPECT_THROW(collapse_to_graph(two, {.name = "two.off"}), InvalidInput);
  Mesh bad = make_icosphere(1);
  bad.F(0, 0) = 1000;
  EXPECT_THROW(collapse_to_graph(bad), InvalidInput);
  Mesh nan = make_icosphere(1);
  nan.V(0, 0) = std::nan("");
  EXPECT_THROW(collapse_to_graph(nan), InvalidInput);
  try {
    collapse_to_graph(two, {.name = "two.off"});
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("two.off"), std::string::npos);
  }
}
