#include <cosk/core/errors.h>
#include <cosk/descriptors/compute_sdf.h>
#include <cosk/descriptors/normalize_descriptor.h>
#include <cosk/mesh/measures.h>
#include <cosk/synth/shapes.h>

#include "descriptors/descriptor_fixtures.h"
#include "support/test_data.h"

#include <gtest/gtest.h>
#include <oneapi/tbb/global_control.h>

#include <cmath>

using namespace cosk;

namespace {
double median(Eigen::VectorXd v) {
  std::sort(v.data(), v.data() + v.size());
  return v(v.size() / 2);
}
}  // namespace

TEST(ComputeSdf, NarrowConeOnSphereGivesDiameter) {
  const double r = 1.7;
  const Mesh sphere = make_icosphere(4, r);
  const Eigen::VectorXd sdf = compute_sdf(sphere, {.cone_angle = 10.0});
  ASSERT_EQ(sdf.size(), sphere.F.rows());
  // Chord at 5 degrees off the normal: 2 r cos 5deg; faces are planar so allow 1 %.
  EXPECT_NEAR(sdf.minCoeff(), 2 * r, 0.01 * 2 * r);
  EXPECT_NEAR(sdf.maxCoeff(), 2 * r, 0.01 * 2 * r);
}

TEST(ComputeSdf, DefaultConeOnSphereMatchesChordAverage) {
  // A ray at angle t to the inward normal of a sphere travels 2 r cos t. Rays uniform in solid
  // angle over the 60-degree cap, weighted by cos t: E[cos^2] / E[cos] = (7/12) / (3/4) = 7/9.
  const double r = 0.8;
  const Mesh sphere = make_icosphere(4, r);
  const Eigen::VectorXd plain = compute_sdf(sphere, {.reject_outliers = false});
  EXPECT_NEAR(plain.mean(), 2 * r * 7.0 / 9.0, 0.02 * 2 * r);
  // Outlier rejection keeps the rays near the median: still inside (r, 2 r).
  const Eigen::VectorXd robust = compute_sdf(sphere);
  EXPECT_GT(robust.minCoeff(), r);
  EXPECT_LT(robust.maxCoeff(), 2 * r);
}

TEST(ComputeSdf, CapsuleCylinderIsTwiceTheRadius) {
  // Polygonised faces tilt by a few degrees off the radial direction, so compare each face with
  // the exact chord of the ideal cylinder along its own inward normal (2 r for a radial normal).
  const double r = 0.3, half = 1.0;
  const Mesh capsule = make_capsule(half, r, 0.03);
  const Eigen::VectorXd sdf = compute_sdf(capsule, {.cone_angle = 10.0});
  const MatX3d c = face_centroids(capsule), n = face_normals(capsule);
  int count = 0;
  double ratio = 0, mean = 0;
  for (Eigen::Index f = 0; f < c.rows(); ++f) {
    if (std::abs(c(f, 0)) > half - r) continue;
    // |p + t d|^2 = r^2 in the yz plane, p on the surface: t = -2 p.d / |d|^2.
    const Eigen::Vector2d p(c(f, 1), c(f, 2)), d(-n(f, 1), -n(f, 2));
    const double chord = -2.0 * p.dot(d) / d.squaredNorm();
    ratio += sdf(f) / chord;
    mean += sdf(f);
    ++count;
  }
  ASSERT_GT(count, 100);
  EXPECT_NEAR(ratio / count, 1.0, 0.02);
  EXPECT_NEAR(mean / count, 2 * r, 0.06 * 2 * r);
  // With the default cone, the tube is still about its diameter (longer rays along the axis,
  // shorter ones across, outliers rejected).
  const Eigen::VectorXd wide = compute_sdf(capsule);
  EXPECT_GT(median(wide), 1.2 * r);
  EXPECT_LT(median(wide), 2.5 * r);
}

TEST(ComputeSdf, ScalesWithTheMesh) {
  const Mesh tripod = make_tripod(1.0, 0.22, 0.06);
  const Eigen::VectorXd a = compute_sdf(tripod);
  const Eigen::VectorXd b = compute_sdf(cosk::test::rigid_scaled(tripod, 2.5));
  EXPECT_NEAR(b.mean() / a.mean(), 2.5, 0.01);
}

TEST(ComputeSdf, NormalisedUnchangedByRigidMotionAndScaling) {
  const auto paths = cosk::test::psb_meshes("FourLeg", {381});
  std::vector<Mesh> meshes = {make_tripod(1.0, 0.22, 0.05)};
  if (paths) meshes.push_back(cosk::test::load_off(paths->front()));
  for (const Mesh& mesh : meshes) {
    const Mesh moved = cosk::test::rigid_scaled(mesh);
    const auto a = normalize_descriptor(compute_sdf(mesh), face_areas(mesh));
    const auto b = normalize_descriptor(compute_sdf(moved), face_areas(moved));
    const auto s = cosk::test::diff_stats(a, b);
    EXPECT_LE(s.mean, 0.01) << mesh.F.rows() << " faces";
    EXPECT_LE(s.p99, 0.05) << mesh.F.rows() << " faces";
  }
}

TEST(ComputeSdf, IdenticalAtOneAndTwoThreads) {
  const Mesh tripod = make_tripod(1.0, 0.22, 0.05);
  Eigen::VectorXd one, two;
  {
    oneapi::tbb::global_control limit(oneapi::tbb::global_control::max_allowed_parallelism, 1);
    one = compute_sdf(tripod, {.smoothing_rings = 1});
  }
  {
    oneapi::tbb::global_control limit(oneapi::tbb::global_control::max_allowed_parallelism, 2);
    two = compute_sdf(tripod, {.smoothing_rings = 1});
  }
  ASSERT_EQ(one.size(), two.size());
  EXPECT_EQ(one, two);
}

TEST(ComputeSdf, SmoothingKeepsValuesWithinRange) {
  const Mesh tripod = make_tripod(1.0, 0.22, 0.06);
  const Eigen::VectorXd raw = compute_sdf(tripod);
  const Eigen::VectorXd smooth = compute_sdf(tripod, {.smoothing_rings = 2});
  EXPECT_GE(smooth.minCoeff(), raw.minCoeff() - 1e-12);
  EXPECT_LE(smooth.maxCoeff(), raw.maxCoeff() + 1e-12);
  EXPECT_NE(raw, smooth);
}

TEST(ComputeSdf, InsideOutMeshThrowsSolverError) {
  Mesh sphere = make_icosphere(2);
  sphere.F.col(1).swap(sphere.F.col(2));  // normals now point inwards: rays leave the shape
  EXPECT_THROW(compute_sdf(sphere, {.name = "flipped"}), SolverError);
}

TEST(ComputeSdf, BadInputThrowsInvalidInput) {
  EXPECT_THROW(compute_sdf(Mesh{}), InvalidInput);
  Mesh bad = make_icosphere(1);
  bad.F(0, 0) = 9999;
  EXPECT_THROW(compute_sdf(bad), InvalidInput);
  EXPECT_THROW(compute_sdf(make_icosphere(1), {.rays = 0}), InvalidInput);
  EXPECT_THROW(compute_sdf(make_icosphere(1), {.cone_angle = 180}), InvalidInput);
  try {
    compute_sdf(Mesh{}, {.name = "empty.off"});
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("empty.off"), std::string::npos);
  }
}
