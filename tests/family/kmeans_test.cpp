#include <cosk/core/errors.h>
#include <cosk/family/kmeans.h>

#include "family/planted_histograms.h"

#include <gtest/gtest.h>

using namespace cosk;

namespace {

// `per` points around each of `k` well separated centres in 3-D, interleaved by row.
Eigen::MatrixXd blobs(int k, int per, std::vector<int>& truth, double spread = 0.05) {
  test::TestRng rng(11);
  Eigen::MatrixXd X(k * per, 3);
  truth.clear();
  for (int i = 0; i < k * per; ++i) {
    const int c = i % k;
    truth.push_back(c);
    for (int d = 0; d < 3; ++d) X(i, d) = (d == c % 3 ? 1.0 : 0.0) * (1 + c / 3) + spread * rng.normal();
  }
  return X;
}

}  // namespace

TEST(KMeans, FindsWellSeparatedBlobs) {
  std::vector<int> truth;
  const Eigen::MatrixXd X = blobs(3, 50, truth);
  const KMeansResult r = kmeans(X, {.clusters = 3, .normalize_rows = false});
  std::vector<int> labels(r.labels.data(), r.labels.data() + r.labels.size());
  EXPECT_EQ(test::purity(labels, truth, 3, 3), 1.0);
  EXPECT_EQ(r.centroids.rows(), 3);
  double inertia = 0.0;
  for (int i = 0; i < X.rows(); ++i) inertia += (X.row(i) - r.centroids.row(r.labels(i))).squaredNorm();
  EXPECT_NEAR(r.inertia, inertia, 1e-9);
}

TEST(KMeans, LabelsAreNumberedBySmallestMemberRow) {
  std::vector<int> truth;
  const Eigen::MatrixXd X = blobs(4, 20, truth);
  const KMeansResult r = kmeans(X, {.clusters = 4, .seed = 99});
  int next = 0;
  std::vector<bool> seen(4, false);
  for (int i = 0; i < r.labels.size(); ++i) {
    const int l = r.labels(i);
    if (!seen[static_cast<size_t>(l)]) {
      EXPECT_EQ(l, next++);
      seen[static_cast<size_t>(l)] = true;
    }
  }
}

TEST(KMeans, SameSeedGivesSameResultAndOtherSeedsAgreeOnEasyData) {
  std::vector<int> truth;
  const Eigen::MatrixXd X = blobs(3, 40, truth);
  const KMeansResult a = kmeans(X, {.clusters = 3, .seed = 5});
  const KMeansResult b = kmeans(X, {.clusters = 3, .seed = 5});
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_EQ(a.inertia, b.inertia);
  const KMeansResult c = kmeans(X, {.clusters = 3, .seed = 6});
  EXPECT_EQ(a.labels, c.labels);  // renumbering makes the partition comparable
}

TEST(KMeans, SeedMattersOnAmbiguousData) {
  // uniform noise: different seeds land in different local optima at least once
  test::TestRng rng(2);
  Eigen::MatrixXd X(200, 2);
  for (int i = 0; i < X.rows(); ++i) X.row(i) << rng.uniform(), rng.uniform();
  const KMeansResult base = kmeans(X, {.clusters = 7, .restarts = 1, .normalize_rows = false, });
  bool differs = false;
  for (std::uint64_t s = 2; s < 10 && !differs; ++s)
    differs = kmeans(X, {.clusters = 7, .restarts = 1, .seed = s, .normalize_rows = false})
                  .labels != base.labels;
  EXPECT_TRUE(differs);
}

TEST(KMeans, MoreRestartsNeverIncreaseInertia) {
  test::TestRng rng(4);
  Eigen::MatrixXd X(150, 2);
  for (int i = 0; i < X.rows(); ++i) X.row(i) << rng.uniform(), rng.uniform();
  const double one = kmeans(X, {.clusters = 6, .restarts = 1, .normalize_rows = false}).inertia;
  const double ten = kmeans(X, {.clusters = 6, .restarts = 10, .normalize_rows = false}).inertia;
  EXPECT_LE(ten, one);
}

TEST(KMeans, HandlesFewerDistinctRowsThanClusters) {
  const Eigen::MatrixXd X = Eigen::MatrixXd::Ones(5, 2);
  const KMeansResult r = kmeans(X, {.clusters = 3});
  EXPECT_EQ(r.labels.maxCoeff(), 0);
  EXPECT_EQ(r.inertia, 0.0);
}

TEST(KMeans, RejectsBadInput) {
  const Eigen::MatrixXd X = Eigen::MatrixXd::Random(5, 2);
  EXPECT_THROW(kmeans(X, {.clusters = 0}), InvalidInput);
  EXPECT_THROW(kmeans(X, {.clusters = 6}), InvalidInput);
  EXPECT_THROW(kmeans(X, {.clusters = 2, .restarts = 0}), InvalidInput);
  Eigen::MatrixXd Y = X;
  Y(2, 1) = std::nan("");
  EXPECT_THROW(kmeans(Y, {.clusters = 2}), InvalidInput);
}
