#include <cosk/core/errors.h>
#include <cosk/descriptors/compute_agd.h>
#include <cosk/mesh/measures.h>
#include <cosk/synth/shapes.h>

#include "descriptors/geodesics_fixtures.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <oneapi/tbb/global_control.h>

#include <cmath>

using namespace cosk;

namespace {

// Mean of `value` over faces whose centroid satisfies `pick`.
template <class Pick>
double mean_where(const Mesh& mesh, const Eigen::VectorXd& value, Pick pick) {
  const MatX3d c = face_centroids(mesh);
  double sum = 0.0;
  int n = 0;
  for (Eigen::Index f = 0; f < c.rows(); ++f)
    if (pick(Vec3(c.row(f).transpose()))) {
      sum += value(f);
      ++n;
    }
  EXPECT_GT(n, 0);
  return sum / n;
}

Eigen::VectorXd at_threads(int threads, auto&& body) {
  oneapi::tbb::global_control limit(oneapi::tbb::global_control::max_allowed_parallelism,
                                    static_cast<size_t>(threads));
  return body();
}

}  // namespace

TEST(ComputeAgd, LargerAtTheExtremitiesThanAtTheCentreOfACapsule) {
  const Mesh capsule = make_capsule(1.0, 0.3, 0.06);
  const Eigen::VectorXd agd = compute_agd(capsule);
  ASSERT_EQ(agd.size(), capsule.F.rows());
  EXPECT_TRUE(agd.allFinite());
  const double tips = mean_where(capsule, agd, [](const Vec3& p) { return std::abs(p.x()) > 1.1; });
  const double centre = mean_where(capsule, agd, [](const Vec3& p) { return std::abs(p.x()) < 0.1; });
  EXPECT_GT(tips, 1.5 * centre);
  // Exact AGD on a capsule is symmetric: both tips agree.
  const double left = mean_where(capsule, agd, [](const Vec3& p) { return p.x() < -1.1; });
  const double right = mean_where(capsule, agd, [](const Vec3& p) { return p.x() > 1.1; });
  EXPECT_NEAR(left, right, 0.03 * tips);
}

TEST(ComputeAgd, IsConstantOnASphere) {
  const Mesh sphere = make_icosphere(4);
  const Eigen::VectorXd agd = compute_agd(sphere);
  // Exact: mean great-circle distance on the unit sphere is pi/2, area 4 pi.
  const double expected = (std::acos(-1.0) / 2) / std::sqrt(surface_area(sphere));
  EXPECT_NEAR(agd.mean(), expected, 0.02 * expected);
  EXPECT_LT((agd.array() - agd.mean()).abs().maxCoeff(), 0.03 * expected);
}

TEST(ComputeAgd, IdenticalAtOneAndTwoThreads) {
  const Mesh tripod = make_tripod(1.0, 0.22, 0.07);
  const Eigen::VectorXd one = at_threads(1, [&] { return compute_agd(tripod); });
  const Eigen::VectorXd two = at_threads(2, [&] { return compute_agd(tripod); });
  EXPECT_EQ(one, two);
}

TEST(ComputeAgd, InvariantToRigidMotionAndScale) {
  const Mesh tripod = make_tripod(1.0, 0.22, 0.06);
  const Eigen::VectorXd a = compute_agd(tripod);
  const Eigen::VectorXd b = compute_agd(test::moved(tripod));
  // Raw values are already scale free (divided by sqrt(area)).
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 0.02 * a.maxCoeff());
  const test::Difference d = test::difference(test::normalised(a), test::normalised(b));
  EXPECT_LE(d.mean, 0.01);
  EXPECT_LE(d.p99, 0.05);
}

TEST(ComputeAgd, InvariantToRigidMotionAndScaleOnPrincetonMeshes) {
  const auto paths = test::psb_meshes("FourLeg", {381, 390});
  COSK_SKIP_WITHOUT(paths, "Princeton FourLeg");
  for (const auto& path : *paths) {
    const Mesh mesh = test::read_off_for_test(path);
    const test::Difference d = test::difference(test::normalised(compute_agd(mesh)),
                                                test::normalised(compute_agd(test::moved(mesh))));
    EXPECT_LE(d.mean, 0.01) << path;
    EXPECT_LE(d.p99, 0.05) << path;
  }
}

TEST(ComputeAgd, RejectsBadInput) {
  EXPECT_THROW(compute_agd(make_icosphere(1), {.sample_count = 0}), InvalidInput);
  EXPECT_THROW(compute_agd(Mesh{}), InvalidInput);
}
