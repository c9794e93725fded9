#include <cosk/core/errors.h>
#include <cosk/family/compute_affinities.h>

#include "family/planted_histograms.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace cosk;

namespace {

double brute_emd(const Eigen::MatrixXd& H, int a, int b, int k, int bins) {
  double ca = 0.0, cb = 0.0, d = 0.0;
  for (int i = 0; i < bins; ++i) {
    ca += H(a, k * bins + i);
    cb += H(b, k * bins + i);
    d += std::abs(ca - cb);
  }
  return d / bins;
}

Eigen::MatrixXd small_rows(int edges, std::uint64_t seed = 3) {
  return test::stacked_rows(test::make_planted_family(
      {.shapes = 2, .edges_per_shape = edges, .parts = 3, .bins = 10, .seed = seed}));
}

}  // namespace

TEST(ComputeAffinities, DenseIsSymmetricWithZeroDiagonalAndKernelOfEmd) {
  const Eigen::MatrixXd H = small_rows(15);
  const Affinities A = compute_affinities(H);
  ASSERT_FALSE(A.is_sparse);
  for (int k = 0; k < descriptor_count; ++k) {
    const Eigen::MatrixXd& W = A.dense[k];
    ASSERT_EQ(W.rows(), H.rows());
    EXPECT_EQ((W - W.transpose()).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(W.diagonal().cwiseAbs().maxCoeff(), 0.0);
    for (int a = 0; a < W.rows(); ++a)
      for (int b = 0; b < W.rows(); ++b) {
        if (a == b) continue;
        const double d = brute_emd(H, a, b, k, 10);
        EXPECT_NEAR(W(a, b), std::exp(-d * d / (2 * A.sigma[k] * A.sigma[k])), 1e-12);
      }
  }
}

TEST(ComputeAffinities, PaperLinearKernelIsEquationOneAsWritten) {
  const Eigen::MatrixXd H = small_rows(15);
  const Affinities A = compute_affinities(H, {.kernel = AffinityKernel::paper_linear});
  for (int k = 0; k < descriptor_count; ++k)
    for (int a = 0; a < H.rows(); ++a)
      for (int b = 0; b < H.rows(); ++b) {
        if (a == b) continue;
        const double d = brute_emd(H, a, b, k, 10);
        EXPECT_NEAR(A.dense[k](a, b), std::exp(-d / (2 * A.sigma[k] * A.sigma[k])), 1e-12);
      }
}

TEST(ComputeAffinities, LocalScalingUsesEachRowsKthNeighbourAndSparseMatchesDense) {
  const Eigen::MatrixXd H = small_rows(60);
  const AffinityParams p{.kernel = AffinityKernel::local_scaling, .local_neighbour = 5};
  const Affinities dense = compute_affinities(H, p);
  AffinityParams ps = p;
  ps.dense_max_rows = 0;
  ps.neighbours = 8;
  const Affinities sparse = compute_affinities(H, ps);
  const int m = static_cast<int>(H.rows());
  for (int k = 0; k < descriptor_count; ++k) {
    std::vector<double> local(m);
    for (int a = 0; a < m; ++a) {
      std::vector<double> d;
      for (int b = 0; b < m; ++b)
        if (b != a) d.push_back(brute_emd(H, a, b, k, 10));
      std::sort(d.begin(), d.end());
      local[a] = d[4];
    }
    const Eigen::MatrixXd& W = dense.dense[k];
    EXPECT_EQ((W - W.transpose()).cwiseAbs().maxCoeff(), 0.0);
    for (int a = 0; a < m; ++a)
      for (int b = 0; b < m; ++b) {
        if (a == b) continue;
        const double d = brute_emd(H, a, b, k, 10);
        const double expected = local[a] * local[b] > 0 ? std::exp(-d * d / (local[a] * local[b]))
                                                        : (d > 0 ? 0.0 : 1.0);
        EXPECT_NEAR(W(a, b), expected, 1e-12);
      }
    for (int a = 0; a < m; ++a)
      for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(sparse.sparse[k], a); it;
           ++it)
        EXPECT_NEAR(it.value(), W(a, it.col()), 1e-12);
  }
}

TEST(ComputeAffinities, SigmaIsTheMeanEmdOverAllPairs) {
  const Eigen::MatrixXd H = small_rows(12);
  const Affinities A = compute_affinities(H);
  for (int k = 0; k < descriptor_count; ++k) {
    double sum = 0.0;
    int pairs = 0;
    for (int a = 0; a < H.rows(); ++a)
      for (int b = a + 1; b < H.rows(); ++b, ++pairs) sum += brute_emd(H, a, b, k, 10);
    EXPECT_NEAR(A.sigma[k], sum / pairs, 1e-12);
    EXPECT_GT(A.sigma[k], 0.0);
  }
}

TEST(ComputeAffinities, IdenticalHistogramsGiveUnitAffinity) {
  Eigen::MatrixXd H = Eigen::MatrixXd::Constant(6, 5 * 4, 0.25);
  const Affinities A = compute_affinities(H);
  for (int k = 0; k < descriptor_count; ++k) {
    EXPECT_EQ(A.sigma[k], 0.0);
    EXPECT_TRUE(A.dense[k].allFinite());
    EXPECT_DOUBLE_EQ(A.dense[k](0, 5), 1.0);
  }
}

TEST(ComputeAffinities, SparseKeepsNearestNeighboursWithDenseValues) {
  const Eigen::MatrixXd H = small_rows(60);
  const Affinities dense = compute_affinities(H);
  const Affinities sparse = compute_affinities(H, {.dense_max_rows = 0, .neighbours = 8});
  ASSERT_TRUE(sparse.is_sparse);
  for (int k = 0; k < descriptor_count; ++k) {
    EXPECT_DOUBLE_EQ(sparse.sigma[k], dense.sigma[k]);
    const auto& S = sparse.sparse[k];
    const Eigen::MatrixXd Sd = Eigen::MatrixXd(S);
    EXPECT_EQ((Sd - Sd.transpose()).cwiseAbs().maxCoeff(), 0.0);
    for (int a = 0; a < S.rows(); ++a) {
      EXPECT_GE(S.row(a).nonZeros(), 8);
      EXPECT_EQ(Sd(a, a), 0.0);
      // the kept entries are the dense values, and include the 8 largest of the row
      Eigen::VectorXd row = dense.dense[k].row(a).transpose();
      std::vector<double> values(row.data(), row.data() + row.size());
      std::sort(values.rbegin(), values.rend());
      double kept_min = 2.0;
      for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(S, a); it; ++it) {
        EXPECT_NEAR(it.value(), dense.dense[k](a, it.col()), 1e-15);
        kept_min = std::min(kept_min, it.value());
      }
      EXPECT_LE(kept_min, values[7] * (1 + 1e-12));
    }
  }
}

TEST(ComputeAffinities, RejectsBadInput) {
  EXPECT_THROW(compute_affinities(Eigen::MatrixXd::Constant(1, 10, 0.5)), InvalidInput);
  EXPECT_THROW(compute_affinities(Eigen::MatrixXd::Constant(3, 7, 0.5)), InvalidInput);
  Eigen::MatrixXd H = Eigen::MatrixXd::Constant(3, 10, 0.5);
  H(1, 0) = 0.0;  // block sums to 0.5
  EXPECT_THROW(compute_affinities(H), InvalidInput);
  H(1, 0) = std::nan("");
  EXPECT_THROW(compute_affinities(H), InvalidInput);
  EXPECT_THROW(compute_affinities(Eigen::MatrixXd::Constant(3, 10, 0.5), {.neighbours = 0}),
               InvalidInput);
}
