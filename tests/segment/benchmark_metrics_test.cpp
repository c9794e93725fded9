#include <cosk/core/errors.h>
#include <cosk/mesh/measures.h>
#include <cosk/segment/benchmark_metrics.h>
#include <cosk/synth/shapes.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace cosk;

namespace {

/// Four unit right triangles in a row (a strip, 2 x 1 squares), equal areas.
Mesh strip() {
  Mesh m;
  m.V.resize(6, 3);
  m.V << 0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 1, 0, 1, 1, 0, 2, 1, 0;
  m.F.resize(4, 3);
  m.F << 0, 1, 4, 0, 4, 3, 1, 2, 5, 1, 5, 4;
  return m;
}

Eigen::VectorXi vec(std::initializer_list<int> v) {
  Eigen::VectorXi out(static_cast<Eigen::Index>(v.size()));
  std::copy(v.begin(), v.end(), out.data());
  return out;
}

/// Labels of a capsule split at x = cut.
Eigen::VectorXi split_at(const Mesh& m, double cut) {
  const MatX3d c = face_centroids(m);
  Eigen::VectorXi l(m.F.rows());
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) l(f) = c(f, 0) < cut ? 0 : 1;
  return l;
}

}  // namespace

TEST(BenchmarkMetrics, IdenticalSegmentationsScoreZero) {
  const Mesh m = strip();
  const Eigen::VectorXi s = vec({0, 0, 1, 1});
  const BenchmarkScores b = benchmark_metrics(m, s, {vec({7, 7, 3, 3})});
  EXPECT_DOUBLE_EQ(b.rand_index, 0.0);
  EXPECT_DOUBLE_EQ(b.gce, 0.0);
  EXPECT_DOUBLE_EQ(b.lce, 0.0);
  EXPECT_DOUBLE_EQ(b.hamming, 0.0);
  EXPECT_DOUBLE_EQ(b.cut_discrepancy, 0.0);
  EXPECT_EQ(b.references, 1);
}

TEST(BenchmarkMetrics, TextbookCaseOfOneSegmentAgainstTwoHalves) {
  const Mesh m = strip();  // equal face areas, so area weights equal counts
  const BenchmarkScores b = benchmark_metrics(m, vec({0, 0, 0, 0}), {vec({0, 0, 1, 1})});
  // 6 pairs of faces, the 4 across the halves disagree.
  EXPECT_NEAR(b.rand_index, 4.0 / 6.0, 1e-12);
  // A refinement has zero consistency error: GCE = LCE = 0 (their known blind spot).
  EXPECT_NEAR(b.gce, 0.0, 1e-12);
  EXPECT_NEAR(b.lce, 0.0, 1e-12);
  // No segment is missing (Rm = 0); half the surface is a false merge (Rf = 1/2).
  EXPECT_NEAR(b.hamming_rm, 0.0, 1e-12);
  EXPECT_NEAR(b.hamming_rf, 0.5, 1e-12);
  EXPECT_NEAR(b.hamming, 0.25, 1e-12);
  // One side has no cut: cut discrepancy undefined.
  EXPECT_TRUE(std::isnan(b.cut_discrepancy));
  EXPECT_EQ(b.cut_references, 0);
}

TEST(BenchmarkMetrics, CrossingPartitionsHaveConsistencyError) {
  const Mesh m = strip();
  const BenchmarkScores b = benchmark_metrics(m, vec({0, 0, 1, 1}), {vec({0, 1, 0, 1})});
  // Every face's region in either segmentation has half its area outside the other's.
  EXPECT_NEAR(b.gce, 0.5, 1e-12);
  EXPECT_NEAR(b.lce, 0.5, 1e-12);
  // Pairs: (0,1) together in A only, (2,3) A only, (0,2) B only, (1,3) B only -> 4 of 6.
  EXPECT_NEAR(b.rand_index, 4.0 / 6.0, 1e-12);
  EXPECT_NEAR(b.hamming_rm, 0.5, 1e-12);
  EXPECT_NEAR(b.hamming_rf, 0.5, 1e-12);
}

TEST(BenchmarkMetrics, CutDiscrepancyGrowsWithCutDistance) {
  const Mesh capsule = make_capsule(1.0, 0.3, 0.08);
  const Eigen::VectorXi ref = split_at(capsule, 0.0);
  const double near = benchmark_metrics(capsule, split_at(capsule, 0.1), {ref}).cut_discrepancy;
  const double far = benchmark_metrics(capsule, split_at(capsule, 0.5), {ref}).cut_discrepancy;
  const double same = benchmark_metrics(capsule, ref, {ref}).cut_discrepancy;
  EXPECT_DOUBLE_EQ(same, 0.0);
  EXPECT_GT(near, 0.0);
  EXPECT_GT(far, 3.0 * near);
  // The shift is 0.5 along the axis; the capsule's mean radius from its centroid is ~0.8, and
  // the graph distance along mesh edges is a bit longer than the Euclidean shift.
  EXPECT_GT(far, 2.0 * 0.5 / 1.2);
  EXPECT_LT(far, 2.0 * 0.7 / 0.5);
}

TEST(BenchmarkMetrics, AveragesOverReferences) {
  const Mesh m = strip();
  const Eigen::VectorXi s = vec({0, 0, 1, 1});
  const BenchmarkScores one = benchmark_metrics(m, s, {vec({0, 1, 0, 1})});
  const BenchmarkScores two = benchmark_metrics(m, s, {vec({0, 1, 0, 1}), s});
  EXPECT_NEAR(two.rand_index, 0.5 * one.rand_index, 1e-12);
  EXPECT_NEAR(two.gce, 0.5 * one.gce, 1e-12);
  EXPECT_EQ(two.references, 2);
}

TEST(BenchmarkMetrics, RejectsBadInput) {
  const Mesh m = strip();
  EXPECT_THROW(benchmark_metrics(m, vec({0, 0, 1}), {vec({0, 0, 1, 1})}), InvalidInput);
  EXPECT_THROW(benchmark_metrics(m, vec({0, 0, 1, 1}), {}), InvalidInput);
  EXPECT_THROW(benchmark_metrics(m, vec({0, 0, 1, 1}), {vec({0})}), InvalidInput);
  EXPECT_THROW(benchmark_metrics(Mesh{}, Eigen::VectorXi(), {Eigen::VectorXi()}), InvalidInput);
}
