#include <cosk/core/errors.h>
#include <cosk/report/embedding_2d.h>

#include <gtest/gtest.h>
#include <oneapi/tbb/global_control.h>

#include <random>

namespace cosk {
namespace {

// Three well separated blobs in 6-D, `per` points each, interleaved (row i is in blob i % 3).
Eigen::MatrixXd blobs(int per, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  Eigen::MatrixXd X(3 * per, 6);
  for (int i = 0; i < X.rows(); ++i)
    for (int c = 0; c < 6; ++c) X(i, c) = u(rng) + (c == i % 3 ? 10.0 : 0.0);
  return X;
}

// Fraction of kept rows whose nearest blob centroid in 2-D is their own blob.
double separation(const Embedding2d& e) {
  Eigen::Matrix<double, 3, 2> centroid = Eigen::Matrix<double, 3, 2>::Zero();
  Eigen::Vector3d count = Eigen::Vector3d::Zero();
  for (Eigen::Index i = 0; i < e.points.rows(); ++i) {
    centroid.row(e.rows[i] % 3) += e.points.row(i);
    count(e.rows[i] % 3) += 1;
  }
  for (int b = 0; b < 3; ++b) centroid.row(b) /= count(b);
  int good = 0;
  for (Eigen::Index i = 0; i < e.points.rows(); ++i) {
    Eigen::Index best = 0;
    (centroid.rowwise() - e.points.row(i)).rowwise().squaredNorm().minCoeff(&best);
    good += best == e.rows[i] % 3;
  }
  return good / static_cast<double>(e.points.rows());
}

TEST(Embedding2d, TsneKeepsSeparatedClustersApart) {
  const Embedding2d e = embedding_2d(blobs(60, 3), {.iterations = 400});
  ASSERT_EQ(e.points.rows(), 180);
  EXPECT_TRUE(e.points.allFinite());
  EXPECT_EQ(separation(e), 1.0);
}

TEST(Embedding2d, PcaKeepsSeparatedClustersApart) {
  const Embedding2d e = embedding_2d(blobs(40, 5), {.method = EmbeddingMethod::pca});
  EXPECT_EQ(separation(e), 1.0);
}

TEST(Embedding2d, PcaOfALineIsALine) {
  Eigen::MatrixXd X(50, 3);
  for (int i = 0; i < 50; ++i) X.row(i) << i, 2.0 * i, -1.0 * i;
  const Embedding2d e = embedding_2d(X, {.method = EmbeddingMethod::pca});
  EXPECT_LT(e.points.col(1).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_NEAR(e.points(49, 0) - e.points(0, 0), 49.0 * std::sqrt(6.0), 1e-9);  // sign fixed: increasing
}

TEST(Embedding2d, SubsamplesEvenlyToMaxPoints) {
  const Eigen::MatrixXd X = blobs(100, 7);
  const Embedding2d e = embedding_2d(X, {.max_points = 120, .iterations = 50});
  ASSERT_EQ(e.points.rows(), 120);
  ASSERT_EQ(e.rows.size(), 120u);
  EXPECT_EQ(e.rows.front(), 0);
  for (size_t i = 1; i < e.rows.size(); ++i) EXPECT_LT(e.rows[i - 1], e.rows[i]);
  EXPECT_LT(e.rows.back(), 300);
}

TEST(Embedding2d, SameResultAtAnyThreadCount) {
  const Eigen::MatrixXd X = blobs(50, 11);
  Embedding2d one;
  {
    oneapi::tbb::global_control limit(oneapi::tbb::global_control::max_allowed_parallelism, 1);
    one = embedding_2d(X, {.iterations = 200});
  }
  oneapi::tbb::global_control limit(oneapi::tbb::global_control::max_allowed_parallelism, 3);
  const Embedding2d again = embedding_2d(X, {.iterations = 200});
  EXPECT_EQ(again.rows, one.rows);
  EXPECT_TRUE(again.points == one.points) << "bitwise equal points";
}

TEST(Embedding2d, HandlesTinyInputsAndRejectsBadOnes) {
  EXPECT_EQ(embedding_2d(Eigen::MatrixXd::Zero(0, 3)).points.rows(), 0);
  EXPECT_EQ(embedding_2d(Eigen::MatrixXd::Ones(1, 3)).points.rows(), 1);
  const Embedding2d same = embedding_2d(Eigen::MatrixXd::Ones(5, 2), {.iterations = 20});
  EXPECT_TRUE(same.points.allFinite());
  Eigen::MatrixXd bad = Eigen::MatrixXd::Zero(4, 2);
  bad(1, 1) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(embedding_2d(bad), InvalidInput);
  EXPECT_THROW(embedding_2d(Eigen::MatrixXd::Zero(4, 2), {.max_points = 1}), InvalidInput);
}

}  // namespace
}  // namespace cosk
