#include <cosk/core/errors.h>
#include <cosk/descriptors/heat_geodesics.h>
#include <cosk/synth/shapes.h>

#include <gtest/gtest.h>

#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

using namespace cosk;

namespace {

int nearest_vertex(const Mesh& mesh, const Vec3& p) {
  Eigen::Index best = 0;
  (mesh.V.rowwise() - p.transpose()).rowwise().squaredNorm().minCoeff(&best);
  return static_cast<int>(best);
}

struct Errors {
  double mean_relative;  // mean |d - exact| / exact over vertices farther than `skip`
  double max_over_diameter;  // max |d - exact| / max exact
};

Errors compare(const Eigen::VectorXd& d, const Eigen::VectorXd& exact, double skip) {
  double sum = 0.0, worst = 0.0;
  int n = 0;
  for (Eigen::Index v = 0; v < d.size(); ++v) {
    worst = std::max(worst, std::abs(d(v) - exact(v)));
    if (exact(v) > skip) {
      sum += std::abs(d(v) - exact(v)) / exact(v);
      ++n;
    }
  }
  return {sum / n, worst / exact.maxCoeff()};
}

// Exact distance on a capsule from its pole at (-(L + r), 0, 0): the meridian arc length.
double capsule_pole_distance(const Vec3& p, double L, double r) {
  const double radial = std::hypot(p.y(), p.z());
  if (p.x() < -L) return r * std::atan2(radial, -L - p.x());
  if (p.x() > L) return r * std::numbers::pi / 2 + 2 * L + r * std::atan2(p.x() - L, radial);
  return r * std::numbers::pi / 2 + (p.x() + L);
}

}  // namespace

TEST(HeatGeodesics, MatchesGreatCircleDistanceOnSphere) {
  const Mesh sphere = make_icosphere(5);  // 20480 faces
  const HeatGeodesicSolver solver = precompute_heat_geodesics(sphere);
  for (const Vec3& pole : {Vec3(0, 0, 1), Vec3(0.6, -0.48, 0.64)}) {
    const int source = nearest_vertex(sphere, pole);
    const Vec3 p = sphere.V.row(source).transpose().normalized();
    const Eigen::VectorXd d = heat_geodesic_distance(solver, std::span(&source, 1));
    Eigen::VectorXd exact(d.size());
    for (Eigen::Index v = 0; v < d.size(); ++v)
      exact(v) = std::acos(std::clamp(p.dot(sphere.V.row(v).normalized()), -1.0, 1.0));
    const Errors e = compare(d, exact, 5 * solver.mean_edge_length());
    RecordProperty("mean_relative_error", std::to_string(e.mean_relative));
    std::printf("sphere: mean relative %.4f, max/diameter %.4f\n", e.mean_relative,
                e.max_over_diameter);
    EXPECT_LT(e.mean_relative, 0.02);
    EXPECT_LT(e.max_over_diameter, 0.02);
    EXPECT_EQ(d(source), 0.0);
    EXPECT_GE(d.minCoeff(), 0.0);
  }
}

TEST(HeatGeodesics, MatchesMeridianDistanceOnCapsule) {
  const double L = 1.0, r = 0.3;
  const Mesh capsule = make_capsule(L, r, 0.03);
  const HeatGeodesicSolver solver = precompute_heat_geodesics(capsule);
  const int source = nearest_vertex(capsule, Vec3(-(L + r), 0, 0));
  const Eigen::VectorXd d = heat_geodesic_distance(solver, std::span(&source, 1));
  Eigen::VectorXd exact(d.size());
  const double offset = capsule_pole_distance(capsule.V.row(source).transpose(), L, r);
  for (Eigen::Index v = 0; v < d.size(); ++v)
    exact(v) = capsule_pole_distance(capsule.V.row(v).transpose(), L, r) - offset;
  const Errors e = compare(d, exact, 5 * solver.mean_edge_length());
  std::printf("capsule (%d faces): mean relative %.4f, max/diameter %.4f\n",
              static_cast<int>(capsule.F.rows()), e.mean_relative, e.max_over_diameter);
  EXPECT_LT(e.mean_relative, 0.02);
  EXPECT_LT(e.max_over_diameter, 0.02);
}

