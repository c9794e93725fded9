// validate_mesh: clean meshes pass unchanged in substance, documented repairs happen, every
// defect is rejected with InvalidInput naming the shape and the defect with its count.

#include <cosk/core/errors.h>
#include <cosk/io/read_mesh.h>
#include <cosk/mesh/measures.h>
#include <cosk/mesh/mesh_info.h>
#include <cosk/mesh/topology.h>
#include <cosk/mesh/validate_mesh.h>
#include <cosk/mesh/validate_mesh_mapped.h>
#include <cosk/synth/shapes.h>

#include "support/test_data.h"

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>

using namespace cosk;

namespace {

/// Every edge has two faces traversing it in opposite directions.
bool consistently_oriented_closed(const Mesh& m) {
  std::map<std::pair<int, int>, int> directed;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    for (int c = 0; c < 3; ++c) ++directed[{m.F(f, c), m.F(f, (c + 1) % 3)}];
  for (const auto& [edge, n] : directed)
    if (n != 1 || !directed.count({edge.second, edge.first})) return false;
  return true;
}

void expect_valid_surface(const Mesh& m) {
  EXPECT_TRUE(consistently_oriented_closed(m));
  EXPECT_GT(signed_volume(m), 0.0);
  EXPECT_EQ(component_count(m), 1);
  const MeshInfo info = mesh_info(m);
  EXPECT_EQ(info.unused_vertices, 0);
  EXPECT_EQ(info.non_manifold_vertices, 0);
  EXPECT_EQ(info.duplicate_faces, 0);
  EXPECT_TRUE(info.closed);
}

void expect_rejected(const Mesh& m, const std::string& phrase, const ValidateParams& params = {}) {
  try {
    (void)validate_mesh(m, "shape.off", params);
    ADD_FAILURE() << "accepted; expected: " << phrase;
  } catch (const InvalidInput& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("shape.off: ", 0), 0u) << what;
    EXPECT_NE(what.find(phrase), std::string::npos) << what << "\n  expected: " << phrase;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type: " << e.what();
  }
}

Mesh append(const Mesh& a, const Mesh& b) {
  Mesh m;
  m.V.resize(a.V.rows() + b.V.rows(), 3);
  m.V << a.V, b.V;
  m.F.resize(a.F.rows() + b.F.rows(), 3);
  m.F << a.F, (b.F.array() + static_cast<int>(a.V.rows())).matrix();
  return m;
}

Mesh drop_faces(const Mesh& m, const std::set<int>& drop) {
  Mesh out;
  out.V = m.V;
  out.F.resize(m.F.rows() - static_cast<Eigen::Index>(drop.size()), 3);
  Eigen::Index r = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    if (!drop.count(static_cast<int>(f))) out.F.row(r++) = m.F.row(f);
  return out;
}

Mesh tetrahedron() {
  Mesh m;
  m.V.resize(4, 3);
  m.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  m.F.resize(4, 3);
  m.F << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
  return m;
}

}  // namespace

TEST(ValidateMesh, KeepsACleanMesh) {
  const Mesh sphere = make_icosphere(3);
  const Mesh clean = validate_mesh(sphere, "sphere");
  EXPECT_EQ(clean.V, sphere.V);
  EXPECT_EQ(clean.F, sphere.F);
  expect_valid_surface(clean);
}

TEST(ValidateMesh, IsIdempotent) {
  Mesh m = make_icosphere(2);
  m.F.col(1).swap(m.F.col(2));
  const Mesh once = validate_mesh(m, "m");
  const Mesh twice = validate_mesh(once, "m");
  EXPECT_EQ(once.V, twice.V);
  EXPECT_EQ(once.F, twice.F);
}

TEST(ValidateMesh, FlipsAnInsideOutMesh) {
  Mesh m = make_icosphere(2);
  m.F.col(1).swap(m.F.col(2));
  ASSERT_LT(signed_volume(m), 0.0);
  const Mesh clean = validate_mesh(m, "m");
  expect_valid_surface(clean);
  EXPECT_NEAR(signed_volume(clean), -signed_volume(m), 1e-12);
}

TEST(ValidateMesh, MakesInconsistentOrientationConsistent) {
  Mesh m = make_torus(1.0, 0.35, 0.12);
  std::mt19937 random(3);
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    if (random() % 2) std::swap(m.F(f, 1), m.F(f, 2));
  ASSERT_FALSE(consistently_oriented_closed(m));
  const Mesh clean = validate_mesh(m, "torus");
  expect_valid_surface(clean);
  EXPECT_EQ(mesh_info(clean).genus, 1);
}

