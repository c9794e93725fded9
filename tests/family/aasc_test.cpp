#include <cosk/core/errors.h>
#include <cosk/family/aasc.h>
#include <cosk/family/kmeans.h>

#include "family/planted_histograms.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

using namespace cosk;

namespace {

struct Planted {
  Affinities A;
  std::vector<int> truth;
};

Planted planted(int noise_descriptor, int dense_max_rows = 3000, double jitter = 0.02) {
  Planted p;
  const test::PlantedFamily fam = test::make_planted_family(
      {.shapes = 8, .edges_per_shape = 40, .parts = 4, .jitter = jitter,
       .noise_descriptor = noise_descriptor});
  // the planted histograms are well separated (EMDs ~0.3): Eq. 1's linear kernel separates them
  // sharply, the wider default (squared) kernel is measured on real families instead
  p.A = compute_affinities(test::stacked_rows(fam, &p.truth),
                           {.dense_max_rows = dense_max_rows,
                            .neighbours = 30,
                            .kernel = AffinityKernel::paper_linear});
  return p;
}

double purity_of(const AascResult& r, const std::vector<int>& truth) {
  const KMeansResult km = kmeans(r.F, {.clusters = 4});
  return test::purity(std::vector<int>(km.labels.data(), km.labels.data() + km.labels.size()),
                      truth, 4, 4);
}

// Multi-view data: 4 blob clusters seen in 4 views (2-D points, Gaussian kernels of different
// widths, so the views' degree sums differ) and one pure-noise view (uniform random points).
Affinities multi_view(std::vector<int>& truth, int noise_view) {
  const int per = 50, C = 4, m = per * C;
  const double width[descriptor_count] = {0.3, 0.5, 0.8, 0.6, 1.0};
  test::TestRng rng(3);
  truth.assign(m, 0);
  Affinities A;
  A.rows = m;
  for (int k = 0; k < descriptor_count; ++k) {
    Eigen::MatrixXd X(m, 2);
    for (int i = 0; i < m; ++i) {
      truth[static_cast<size_t>(i)] = i % C;
      if (k == noise_view) {
        X.row(i) << 4 * rng.uniform(), 4 * rng.uniform();
      } else {
        const double t = 6.283185307179586 * (i % C + 0.3 * k) / C;
        X.row(i) << 1.5 * std::cos(t) + 0.3 * rng.normal(), 1.5 * std::sin(t) + 0.3 * rng.normal();
      }
    }
    A.dense[k] = Eigen::MatrixXd::Zero(m, m);
    for (int a = 0; a < m; ++a)
      for (int b = 0; b < m; ++b)
        if (a != b)
          A.dense[k](a, b) =
              std::exp(-(X.row(a) - X.row(b)).squaredNorm() / (2 * width[k] * width[k]));
  }
  return A;
}

}  // namespace

TEST(Aasc, RecoversPlantedClustersAndDropsThePureNoiseView) {
  std::vector<int> truth;
  const Affinities A = multi_view(truth, /*noise_view=*/2);
  const AascResult r = aasc(A, {.clusters = 4});
  EXPECT_GE(purity_of(r, truth), 0.99);
  double sqrt_sum = 0.0;
  for (double a : r.alpha) {
    EXPECT_GE(a, 0.0);
    sqrt_sum += std::sqrt(a);
  }
  EXPECT_NEAR(sqrt_sum, 1.0, 1e-8);
  EXPECT_LT(r.alpha[2], 0.02 * *std::max_element(r.alpha.begin(), r.alpha.end()));
  EXPECT_GE(r.iterations, 2);
}

TEST(Aasc, NoiseDescriptorGetsTheSmallestWeightOnPlantedHistograms) {
  // EMD affinities with sigma = mean distance have nearly equal degree sums for every
  // descriptor; the constraints of Eqs. 3-4 then only allow alpha to move a little away from
  // uniform, but the noise descriptor still loses weight and the clusters are recovered.
  const Planted p = planted(/*noise_descriptor=*/2);
  const AascResult r = aasc(p.A, {.clusters = 4});
  EXPECT_GE(purity_of(r, p.truth), 0.99);
  EXPECT_EQ(std::min_element(r.alpha.begin(), r.alpha.end()) - r.alpha.begin(), 2);
  EXPECT_LT(r.alpha[2], 1.0 / 25.0);
}

