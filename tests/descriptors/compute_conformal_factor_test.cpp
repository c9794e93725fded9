#include <cosk/core/errors.h>
#include <cosk/descriptors/compute_conformal_factor.h>
#include <cosk/descriptors/normalize_descriptor.h>
#include <cosk/mesh/measures.h>
#include <cosk/synth/shapes.h>

#include "descriptors/descriptor_fixtures.h"
#include "support/test_data.h"

#include <gtest/gtest.h>
#include <oneapi/tbb/global_control.h>

using namespace cosk;

TEST(ComputeConformalFactor, SphereIsNearlyConstantWithZeroMean) {
  // A sphere already has uniform curvature: nothing to flatten.
  const Mesh sphere = make_icosphere(4, 2.0);
  const Eigen::VectorXd cf = compute_conformal_factor(sphere);
  ASSERT_EQ(cf.size(), sphere.F.rows());
  EXPECT_TRUE(cf.allFinite());
  EXPECT_NEAR(cf.dot(face_areas(sphere)) / surface_area(sphere), 0.0, 1e-3);
  EXPECT_LT(cf.maxCoeff() - cf.minCoeff(), 0.05);
}

TEST(ComputeConformalFactor, CapsIsLowerThanCylinder) {
  // The capsule's curvature sits on its caps only: flattening shrinks them relative to the tube.
  const double half = 1.0, r = 0.3;
  const Mesh capsule = make_capsule(half, r, 0.04);
  const Eigen::VectorXd cf = compute_conformal_factor(capsule);
  const MatX3d c = face_centroids(capsule);
  double caps = 0, tube = 0;
  int n_caps = 0, n_tube = 0;
  for (Eigen::Index f = 0; f < c.rows(); ++f) {
    if (std::abs(c(f, 0)) > half + 0.5 * r) caps += cf(f), ++n_caps;
    if (std::abs(c(f, 0)) < 0.5 * half) tube += cf(f), ++n_tube;
  }
  ASSERT_GT(n_caps, 20);
  ASSERT_GT(n_tube, 20);
  EXPECT_LT(caps / n_caps, tube / n_tube - 0.1);
}

TEST(ComputeConformalFactor, NormalisedUnchangedByRigidMotionAndScaling) {
  const auto paths = cosk::test::psb_meshes("Human", {1});
  std::vector<Mesh> meshes = {make_tripod(1.0, 0.22, 0.05)};
  if (paths) meshes.push_back(cosk::test::load_off(paths->front()));
  for (const Mesh& mesh : meshes) {
    const Mesh moved = cosk::test::rigid_scaled(mesh);
    const auto a = normalize_descriptor(compute_conformal_factor(mesh), face_areas(mesh));
    const auto b = normalize_descriptor(compute_conformal_factor(moved), face_areas(moved));
    const auto s = cosk::test::diff_stats(a, b);
    EXPECT_LE(s.mean, 0.01) << mesh.F.rows() << " faces";
    EXPECT_LE(s.p99, 0.05) << mesh.F.rows() << " faces";
  }
}

TEST(ComputeConformalFactor, IdenticalAtOneAndTwoThreads) {
  const Mesh tripod = make_tripod(1.0, 0.22, 0.06);
  Eigen::VectorXd one, two;
  {
    oneapi::tbb::global_control limit(oneapi::tbb::global_control::max_allowed_parallelism, 1);
    one = compute_conformal_factor(tripod);
  }
  {
    oneapi::tbb::global_control limit(oneapi::tbb::global_control::max_allowed_parallelism, 2);
    two = compute_conformal_factor(tripod);
  }
  EXPECT_EQ(one, two);
}

TEST(ComputeConformalFactor, DisconnectedMeshThrowsSolverError) {
  const Mesh a = make_icosphere(2, 1.0), b = make_icosphere(2, 0.5, Vec3(3, 0, 0));
  Mesh both;
  both.V.resize(a.V.rows() + b.V.rows(), 3);
  both.V << a.V, b.V;
  both.F.resize(a.F.rows() + b.F.rows(), 3);
  both.F << a.F, (b.F.array() + static_cast<int>(a.V.rows())).matrix();
  try {
    compute_conformal_factor(both, {.name = "two.off"});
    ADD_FAILURE() << "no exception";
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("two.off"), std::string::npos);
  }
}

TEST(ComputeConformalFactor, BadInputThrowsInvalidInput) {
  EXPECT_THROW(compute_conformal_factor(Mesh{}), InvalidInput);
  Mesh bad = make_icosphere(1);
  bad.V(0, 0) = std::nan("");
  EXPECT_THROW(compute_conformal_factor(bad), InvalidInput);
}
