#include <cosk/core/errors.h>
#include <cosk/descriptors/compute_agd.h>
#include <cosk/descriptors/compute_geodesic_descriptors.h>
#include <cosk/descriptors/compute_geodesic_to_base.h>
#include <cosk/descriptors/compute_shape_context.h>
#include <cosk/mesh/measures.h>
#include <cosk/synth/shapes.h>

#include "descriptors/geodesics_fixtures.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <oneapi/tbb/global_control.h>

#include <cmath>

using namespace cosk;

namespace {

// Tripod parts: 0 = centre (within 0.35 of the origin), 1 = arm shafts, 2 = arm tips.
Eigen::VectorXi tripod_parts(const Mesh& tripod) {
  const MatX3d c = face_centroids(tripod);
  Eigen::VectorXi part(c.rows());
  for (Eigen::Index f = 0; f < c.rows(); ++f) {
    const double r = c.row(f).norm();
    part(f) = r < 0.35 ? 0 : (r < 0.9 ? 1 : 2);
  }
  return part;
}

}  // namespace

TEST(ComputeShapeContext, FiniteBoundedAndVarying) {
  const Mesh tripod = make_tripod(1.0, 0.22, 0.06);
  for (auto reduction : {ShapeContextReduction::entropy, ShapeContextReduction::peak,
                         ShapeContextReduction::mean_cosine}) {
    const Eigen::VectorXd sc = compute_shape_context(tripod, {.reduction = reduction});
    ASSERT_EQ(sc.size(), tripod.F.rows());
    EXPECT_TRUE(sc.allFinite());
    EXPECT_GE(sc.minCoeff(), -1.0);
    EXPECT_LE(sc.maxCoeff(), 1.0);
    EXPECT_GT(std::sqrt((sc.array() - sc.mean()).square().mean()), 0.01);
  }
  const Eigen::VectorXd entropy = compute_shape_context(tripod);
  EXPECT_GE(entropy.minCoeff(), 0.0);
}

TEST(ComputeShapeContext, SeparatesThePartsOfATripod) {
  const Mesh tripod = make_tripod(1.0, 0.22, 0.06);
  const Eigen::VectorXi part = tripod_parts(tripod);
  const Eigen::VectorXd sc = compute_shape_context(tripod);
  // The labels (centre / shaft / tip) explain a good share of SC's variance (about 0.25; a
  // descriptor independent of the parts explains ~0).
  EXPECT_GT(test::explained_variance(sc, part), 0.15);
}

TEST(ComputeShapeContext, CarriesPartInformationOnPrincetonHumans) {
  const auto dir = test::psb_category("Human");
  COSK_SKIP_WITHOUT(dir, "Princeton Human");
  for (int id : {1, 16}) {
    const Mesh mesh = test::read_off_for_test(*dir / "off" / (std::to_string(id) + ".off"));
    const Eigen::VectorXi label = test::read_seg_for_test(
        *dir / "seg" / std::to_string(id) / (std::to_string(id) + "_0.seg"));
    ASSERT_EQ(label.size(), mesh.F.rows());
    EXPECT_GT(test::explained_variance(compute_shape_context(mesh), label), 0.2) << id;
  }
}

TEST(ComputeShapeContext, IdenticalAtOneAndTwoThreads) {
  const Mesh tripod = make_tripod(1.0, 0.22, 0.07);
  Eigen::VectorXd one, two;
  {
    oneapi::tbb::global_control limit(oneapi::tbb::global_control::max_allowed_parallelism, 1);
    one = compute_shape_context(tripod);
  }
  {
    oneapi::tbb::global_control limit(oneapi::tbb::global_control::max_allowed_parallelism, 2);
    two = compute_shape_context(tripod);
  }
  EXPECT_EQ(one, two);
}

TEST(ComputeShapeContext, InvariantToRigidMotionAndScale) {
  const Mesh tripod = make_tripod(1.0, 0.22, 0.06);
  const test::Difference d =
      test::difference(test::normalised(compute_shape_context(tripod)),
                       test::normalised(compute_shape_context(test::moved(tripod))));
  EXPECT_LE(d.mean, 0.01);
  EXPECT_LE(d.p99, 0.05);
}

TEST(ComputeShapeContext, InvariantToRigidMotionAndScaleOnPrincetonMeshes) {
  const auto paths = test::psb_meshes("Teddy", {167});
  COSK_SKIP_WITHOUT(paths, "Princeton Teddy");
  const Mesh mesh = test::read_off_for_test(paths->front());
  // The orientation-free base: an axis-based base (the default) moves with the rotation.
  const GeodesicDescriptorsParams params{.base_mode = BaseMode::geodesic_centre};
  const GeodesicDescriptors a = compute_geodesic_descriptors(mesh, params);
  const GeodesicDescriptors b = compute_geodesic_descriptors(test::moved(mesh), params);
  for (const auto& [x, y] : {std::pair{&a.sc, &b.sc}, std::pair{&a.agd, &b.agd},
                             std::pair{&a.gb, &b.gb}}) {
    const test::Difference d = test::difference(test::normalised(*x), test::normalised(*y));
    EXPECT_LE(d.mean, 0.01);
    EXPECT_LE(d.p99, 0.05);
  }
}

TEST(ComputeShapeContext, RejectsBadInput) {
  const Mesh sphere = make_icosphere(1);
  EXPECT_THROW(compute_shape_context(sphere, {.sample_count = 0}), InvalidInput);
  EXPECT_THROW(compute_shape_context(sphere, {.distance_bins = 0}), InvalidInput);
  EXPECT_THROW(compute_shape_context(sphere, {.min_radius = 2.0, .max_radius = 1.0}), InvalidInput);
}

TEST(ComputeGeodesicDescriptors, MatchesTheSingleSteps) {
  const Mesh tripod = make_tripod(1.0, 0.22, 0.07);
  const GeodesicDescriptors all = compute_geodesic_descriptors(tripod, {.sample_count = 64});
  const Eigen::VectorXd agd = compute_agd(tripod, {.sample_count = 64});
  const Eigen::VectorXd gb = compute_geodesic_to_base(tripod, {.centre_sample_count = 64});
  const Eigen::VectorXd sc = compute_shape_context(tripod, {.sample_count = 64});
  EXPECT_LT((all.agd - agd).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((all.gb - gb).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((all.sc - sc).cwiseAbs().maxCoeff(), 1e-12);
}