TEST(ValidateMesh, DropsRepeatedIndexAndDuplicateFaces) {
  const Mesh sphere = make_icosphere(2);
  Mesh m = sphere;
  m.F.conservativeResize(m.F.rows() + 3, 3);
  const auto n = sphere.F.rows();
  m.F.row(n) = sphere.F.row(5);                                        // duplicate
  m.F.row(n + 1) << sphere.F(7, 0), sphere.F(7, 2), sphere.F(7, 1);    // reversed duplicate
  m.F.row(n + 2) << sphere.F(9, 0), sphere.F(9, 0), sphere.F(9, 1);    // repeated index
  const Mesh clean = validate_mesh(m, "m");
  EXPECT_EQ(clean.F, sphere.F);  // the first of each duplicate group is kept, in order
  expect_valid_surface(clean);
}

TEST(ValidateMesh, DropsUnusedVerticesKeepingOrder) {
  const Mesh sphere = make_icosphere(1);
  Mesh m;
  m.V.resize(sphere.V.rows() + 2, 3);
  m.V << Eigen::RowVector3d(9, 9, 9), sphere.V, Eigen::RowVector3d(-9, 9, 9);
  m.F = (sphere.F.array() + 1).matrix();
  const Mesh clean = validate_mesh(m, "m");
  EXPECT_EQ(clean.V, sphere.V);
  EXPECT_EQ(clean.F, sphere.F);
}

TEST(ValidateMesh, MergesExactlyCoincidentVertices) {
  const Mesh sphere = make_icosphere(2);
  Mesh soup;  // every face with its own three vertices
  soup.V.resize(3 * sphere.F.rows(), 3);
  soup.F.resize(sphere.F.rows(), 3);
  for (Eigen::Index f = 0; f < sphere.F.rows(); ++f)
    for (int c = 0; c < 3; ++c) {
      soup.V.row(3 * f + c) = sphere.V.row(sphere.F(f, c));
      soup.F(f, c) = static_cast<int>(3 * f + c);
    }
  const Mesh clean = validate_mesh(soup, "soup");
  EXPECT_EQ(clean.V.rows(), sphere.V.rows());
  EXPECT_EQ(clean.F.rows(), sphere.F.rows());
  expect_valid_surface(clean);
  expect_rejected(soup, "components", {.merge_coincident_vertices = false});
}

TEST(ValidateMesh, RejectsOpenMeshWithBoundaryCount) {
  const Mesh m = drop_faces(make_icosphere(2), {0});
  expect_rejected(m, "open mesh, 3 boundary edges in 1 hole");
  const Mesh two_holes = drop_faces(make_icosphere(2), {0, 100});
  expect_rejected(two_holes, "open mesh, 6 boundary edges in 2 holes");
}

TEST(ValidateMesh, FillsSmallHolesWhenAsked) {
  const Mesh sphere = make_icosphere(2);
  // Remove the fan around vertex 0 (5 faces): a 5-edge hole. Remove face 200: a 3-edge hole.
  std::set<int> fan;
  for (Eigen::Index f = 0; f < sphere.F.rows(); ++f)
    if ((sphere.F.row(f).array() == 0).any()) fan.insert(static_cast<int>(f));
  ASSERT_EQ(fan.size(), 5u);
  std::set<int> drop = fan;
  drop.insert(200);
  const Mesh holed = drop_faces(sphere, drop);
  expect_rejected(holed, "open mesh, 8 boundary edges in 2 holes");
  expect_rejected(holed, "more than max_hole_edges", {.max_hole_edges = 4});
  const Mesh filled = validate_mesh(holed, "holed", {.max_hole_edges = 5});
  expect_valid_surface(filled);
  EXPECT_EQ(euler_characteristic(filled), 2);
  EXPECT_EQ(filled.F.rows(), sphere.F.rows() - 6 + 5 + 1);
}

TEST(ValidateMesh, RejectsSeveralComponentsUnlessKeepingTheLargest) {
  const Mesh big = make_icosphere(2), small = make_icosphere(1, 0.3, Vec3(5, 0, 0));
  const Mesh both = append(small, big);
  expect_rejected(both, "2 components (the largest has 320 of 400 faces)");
  const Mesh kept = validate_mesh(both, "both", {.keep_largest_component = true});
  EXPECT_EQ(kept.F.rows(), big.F.rows());
  EXPECT_EQ(kept.V, big.V);
  expect_valid_surface(kept);
}

TEST(ValidateMesh, RejectsNonManifoldEdges) {
  Mesh m = tetrahedron();
  m.V.conservativeResize(5, 3);
  m.V.row(4) << 1, 1, 1;
  m.F.conservativeResize(5, 3);
  m.F.row(4) << 1, 2, 4;  // a fin on edge (1, 2)
  expect_rejected(m, "non-manifold: 1 edge shared by more than 2 faces");
}

TEST(ValidateMesh, RejectsNonManifoldVertices) {
  Mesh b = tetrahedron();
  b.V = -b.V;  // a mirrored tetrahedron sharing vertex 0 (the origin)
  const Mesh m = append(tetrahedron(), b);  // merging the two origins makes a bow-tie vertex
  expect_rejected(m, "non-manifold: 1 vertex");
}

