#include <cosk/core/errors.h>
#include <cosk/descriptors/compute_geodesic_to_base.h>
#include <cosk/mesh/measures.h>
#include <cosk/synth/implicit.h>
#include <cosk/synth/polygonize.h>
#include <cosk/synth/shapes.h>

#include "descriptors/geodesics_fixtures.h"

#include <gtest/gtest.h>

#include <oneapi/tbb/global_control.h>

#include <cmath>
#include <numbers>

using namespace cosk;

TEST(ComputeGeodesicToBase, ZeroAtTheLowestTipAndLargestAtTheOther) {
  const double L = 1.0, r = 0.3;
  const Mesh capsule = make_capsule(L, r, 0.05);
  const Eigen::VectorXd gb = compute_geodesic_to_base(
      capsule, {.mode = BaseMode::lowest_along_axis, .axis = Vec3::UnitX()});
  ASSERT_EQ(gb.size(), capsule.F.rows());
  const MatX3d c = face_centroids(capsule);
  const double unit = std::sqrt(surface_area(capsule));
  for (Eigen::Index f = 0; f < c.rows(); ++f)
    if (c(f, 0) < -(L + r) + 0.01) {
      EXPECT_LT(gb(f) * unit, 0.05);
    }
  Eigen::Index top = 0;
  gb.maxCoeff(&top);
  EXPECT_GT(c(top, 0), L);
  // The far tip is a meridian away from the base cap (2 % of the extent 2(L + r)): 2L + pi r
  // minus the cap's arc r acos(1 - 0.02 * 2(L + r) / r).
  const double exact = 2 * L + std::numbers::pi * r - r * std::acos(1 - 0.02 * 2 * (L + r) / r);
  EXPECT_NEAR(gb.maxCoeff() * unit, exact, 0.02 * exact);
}

TEST(ComputeGeodesicToBase, GeodesicCentreBaseIsTheMiddleOfACapsule) {
  const Mesh capsule = make_capsule(1.0, 0.3, 0.05);
  const Eigen::VectorXd gb =
      compute_geodesic_to_base(capsule, {.mode = BaseMode::geodesic_centre});
  const MatX3d c = face_centroids(capsule);
  Eigen::Index low = 0, high = 0;
  gb.minCoeff(&low);
  gb.maxCoeff(&high);
  EXPECT_LT(std::abs(c(low, 0)), 0.2);
  EXPECT_GT(std::abs(c(high, 0)), 1.0);
  EXPECT_GE(gb.minCoeff(), 0.0);
}

TEST(ComputeGeodesicToBase, IdenticalAtOneAndTwoThreadsAndInvariantToRigidMotion) {
  const Mesh tripod = make_tripod(1.0, 0.22, 0.07);
  // the orientation-free base (the default lowest_along_axis base moves with the "up" axis)
  const GeodesicToBaseParams centre{.mode = BaseMode::geodesic_centre};
  Eigen::VectorXd one, two;
  {
    oneapi::tbb::global_control limit(oneapi::tbb::global_control::max_allowed_parallelism, 1);
    one = compute_geodesic_to_base(tripod, centre);
  }
  {
    oneapi::tbb::global_control limit(oneapi::tbb::global_control::max_allowed_parallelism, 2);
    two = compute_geodesic_to_base(tripod, centre);
  }
  EXPECT_EQ(one, two);
  const test::Difference d = test::difference(
      test::normalised(one),
      test::normalised(compute_geodesic_to_base(test::moved(tripod), centre)));
  EXPECT_LE(d.mean, 0.01);
  EXPECT_LE(d.p99, 0.05);
}

TEST(ComputeGeodesicToBase, RejectsBadInput) {
  const Mesh sphere = make_icosphere(1);
  EXPECT_THROW(compute_geodesic_to_base(sphere, {.axis = Vec3::Zero()}), InvalidInput);
  EXPECT_THROW(compute_geodesic_to_base(sphere, {.base_fraction = 1.5}), InvalidInput);
  EXPECT_THROW(compute_geodesic_to_base(sphere, {.centre_sample_count = 0}), InvalidInput);
}

// An arch standing on two legs, one foot raised by 0.15 (12 % of the height): without ground
// contacts the base is the lowest 2 % only (the lower foot), so the raised foot is far from the
// base; with ground contacts within 25 % of the height, each foot's own lowest 2 % joins the
// base (the default band, 10 %, is below this foot: see the last lines).
TEST(ComputeGeodesicToBase, GroundContactsPutARaisedFootInTheBase) {
  const auto arch = [](const Vec3& p) {
    using implicit::capsule, implicit::smooth_union;
    const double left = capsule(p, {-0.6, 0.15, 0}, {-0.6, 1.0, 0}, 0.12);
    const double right = capsule(p, {0.6, 0.3, 0}, {0.6, 1.0, 0}, 0.12);
    const double bar = capsule(p, {-0.6, 1.0, 0}, {0.6, 1.0, 0}, 0.15);
    return smooth_union(smooth_union(left, right, 0.05), bar, 0.05);
  };
  const Mesh mesh = polygonize(arch, Eigen::AlignedBox3d(Vec3(-0.9, 0.0, -0.3), Vec3(0.9, 1.2, 0.3)),
                               {.cell_size = 0.03});
  const MatX3d c = face_centroids(mesh);
  const double unit = std::sqrt(surface_area(mesh));
  const auto gb_at_lowest_face_of = [&](const Eigen::VectorXd& gb, double side) {
    Eigen::Index low = -1;
    for (Eigen::Index f = 0; f < c.rows(); ++f)
      if (c(f, 0) * side > 0 && (low < 0 || c(f, 1) < c(low, 1))) low = f;
    return gb(low) * unit;
  };
  const Eigen::VectorXd plain = compute_geodesic_to_base(mesh, {.contact_band = 0.0});
  const Eigen::VectorXd contacts = compute_geodesic_to_base(mesh, {.contact_band = 0.25});
  EXPECT_LT(gb_at_lowest_face_of(plain, -1.0), 0.05);
  EXPECT_GT(gb_at_lowest_face_of(plain, +1.0), 1.5);  // up one leg, across, down the other
  EXPECT_LT(gb_at_lowest_face_of(contacts, -1.0), 0.05);
  EXPECT_LT(gb_at_lowest_face_of(contacts, +1.0), 0.05);
  // a band below the raised foot leaves it out
  EXPECT_GT(gb_at_lowest_face_of(compute_geodesic_to_base(mesh, {.contact_band = 0.05}), +1.0), 1.5);
  EXPECT_THROW(compute_geodesic_to_base(mesh, {.contact_band = 1.5}), InvalidInput);
}
