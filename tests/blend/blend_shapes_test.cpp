#include <cosk/blend/blend_shapes.h>
#include <cosk/core/errors.h>
#include <cosk/mesh/measures.h>
#include <cosk/synth/shapes.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <tuple>

using namespace cosk;

namespace {

double arm_angle(int k) { return 2.0 * std::numbers::pi * k / 3.0 + std::numbers::pi / 2.0; }
Vec3 arm_direction(int k) { return Vec3(std::cos(arm_angle(k)), std::sin(arm_angle(k)), 0.0); }

/// A tripod with its co-skeleton (3 edges per arm, arm k labelled k) and face labels by the
/// nearest arm, rotated by `turn` radians about z.
BlendSource tripod_member(const std::string& name, double arm, double radius, double turn) {
  BlendSource s;
  s.name = name;
  s.mesh = make_tripod(arm, radius, 0.08);
  Skeleton& k = s.coskeleton.skeleton;
  k.nodes.resize(10, 3);
  k.nodes.row(0).setZero();
  k.edges.resize(9, 2);
  s.coskeleton.edge_label.resize(9);
  for (int a = 0; a < 3; ++a)
    for (int i = 1; i <= 3; ++i) {
      const int node = 1 + 3 * a + (i - 1), e = 3 * a + (i - 1);
      k.nodes.row(node) = (arm * i / 3.0) * arm_direction(a).transpose();
      k.edges.row(e) << (i == 1 ? 0 : node - 1), node;
      s.coskeleton.edge_label(e) = a;
    }
  const MatX3d c = face_centroids(s.mesh);
  s.face_label.resize(s.mesh.F.rows());
  for (Eigen::Index f = 0; f < s.mesh.F.rows(); ++f) {
    int best = 0;
    for (int a = 1; a < 3; ++a)
      if (c.row(f).dot(arm_direction(a)) > c.row(f).dot(arm_direction(best))) best = a;
    s.face_label(f) = best;
  }
  const Eigen::Matrix3d r = Eigen::AngleAxisd(turn, Vec3::UnitZ()).toRotationMatrix();
  s.mesh.V = (s.mesh.V * r.transpose()).eval();
  k.nodes = (k.nodes * r.transpose()).eval();
  return s;
}

Vec3 centroid_of(const Mesh& m, const Eigen::VectorXi& label, int l) {
  const MatX3d c = face_centroids(m);
  const Eigen::VectorXd a = face_areas(m);
  Vec3 sum = Vec3::Zero();
  double w = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    if (label(f) == l) {
      sum += a(f) * c.row(f).transpose();
      w += a(f);
    }
  return sum / w;
}

double reach_along(const Mesh& m, const Eigen::VectorXi& label, int l, const Vec3& dir) {
  double reach = -1e300;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    if (label(f) == l)
      for (int c = 0; c < 3; ++c) reach = std::max(reach, m.V.row(m.F(f, c)).dot(dir));
  return reach;
}

}  // namespace

TEST(BlendShapes, PlacesTheDonorPartWhereTheReplacedPartWas) {
  // The donor is bigger and turned by 40 degrees; its arm must come back to the base's arm.
  const std::vector<BlendSource> family = {tripod_member("small", 1.0, 0.2, 0.0),
                                           tripod_member("big", 1.5, 0.3, 0.7)};
  const BlendResult r = blend_shapes(family, {.base = 0, .labels = {1}});
  EXPECT_EQ(r.base, 0);
  EXPECT_EQ(r.base_name, "small");
  ASSERT_EQ(r.parts.size(), 1u);
  EXPECT_EQ(r.parts[0].donor, 1);
  EXPECT_EQ(r.parts[0].donor_name, "big");
  EXPECT_NEAR(r.parts[0].scale, 1.0 / 1.5, 1e-9);
  ASSERT_EQ(r.face_label.size(), r.mesh.F.rows());
  ASSERT_EQ(r.face_source.size(), r.mesh.F.rows());

  const BlendSource& base = family[0];
  const Vec3 was = centroid_of(base.mesh, base.face_label, 1);
  const Vec3 now = centroid_of(r.mesh, r.face_label, 1);
  EXPECT_LT((was - now).norm(), 0.1) << was.transpose() << " vs " << now.transpose();
  const Vec3 dir = arm_direction(1);
  EXPECT_NEAR(reach_along(r.mesh, r.face_label, 1, dir),
              reach_along(base.mesh, base.face_label, 1, dir), 0.05);
  // Kept parts are the base's own faces, untouched.
  int kept = 0, placed = 0;
  for (Eigen::Index f = 0; f < r.mesh.F.rows(); ++f) {
    if (r.face_label(f) == 1) {
      EXPECT_EQ(r.face_source(f), 1);
      ++placed;
    } else {
      EXPECT_EQ(r.face_source(f), 0);
      ++kept;
    }
  }
  EXPECT_EQ(kept, (base.face_label.array() != 1).count());
  EXPECT_EQ(placed, (family[1].face_label.array() == 1).count());
  EXPECT_EQ(placed, r.parts[0].faces);
}

TEST(BlendShapes, SeededChoicesAreReproducible) {
  const std::vector<BlendSource> family = {tripod_member("a", 1.0, 0.2, 0.0),
                                           tripod_member("b", 1.3, 0.25, 0.0),
                                           tripod_member("c", 0.8, 0.2, 0.3)};
  const BlendResult x = blend_shapes(family, {.replace_parts = 2, .seed = 7});
  const BlendResult y = blend_shapes(family, {.replace_parts = 2, .seed = 7});
  EXPECT_EQ(x.base, y.base);
  EXPECT_EQ(x.replaced_labels, y.replaced_labels);
  EXPECT_EQ(x.mesh.V, y.mesh.V);
  EXPECT_EQ(x.mesh.F, y.mesh.F);
  EXPECT_EQ(x.replaced_labels.size(), 2u);
  for (const BlendedPart& p : x.parts) EXPECT_NE(p.donor, x.base);
  // Different seeds explore different blends.
  std::set<std::tuple<int, std::vector<int>, std::vector<int>>> seen;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const BlendResult b = blend_shapes(family, {.seed = seed});
    std::vector<int> donors;
    for (const BlendedPart& p : b.parts) donors.push_back(p.donor);
    seen.emplace(b.base, b.replaced_labels, donors);
  }
  EXPECT_GT(seen.size(), 3u);
}

TEST(BlendShapes, RejectsBadFamilies) {
  const BlendSource a = tripod_member("a", 1.0, 0.2, 0.0);
  EXPECT_THROW(blend_shapes({a}), InvalidInput);
  BlendSource bad = a;
  bad.face_label.resize(3);
  EXPECT_THROW(blend_shapes({a, bad}), InvalidInput);
  EXPECT_THROW(blend_shapes({a, a}, {.base = 2}), InvalidInput);
  EXPECT_THROW(blend_shapes({a, a}, {.replace_parts = 3}), InvalidInput);
  EXPECT_THROW(blend_shapes({a, a}, {.labels = {5}}), InvalidInput);
}