TEST(HeatGeodesics, IsNearlySymmetric) {
  const Mesh capsule = make_tripod(1.0, 0.22, 0.06);
  const HeatGeodesicSolver solver = precompute_heat_geodesics(capsule);
  const int a = nearest_vertex(capsule, Vec3(1.3, 0, 0));
  const int b = nearest_vertex(capsule, Vec3(-0.6, 1.1, 0));
  const double ab = heat_geodesic_distance(solver, std::span(&a, 1))(b);
  const double ba = heat_geodesic_distance(solver, std::span(&b, 1))(a);
  EXPECT_GT(ab, 1.0);
  EXPECT_NEAR(ab, ba, 0.02 * ab);
}

TEST(HeatGeodesics, SeveralSourcesGiveTheMinimumOfSingleSources) {
  const Mesh sphere = make_icosphere(4);
  const HeatGeodesicSolver solver = precompute_heat_geodesics(sphere);
  const std::vector<int> sources = {nearest_vertex(sphere, Vec3(0, 0, 1)),
                                    nearest_vertex(sphere, Vec3(0, 0, -1))};
  const Eigen::VectorXd both = heat_geodesic_distance(solver, sources);
  const Eigen::VectorXd min = heat_geodesic_distance(solver, std::span(&sources[0], 1))
                                  .cwiseMin(heat_geodesic_distance(solver, std::span(&sources[1], 1)));
  EXPECT_LT((both - min).cwiseAbs().maxCoeff(), 0.05 * std::numbers::pi / 2);
  EXPECT_NEAR(both.maxCoeff(), std::numbers::pi / 2, 0.05);
}

TEST(HeatGeodesics, SolvesConcurrentlyWithTheSameResult) {
  const Mesh sphere = make_icosphere(3);
  const HeatGeodesicSolver solver = precompute_heat_geodesics(sphere);
  const HeatGeodesicSolver copy = solver;  // a value: copies share the factorisation
  std::vector<Eigen::VectorXd> results(16);
  oneapi::tbb::parallel_for(0, 16, [&](int i) {
    const int s = i % 4;
    results[static_cast<size_t>(i)] = heat_geodesic_distance(i % 2 ? copy : solver, std::span(&s, 1));
  });
  for (int i = 4; i < 16; ++i) EXPECT_EQ(results[static_cast<size_t>(i)], results[static_cast<size_t>(i % 4)]);
}

TEST(HeatGeodesics, ScalesWithTheMesh) {
  Mesh sphere = make_icosphere(3);
  const HeatGeodesicSolver unit = precompute_heat_geodesics(sphere);
  sphere.V *= 3.0;
  const HeatGeodesicSolver big = precompute_heat_geodesics(sphere);
  const int s = 7;
  const Eigen::VectorXd d1 = heat_geodesic_distance(unit, std::span(&s, 1));
  const Eigen::VectorXd d3 = heat_geodesic_distance(big, std::span(&s, 1));
  EXPECT_LT((d3 - 3.0 * d1).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_NEAR(big.time_step(), 9.0 * unit.time_step(), 1e-12);
}

TEST(HeatGeodesics, RejectsBadInput) {
  EXPECT_THROW(precompute_heat_geodesics(Mesh{}), InvalidInput);
  Mesh two = make_icosphere(1);
  Mesh other = make_icosphere(1, 1.0, Vec3(5, 0, 0));
  Mesh both;
  both.V.resize(two.V.rows() * 2, 3);
  both.V << two.V, other.V;
  both.F.resize(two.F.rows() * 2, 3);
  both.F << two.F, (other.F.array() + static_cast<int>(two.V.rows())).matrix();
  EXPECT_THROW(precompute_heat_geodesics(both, {.name = "two.off"}), InvalidInput);
  Mesh bad_index = make_icosphere(1);
  bad_index.F(0, 0) = 10000;
  EXPECT_THROW(precompute_heat_geodesics(bad_index), InvalidInput);
  Mesh nan = make_icosphere(1);
  nan.V(0, 0) = std::nan("");
  EXPECT_THROW(precompute_heat_geodesics(nan), InvalidInput);
  EXPECT_THROW(precompute_heat_geodesics(make_icosphere(1), {.time_factor = 0.0}), InvalidInput);

  const HeatGeodesicSolver solver = precompute_heat_geodesics(make_icosphere(1));
  EXPECT_THROW(heat_geodesic_distance(solver, std::vector<int>{}), InvalidInput);
  EXPECT_THROW(heat_geodesic_distance(solver, std::vector<int>{-1}), InvalidInput);
  EXPECT_THROW(heat_geodesic_distance(solver, std::vector<int>{1000}), InvalidInput);
  EXPECT_THROW(heat_geodesic_distance(HeatGeodesicSolver{}, std::vector<int>{0}), InvalidInput);
}
