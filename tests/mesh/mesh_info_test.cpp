// mesh_info: counts, genus, closedness and defect counts on meshes built in code.

#include <cosk/core/errors.h>
#include <cosk/mesh/mesh_info.h>
#include <cosk/synth/shapes.h>

#include <gtest/gtest.h>

using namespace cosk;

namespace {
Mesh unit_cube() {
  Mesh m;
  m.V.resize(8, 3);
  m.V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1;
  m.F.resize(12, 3);
  m.F << 0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4,
      3, 4, 7;
  return m;
}
}  // namespace

TEST(MeshInfo, CountsAClosedSphere) {
  const Mesh m = make_icosphere(2);
  const MeshInfo info = mesh_info(m);
  EXPECT_EQ(info.vertices, m.V.rows());
  EXPECT_EQ(info.faces, 320);
  EXPECT_EQ(info.edges, 480);
  EXPECT_EQ(info.components, 1);
  EXPECT_EQ(info.euler_characteristic, 2);
  EXPECT_EQ(info.genus, 0);
  EXPECT_TRUE(info.closed);
  EXPECT_EQ(info.boundary_edges, 0);
  EXPECT_EQ(info.non_manifold_edges + info.non_manifold_vertices + info.degenerate_faces +
                info.duplicate_faces + info.unused_vertices,
            0);
}

TEST(MeshInfo, CubeAreaVolumeAndBox) {
  const MeshInfo info = mesh_info(unit_cube());
  EXPECT_NEAR(info.area, 6.0, 1e-12);
  EXPECT_NEAR(info.volume, 1.0, 1e-12);
  EXPECT_EQ(info.bbox.min(), Vec3(0, 0, 0));
  EXPECT_EQ(info.bbox.max(), Vec3(1, 1, 1));
}

TEST(MeshInfo, TorusHasGenusOneAndSeveralComponentsSumGenera) {
  const Mesh torus = make_torus(1.0, 0.35, 0.12);
  EXPECT_EQ(mesh_info(torus).genus, 1);
  const Mesh sphere = make_icosphere(1, 0.5, Vec3(5, 0, 0));
  Mesh both;
  both.V.resize(torus.V.rows() + sphere.V.rows(), 3);
  both.V << torus.V, sphere.V;
  both.F.resize(torus.F.rows() + sphere.F.rows(), 3);
  both.F << torus.F, (sphere.F.array() + static_cast<int>(torus.V.rows())).matrix();
  const MeshInfo info = mesh_info(both);
  EXPECT_EQ(info.components, 2);
  EXPECT_EQ(info.genus, 1);
  EXPECT_EQ(info.euler_characteristic, 2);
}

TEST(MeshInfo, OpenMeshHasBoundaryAndNoGenus) {
  Mesh m = unit_cube();
  m.F.conservativeResize(10, 3);  // drop the two faces of one side
  const MeshInfo info = mesh_info(m);
  EXPECT_FALSE(info.closed);
  EXPECT_EQ(info.boundary_edges, 4);
  EXPECT_EQ(info.genus, -1);
}

TEST(MeshInfo, CountsDefectsWithoutRepairing) {
  Mesh m = unit_cube();
  m.V.conservativeResize(10, 3);
  m.V.row(8) << 5, 5, 5;  // unused
  m.V.row(9) << 1, 1, 1;  // used by a fin only
  m.F.conservativeResize(15, 3);
  m.F.row(12) = m.F.row(0);   // duplicate
  m.F.row(13) << 1, 1, 2;     // repeated index
  m.F.row(14) << 4, 5, 9;     // fin on edge (4, 5): three faces there
  const MeshInfo info = mesh_info(m);
  EXPECT_EQ(info.faces, 15);
  EXPECT_EQ(info.unused_vertices, 1);
  EXPECT_EQ(info.duplicate_faces, 1);
  EXPECT_EQ(info.degenerate_faces, 1);
  EXPECT_GE(info.non_manifold_edges, 1);
  EXPECT_FALSE(info.closed);
  EXPECT_EQ(info.genus, -1);
}

TEST(MeshInfo, EmptyMeshAndBadIndices) {
  const MeshInfo empty = mesh_info(Mesh{});
  EXPECT_EQ(empty.faces, 0);
  EXPECT_EQ(empty.components, 0);
  EXPECT_TRUE(empty.bbox.isEmpty());
  Mesh m = unit_cube();
  m.F(0, 0) = 8;
  EXPECT_THROW(mesh_info(m), InvalidInput);
}
