#include <cosk/core/errors.h>
#include <cosk/descriptors/emd.h>

#include <gtest/gtest.h>

#include <random>

using namespace cosk;

namespace {
Eigen::RowVectorXd random_histogram(std::mt19937& rng, int bins) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::RowVectorXd h(bins);
  for (int i = 0; i < bins; ++i) h(i) = u(rng);
  return h / h.sum();
}
Eigen::RowVectorXd delta(int bins, int at) {
  Eigen::RowVectorXd h = Eigen::RowVectorXd::Zero(bins);
  h(at) = 1.0;
  return h;
}
}  // namespace

TEST(Emd, ZeroOnEqualHistograms) {
  std::mt19937 rng(1);
  const Eigen::RowVectorXd a = random_histogram(rng, 50);
  EXPECT_EQ(emd(a, a), 0.0);
}

TEST(Emd, SymmetricAndTriangleInequality) {
  std::mt19937 rng(2);
  for (int trial = 0; trial < 20; ++trial) {
    const auto a = random_histogram(rng, 50), b = random_histogram(rng, 50),
               c = random_histogram(rng, 50);
    EXPECT_DOUBLE_EQ(emd(a, b), emd(b, a));
    EXPECT_GT(emd(a, b), 0.0);
    EXPECT_LE(emd(a, c), emd(a, b) + emd(b, c) + 1e-12);
  }
}

TEST(Emd, ShiftOfOneBinCostsOneBinWidth) {
  const int bins = 50;
  EXPECT_NEAR(emd(delta(bins, 10), delta(bins, 11)), 1.0 / bins, 1e-15);
  EXPECT_NEAR(emd(delta(bins, 0), delta(bins, bins - 1)), (bins - 1.0) / bins, 1e-12);
  // Moving half of the mass by 4 bins costs half of 4 bin widths.
  Eigen::RowVectorXd a = 0.5 * (delta(bins, 3) + delta(bins, 20));
  Eigen::RowVectorXd b = 0.5 * (delta(bins, 7) + delta(bins, 20));
  EXPECT_NEAR(emd(a, b), 0.5 * 4.0 / bins, 1e-12);
}

TEST(Emd, PointerAndEigenFormsAgreeOnHistogramBlocks) {
  std::mt19937 rng(3);
  Eigen::MatrixXd H(2, 100);
  H.row(0) << random_histogram(rng, 50), random_histogram(rng, 50);
  H.row(1) << random_histogram(rng, 50), random_histogram(rng, 50);
  const Eigen::RowVectorXd a = H.block(0, 50, 1, 50), b = H.block(1, 50, 1, 50);
  EXPECT_DOUBLE_EQ(emd(H.block(0, 50, 1, 50), H.block(1, 50, 1, 50)), emd(a.data(), b.data(), 50));
}

TEST(Emd, MismatchedSizesThrow) {
  EXPECT_THROW(emd(Eigen::RowVectorXd::Ones(3), Eigen::RowVectorXd::Ones(4)), InvalidInput);
}