TEST(ValidateMesh, RejectsNonOrientableSurfaces) {
  Mesh mobius;
  mobius.V.resize(6, 3);
  mobius.V << 0, 1, 0, 1, 1, 0, 2, 1, 0.5, 0, 0, 0, 1, 0, 0, 2, 0, -0.5;
  mobius.F.resize(6, 3);
  mobius.F << 0, 3, 4, 0, 4, 1, 1, 4, 5, 1, 5, 2, 2, 5, 0, 2, 0, 3;
  expect_rejected(mobius, "non-orientable");
}

TEST(ValidateMesh, RejectsDegenerateAndFlatInput) {
  Mesh m;
  m.V.resize(3, 3);
  m.V << 0, 0, 0, 1, 0, 0, 2, 0, 0;
  m.F.resize(2, 3);
  m.F << 0, 1, 2, 0, 2, 1;
  expect_rejected(m, "zero area");
  m.F << 0, 0, 1, 1, 2, 2;
  expect_rejected(m, "all 2 faces are degenerate");
  Mesh flat = tetrahedron();
  flat.V.row(3) << 1, 1, 0;
  expect_rejected(flat, "encloses no volume");
}

TEST(ValidateMesh, RejectsBadValuesAndEmptyMeshes) {
  Mesh m = tetrahedron();
  m.V(2, 1) = std::numeric_limits<double>::quiet_NaN();
  expect_rejected(m, "vertex 2 has a NaN");
  m = tetrahedron();
  m.F(3, 2) = 4;
  expect_rejected(m, "face 3: vertex index 4 out of range [0, 4)");
  m.F(3, 2) = -1;
  expect_rejected(m, "out of range");
  expect_rejected(Mesh{}, "no vertices");
  m = tetrahedron();
  m.F.resize(0, 3);
  expect_rejected(m, "no faces");
  expect_rejected(tetrahedron(), "more than the limit", {.max_faces = 3});
}

TEST(ValidateMesh, AcceptsPrincetonMeshes) {
  for (const auto& [category, ids] : std::vector<std::pair<std::string, std::vector<int>>>{
           {"FourLeg", {381, 390}}, {"Human", {1, 12}}, {"Chair", {101}}, {"Plier", {201, 215}}}) {
    const auto meshes = test::psb_meshes(category, ids);
    COSK_SKIP_WITHOUT(meshes, "Princeton " + category);
    for (const auto& path : *meshes) {
      SCOPED_TRACE(path.string());
      const Mesh raw = read_mesh(path);
      const Mesh clean = validate_mesh(raw, path.filename().string());
      expect_valid_surface(clean);
      EXPECT_GE(clean.F.rows(), raw.F.rows() - raw.F.rows() / 100);
    }
  }
}

TEST(ValidateMeshMapped, MapsOutputFacesAndVerticesToTheInput) {
  const Mesh sphere = make_icosphere(2);
  Mesh m;
  m.V.resize(sphere.V.rows() + 1, 3);
  m.V << Eigen::RowVector3d(9, 9, 9), sphere.V;  // vertex 0 unused
  m.F.resize(sphere.F.rows() + 2, 3);
  m.F << (sphere.F.topRows(10).array() + 1).matrix(), Eigen::RowVector3i(1, 1, 2),
      (sphere.F.row(3).array() + 1).matrix(), (sphere.F.bottomRows(sphere.F.rows() - 10).array() + 1).matrix();
  const ValidatedMesh r = validate_mesh_mapped(m, "m");
  EXPECT_EQ(r.mesh.F, validate_mesh(m, "m").F);
  ASSERT_EQ(r.face_source.size(), sphere.F.rows());
  for (Eigen::Index f = 0; f < r.face_source.size(); ++f) {
    const int src = r.face_source(f);
    ASSERT_GE(src, 0);
    for (int c = 0; c < 3; ++c)  // same vertex set as its source face
      EXPECT_EQ(r.vertex_source(r.mesh.F(f, c)) == m.F(src, 0) || r.vertex_source(r.mesh.F(f, c)) == m.F(src, 1) ||
                    r.vertex_source(r.mesh.F(f, c)) == m.F(src, 2),
                true);
  }
  EXPECT_EQ(r.face_source(10), 12);  // faces 10 (repeated index) and 11 (duplicate) dropped
  for (Eigen::Index v = 0; v < r.vertex_source.size(); ++v) EXPECT_EQ(r.vertex_source(v), v + 1);
}

TEST(ValidateMeshMapped, MarksHoleFillingFacesAndVertices) {
  const Mesh sphere = make_icosphere(2);
  std::set<int> fan;
  for (Eigen::Index f = 0; f < sphere.F.rows(); ++f)
    if ((sphere.F.row(f).array() == 0).any()) fan.insert(static_cast<int>(f));
  const ValidatedMesh r = validate_mesh_mapped(drop_faces(sphere, fan), "holed", {.max_hole_edges = 6});
  EXPECT_EQ((r.face_source.array() < 0).count(), 5);
  EXPECT_EQ((r.vertex_source.array() < 0).count(), 1);
  EXPECT_EQ(r.face_source.tail(5).minCoeff(), -1);
}