TEST(Aasc, EmbeddingIsDegreeOrthonormalAndObjectiveDoesNotIncrease) {
  const Planted p = planted(4);
  const AascResult first = aasc(p.A, {.clusters = 4, .max_iterations = 1});
  const AascResult full = aasc(p.A, {.clusters = 4});
  EXPECT_LE(full.objective, first.objective + 1e-9);
  Eigen::VectorXd degree = Eigen::VectorXd::Zero(p.A.rows);
  for (int k = 0; k < descriptor_count; ++k)
    degree += full.alpha[k] * Eigen::VectorXd(p.A.dense[k].rowwise().sum());
  const Eigen::MatrixXd G = full.F.transpose() * degree.asDiagonal() * full.F;
  EXPECT_LT((G - Eigen::MatrixXd::Identity(4, 4)).cwiseAbs().maxCoeff(), 1e-6);
  for (int c = 0; c < 4; ++c) {
    EXPECT_GE(full.eigenvalues(c), -1e-9);
    if (c > 0) {
      EXPECT_GE(full.eigenvalues(c), full.eigenvalues(c - 1) - 1e-12);
    }
  }
}

TEST(Aasc, SparseAffinitiesRecoverPlantedClustersToo) {
  const Planted p = planted(2, /*dense_max_rows=*/0);
  ASSERT_TRUE(p.A.is_sparse);
  const AascResult r = aasc(p.A, {.clusters = 4});
  EXPECT_GE(purity_of(r, p.truth), 0.99);
  EXPECT_LT(r.alpha[2], 1.0 / 25.0);
}

TEST(Aasc, IdenticalAcrossRunsAndThreadCounts) {
  const Planted p = planted(2, 3000, 0.05);
  AascResult one, two, again;
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
    one = aasc(p.A, {.clusters = 4});
  }
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
    two = aasc(p.A, {.clusters = 4});
    again = aasc(p.A, {.clusters = 4});
  }
  EXPECT_EQ(one.alpha, two.alpha);
  EXPECT_EQ(one.F, two.F);
  EXPECT_EQ(two.F, again.F);
  EXPECT_EQ(one.iterations, two.iterations);
}

TEST(Aasc, RecoversExactlyDisconnectedClusters) {
  // 4 components without any affinity between them: eigenvalue 0 of the Laplacian has
  // multiplicity 4, which a single-vector Lanczos solve must still resolve
  const int C = 4, per = 30, m = C * per;
  std::vector<int> truth(m);
  for (const bool sparse : {false, true}) {
    Affinities A;
    A.rows = m;
    A.is_sparse = sparse;
    test::TestRng rng(5);
    for (int k = 0; k < descriptor_count; ++k) {
      Eigen::MatrixXd W = Eigen::MatrixXd::Zero(m, m);
      for (int a = 0; a < m; ++a) {
        truth[static_cast<size_t>(a)] = a / per;
        for (int b = 0; b < a; ++b)
          if (a / per == b / per) W(a, b) = W(b, a) = 0.5 + 0.5 * rng.uniform();
      }
      if (sparse)
        A.sparse[k] = W.sparseView();
      else
        A.dense[k] = W;
    }
    const AascResult r = aasc(A, {.clusters = C});
    EXPECT_LT(r.eigenvalues.maxCoeff(), 1e-9);
    EXPECT_EQ(purity_of(r, truth), 1.0);
  }
}

TEST(Aasc, RejectsBadClusterCounts) {
  const Planted p = planted(-1);
  EXPECT_THROW(aasc(p.A, {.clusters = 0}), InvalidInput);
  EXPECT_THROW(aasc(p.A, {.clusters = p.A.rows}), InvalidInput);
  EXPECT_THROW(aasc(p.A, {.clusters = 3, .max_iterations = 0}), InvalidInput);
}
