#include <cosk/core/errors.h>
#include <cosk/family/kmeans.h>
#include <cosk/family/refine_clusters.h>

#include <gtest/gtest.h>
#include <oneapi/tbb/global_control.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace cosk;

namespace {

/// Two long, thin, parallel clouds in the plane (length 1 along x, width 0.02, 0.1 apart in y):
/// `truth` says which one a point is in.
Eigen::MatrixXd parallel_clouds(int per_cloud, Eigen::VectorXi& truth) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> along(0.0, 1.0), across(-0.01, 0.01);
  Eigen::MatrixXd x(2 * per_cloud, 2);
  truth.resize(2 * per_cloud);
  for (int i = 0; i < 2 * per_cloud; ++i) {
    truth(i) = i % 2;
    x(i, 0) = along(rng);
    x(i, 1) = 0.1 * truth(i) + across(rng);
  }
  return x;
}

double agreement(const Eigen::VectorXi& a, const Eigen::VectorXi& b) {  // two clusters, up to swap
  const double same = (a.array() == b.array()).cast<double>().mean();
  return std::max(same, 1.0 - same);
}

}  // namespace

// k-means cuts two long parallel clouds across (left half / right half: lower inertia); the
// Gaussians of the refinement take the clouds' elongation and separate them along their length.
TEST(RefineClusters, SeparatesElongatedCloudsThatKMeansCutsAcross) {
  Eigen::VectorXi truth;
  const Eigen::MatrixXd x = parallel_clouds(200, truth);
  const KMeansResult km = kmeans(x, {.clusters = 2, .restarts = 10, .seed = 1});
  ASSERT_LT(agreement(km.labels, truth), 0.8) << "the start should be the wrong cut";
  const Eigen::VectorXi refined = refine_clusters(x, km.labels, 2, {.regularisation = 1e-6});
  EXPECT_GT(agreement(refined, truth), 0.98);
}

// The objective that chooses among starts prefers the partition into the two clouds.
TEST(RefineClusters, LikelihoodPrefersTheCloudsToTheCut) {
  Eigen::VectorXi truth;
  const Eigen::MatrixXd x = parallel_clouds(200, truth);
  const KMeansResult km = kmeans(x, {.clusters = 2, .restarts = 10, .seed = 1});
  EXPECT_GT(classification_log_likelihood(x, truth, 2), classification_log_likelihood(x, km.labels, 2));
  EXPECT_THROW(classification_log_likelihood(x, truth.head(5), 2), InvalidInput);
}

TEST(RefineClusters, KeepsAGoodPartitionAndNumbersClustersByFirstRow) {
  Eigen::VectorXi truth;
  const Eigen::MatrixXd x = parallel_clouds(100, truth);
  const Eigen::VectorXi swapped = 1 - truth.array();  // row 0 is in cluster 1
  const Eigen::VectorXi refined = refine_clusters(x, swapped, 2, {.regularisation = 1e-6});
  EXPECT_EQ(refined(0), 0);
  EXPECT_EQ(refined, truth);  // truth(0) == 0: same partition, renumbered
}

TEST(RefineClusters, NeverEmptiesACluster) {
  // A cluster of three far points inside a dense cloud: they would all move out.
  Eigen::MatrixXd x(60, 2);
  Eigen::VectorXi labels = Eigen::VectorXi::Zero(60);
  for (int i = 0; i < 60; ++i) x.row(i) << std::cos(i * 0.1), std::sin(i * 0.1);
  labels(10) = labels(30) = labels(50) = 1;
  const Eigen::VectorXi refined = refine_clusters(x, labels, 2);
  EXPECT_GE((refined.array() == 1).count(), 3);
  EXPECT_GE((refined.array() == 0).count(), 3);
}

TEST(RefineClusters, SameResultAtOneAndTwoThreads) {
  Eigen::VectorXi truth;
  const Eigen::MatrixXd x = parallel_clouds(300, truth);
  const KMeansResult km = kmeans(x, {.clusters = 2, .restarts = 4, .seed = 3});
  Eigen::VectorXi one, two;
  {
    oneapi::tbb::global_control c(oneapi::tbb::global_control::max_allowed_parallelism, 1);
    one = refine_clusters(x, km.labels, 2);
  }
  {
    oneapi::tbb::global_control c(oneapi::tbb::global_control::max_allowed_parallelism, 2);
    two = refine_clusters(x, km.labels, 2);
  }
  EXPECT_EQ(one, two);
}

TEST(RefineClusters, HistogramMeansAreTheBinCentres) {
  Eigen::MatrixXd rows = Eigen::MatrixXd::Zero(2, 2 * 4);
  rows(0, 1) = 1.0;                    // descriptor 0: all in bin 1 of 4 -> 0.375
  rows(0, 4 + 3) = 2.0;                // descriptor 1: unnormalised, bin 3 -> 0.875
  rows(1, 0) = rows(1, 3) = 0.5;       // half in bin 0, half in bin 3 -> 0.5; descriptor 1 empty
  const Eigen::MatrixXd m = histogram_means(rows, 2, 4);
  EXPECT_DOUBLE_EQ(m(0, 0), 0.375);
  EXPECT_DOUBLE_EQ(m(0, 1), 0.875);
  EXPECT_DOUBLE_EQ(m(1, 0), 0.5);
  EXPECT_DOUBLE_EQ(m(1, 1), 0.0);
  EXPECT_THROW(histogram_means(rows, 3, 4), InvalidInput);
}

TEST(RefineClusters, RejectsBadInput) {
  const Eigen::MatrixXd x = Eigen::MatrixXd::Random(10, 2);
  const Eigen::VectorXi labels = Eigen::VectorXi::Zero(10);
  EXPECT_THROW(refine_clusters(x, Eigen::VectorXi::Zero(9), 2), InvalidInput);
  EXPECT_THROW(refine_clusters(x, Eigen::VectorXi::Constant(10, 2), 2), InvalidInput);
  EXPECT_THROW(refine_clusters(x, labels, 0), InvalidInput);
  EXPECT_THROW(refine_clusters(x, labels, 2, {.regularisation = 0}), InvalidInput);
  Eigen::MatrixXd bad = x;
  bad(3, 1) = std::nan("");
  EXPECT_THROW(refine_clusters(bad, labels, 2), InvalidInput);
}

namespace {

/// Two overlapping Gaussian clouds in the plane: 600 points around (0, 0) with sd 1 and 150
/// around (1.5, 0) with sd 0.5. `bayes` is each point's most probable cloud under the true
/// parameters (the best any classifier can do).
Eigen::MatrixXd overlapping_clouds(Eigen::VectorXi& bayes) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> unit(0.0, 1.0);
  const int big = 600, small = 150;
  Eigen::MatrixXd x(big + small, 2);
  for (int i = 0; i < big; ++i) x.row(i) << unit(rng), unit(rng);
  for (int i = 0; i < small; ++i) x.row(big + i) << 1.5 + 0.5 * unit(rng), 0.5 * unit(rng);
  bayes.resize(x.rows());
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    const double a = std::log(0.8) - 0.5 * x.row(i).squaredNorm();
    const double b = std::log(0.2) - 2.0 * std::log(0.5) -
                     0.5 * (x.row(i) - Eigen::RowVector2d(1.5, 0.0)).squaredNorm() / 0.25;
    bayes(i) = b > a ? 1 : 0;
  }
  return x;
}

}  // namespace

// Classification EM fits each Gaussian to a hard partition: the small cloud's share of the
// overlap is cut off, its covariance shrinks and the boundary moves toward it. Mixture EM from
// that partition recovers the Bayes classifier of the true clouds.
TEST(MixtureEm, RemovesTheBiasOfClassificationEmOnOverlappingClouds) {
  Eigen::VectorXi bayes;
  const Eigen::MatrixXd x = overlapping_clouds(bayes);
  const KMeansResult km = kmeans(x, {.clusters = 2, .restarts = 4, .seed = 1});
  const Eigen::VectorXi cem = refine_clusters(x, km.labels, 2);
  const MixtureFit em = mixture_em(x, cem, 2);
  const double cem_agreement = agreement(cem, bayes), em_agreement = agreement(em.labels, bayes);
  EXPECT_GT(em_agreement, 0.95);
  EXPECT_GT(em_agreement, cem_agreement + 0.1) << "classification EM " << cem_agreement;
  EXPECT_GT(em.iterations, 1);
}

// EM ends with a likelihood above that of the mixture fitted to its start; with no iterations
// it returns the start partition and that mixture's likelihood.
TEST(MixtureEm, RaisesTheLikelihoodOfTheStartMixture) {
  Eigen::VectorXi bayes;
  const Eigen::MatrixXd x = overlapping_clouds(bayes);
  const KMeansResult km = kmeans(x, {.clusters = 2, .restarts = 4, .seed = 1});
  const MixtureFit start = mixture_em(x, km.labels, 2, {.mixture_iterations = 0});
  const MixtureFit em = mixture_em(x, km.labels, 2);
  EXPECT_EQ(start.iterations, 0);
  EXPECT_EQ(agreement(start.labels, km.labels), 1.0);
  EXPECT_TRUE(std::isfinite(start.log_likelihood));
  EXPECT_GT(em.log_likelihood, start.log_likelihood);
}

TEST(MixtureEm, NeverEmptiesAClusterAndIsThreadCountIndependent) {
  Eigen::MatrixXd x(60, 2);
  Eigen::VectorXi labels = Eigen::VectorXi::Zero(60);
  for (int i = 0; i < 60; ++i) x.row(i) << std::cos(i * 0.1), std::sin(i * 0.1);
  labels(10) = labels(30) = labels(50) = 1;
  const MixtureFit fit = mixture_em(x, labels, 2);
  EXPECT_GE((fit.labels.array() == 1).count(), 3);
  EXPECT_GE((fit.labels.array() == 0).count(), 3);
  // the start partition comes back with its own score, not that of the mixture EM reached
  const MixtureFit start = mixture_em(x, labels, 2, {.mixture_iterations = 0});
  ASSERT_EQ(fit.labels, start.labels) << "EM would empty cluster 1 here";
  EXPECT_EQ(fit.iterations, 0);
  EXPECT_EQ(fit.log_likelihood, start.log_likelihood);
  // a start cluster too small for a covariance (2 rows, 2 features): comes back, scored
  // -infinity so that it never beats a start the refinement can fit
  Eigen::VectorXi tiny = Eigen::VectorXi::Zero(60);
  tiny(5) = tiny(6) = 1;
  const MixtureFit small = mixture_em(x, tiny, 2);
  EXPECT_EQ(small.labels, tiny);
  EXPECT_EQ(small.log_likelihood, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(classification_log_likelihood(x, tiny, 2), -std::numeric_limits<double>::infinity());
  tiny(7) = 1;  // three rows: enough for a 2 x 2 covariance
  EXPECT_TRUE(std::isfinite(classification_log_likelihood(x, tiny, 2)));
  // an empty start cluster: the same
  const MixtureFit empty = mixture_em(x, Eigen::VectorXi::Zero(60), 2);
  EXPECT_EQ(empty.labels, Eigen::VectorXi::Zero(60));
  EXPECT_EQ(empty.log_likelihood, -std::numeric_limits<double>::infinity());

  Eigen::VectorXi bayes;
  const Eigen::MatrixXd y = overlapping_clouds(bayes);
  MixtureFit one, two;
  {
    oneapi::tbb::global_control c(oneapi::tbb::global_control::max_allowed_parallelism, 1);
    one = mixture_em(y, bayes, 2);
  }
  {
    oneapi::tbb::global_control c(oneapi::tbb::global_control::max_allowed_parallelism, 2);
    two = mixture_em(y, bayes, 2);
  }
  EXPECT_EQ(one.labels, two.labels);
  EXPECT_EQ(one.log_likelihood, two.log_likelihood);
}

TEST(MixtureEm, RejectsBadInput) {
  const Eigen::MatrixXd x = Eigen::MatrixXd::Random(10, 2);
  const Eigen::VectorXi labels = Eigen::VectorXi::Zero(10);
  EXPECT_THROW(mixture_em(x, Eigen::VectorXi::Zero(9), 2), InvalidInput);
  EXPECT_THROW(mixture_em(x, Eigen::VectorXi::Constant(10, 2), 2), InvalidInput);
  EXPECT_THROW(mixture_em(x, labels, 2, {.mixture_iterations = -1}), InvalidInput);
  EXPECT_THROW(mixture_em(x, labels, 2, {.mixture_tolerance = std::nan("")}), InvalidInput);
}

TEST(RefineClusters, HistogramQuantilesInterpolateInsideTheBin) {
  Eigen::MatrixXd rows = Eigen::MatrixXd::Zero(2, 2 * 4);
  rows(0, 1) = 1.0;                 // descriptor 0: all mass in bin 1 = [0.25, 0.5)
  rows(0, 4 + 0) = rows(0, 4 + 3) = 2.0;  // descriptor 1: half in bin 0, half in bin 3 (unnormalised)
  const Eigen::MatrixXd q = histogram_quantiles(rows, 2, 4, {0.25, 0.5, 0.75});
  ASSERT_EQ(q.cols(), 6);
  EXPECT_DOUBLE_EQ(q(0, 0), 0.3125);  // a quarter of the way through bin 1
  EXPECT_DOUBLE_EQ(q(0, 1), 0.375);
  EXPECT_DOUBLE_EQ(q(0, 2), 0.4375);
  EXPECT_DOUBLE_EQ(q(0, 3), 0.125);   // the middle of bin 0
  EXPECT_DOUBLE_EQ(q(0, 4), 0.25);    // the end of bin 0: the median of a split histogram
  EXPECT_DOUBLE_EQ(q(0, 5), 0.875);   // the middle of bin 3
  EXPECT_EQ(q.row(1), Eigen::RowVectorXd::Zero(6)) << "an empty row gives 0";
  EXPECT_THROW(histogram_quantiles(rows, 3, 4, {0.5}), InvalidInput);
  EXPECT_THROW(histogram_quantiles(rows, 2, 4, {1.5}), InvalidInput);
}

// Quartiles tell apart edges whose faces have the same mean but a different spread (a limb
// edge near the torso holds thin and thick faces; a mid-torso edge medium ones).
TEST(RefineClusters, QuartilesSeparateSameMeanDifferentSpread) {
  Eigen::MatrixXd rows = Eigen::MatrixXd::Zero(2, 10);
  rows(0, 4) = rows(0, 5) = 1.0;  // concentrated around 0.5
  rows(1, 0) = rows(1, 9) = 1.0;  // split between 0.05 and 0.95
  const Eigen::MatrixXd m = histogram_means(rows, 1, 10), q = histogram_quantiles(rows, 1, 10, {0.25, 0.75});
  EXPECT_NEAR(m(0, 0), m(1, 0), 1e-12);
  EXPECT_GT(q(0, 0) - q(1, 0), 0.3);
  EXPECT_GT(q(1, 1) - q(0, 1), 0.3);
}

namespace {

/// Two clouds that drift in opposite directions along a known coordinate t in [0, 1]: x0 = t in
/// cloud 0 and 1 - t in cloud 1 (noise 0.02), x1 noise only. Their marginals in x are the same,
/// so plain Gaussians cannot tell them apart; given t they barely overlap.
Eigen::MatrixXd drifting_clouds(int per_cloud, Eigen::VectorXi& truth, Eigen::MatrixXd& t) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> along(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 0.02);
  Eigen::MatrixXd x(2 * per_cloud, 2);
  t.resize(2 * per_cloud, 1);
  truth.resize(2 * per_cloud);
  for (int i = 0; i < 2 * per_cloud; ++i) {
    truth(i) = i % 2;
    t(i, 0) = along(rng);
    x(i, 0) = (truth(i) == 0 ? t(i, 0) : 1.0 - t(i, 0)) + noise(rng);
    x(i, 1) = noise(rng);
  }
  return x;
}

/// `labels` with every `every`-th row moved to the other of two clusters.
Eigen::VectorXi with_flips(Eigen::VectorXi labels, int every) {
  for (Eigen::Index i = 0; i < labels.size(); i += every) labels(i) = 1 - labels(i);
  return labels;
}

}  // namespace

// With the drift coordinate as a covariate, each cluster's mean follows it (a regression), and
// a start with a third of the rows mislabelled is corrected; plain Gaussians cannot do it.
TEST(RefineClusters, CovariatesSeparateCloudsThatDriftApart) {
  Eigen::VectorXi truth;
  Eigen::MatrixXd t;
  const Eigen::MatrixXd x = drifting_clouds(200, truth, t);
  const Eigen::VectorXi start = with_flips(truth, 3);
  ASSERT_LT(agreement(start, truth), 0.7);
  const RefineClustersParams plain_ls{.covariate_ridge = 0.0};
  const Eigen::VectorXi with_t = refine_clusters(x, start, 2, plain_ls, t);
  const MixtureFit mixture = mixture_em(x, with_t, 2, plain_ls, t);
  EXPECT_GT(agreement(with_t, truth), 0.95);
  EXPECT_GT(agreement(mixture.labels, truth), 0.95);
  const Eigen::VectorXi without = refine_clusters(x, start, 2);
  EXPECT_LT(agreement(mixture_em(x, without, 2).labels, truth), 0.8);
  // the likelihood with the covariate scores the true partition above the flipped start
  EXPECT_GT(classification_log_likelihood(x, truth, 2, plain_ls, t),
            classification_log_likelihood(x, start, 2, plain_ls, t));
  // the default ridge shrinks the slopes a little and still separates them
  EXPECT_GT(agreement(refine_clusters(x, start, 2, {}, t), truth), 0.95);
}

// With covariates the result does not depend on the thread count either; a covariate that is
// constant inside a cluster gets slope 0 and leaves that cluster a plain Gaussian.
TEST(RefineClusters, CovariatesAreThreadCountIndependentAndAConstantCovariateIsHarmless) {
  Eigen::VectorXi truth;
  Eigen::MatrixXd t;
  const Eigen::MatrixXd x = drifting_clouds(150, truth, t);
  const Eigen::VectorXi start = with_flips(truth, 5);
  MixtureFit one, two;
  {
    oneapi::tbb::global_control c(oneapi::tbb::global_control::max_allowed_parallelism, 1);
    one = mixture_em(x, refine_clusters(x, start, 2, {}, t), 2, {}, t);
  }
  {
    oneapi::tbb::global_control c(oneapi::tbb::global_control::max_allowed_parallelism, 2);
    two = mixture_em(x, refine_clusters(x, start, 2, {}, t), 2, {}, t);
  }
  EXPECT_EQ(one.labels, two.labels);
  EXPECT_EQ(one.log_likelihood, two.log_likelihood);

  Eigen::VectorXi bayes;
  const Eigen::MatrixXd y = overlapping_clouds(bayes);
  const Eigen::MatrixXd constant = Eigen::MatrixXd::Constant(y.rows(), 1, 0.5);
  const RefineClustersParams plain_ls{.covariate_ridge = 0.0};
  EXPECT_NEAR(classification_log_likelihood(y, bayes, 2, plain_ls, constant),
              classification_log_likelihood(y, bayes, 2), 1e-6);
  EXPECT_EQ(refine_clusters(y, bayes, 2, plain_ls, constant), refine_clusters(y, bayes, 2));
}

// Zero covariate columns are no covariates: the same partitions and scores.
TEST(RefineClusters, NoCovariateColumnsMeansPlainGaussians) {
  Eigen::VectorXi bayes;
  const Eigen::MatrixXd x = overlapping_clouds(bayes);
  const Eigen::MatrixXd none(x.rows(), 0);
  const Eigen::VectorXi start = with_flips(bayes, 4);
  EXPECT_EQ(refine_clusters(x, start, 2, {}, none), refine_clusters(x, start, 2));
  EXPECT_EQ(mixture_em(x, start, 2, {}, none).log_likelihood, mixture_em(x, start, 2).log_likelihood);
  EXPECT_EQ(classification_log_likelihood(x, start, 2, {}, none),
            classification_log_likelihood(x, start, 2));
}

TEST(RefineClusters, RejectsBadCovariates) {
  const Eigen::MatrixXd x = Eigen::MatrixXd::Random(20, 2);
  const Eigen::VectorXi labels = Eigen::VectorXi::Zero(20);
  EXPECT_THROW(refine_clusters(x, labels, 1, {}, Eigen::MatrixXd::Zero(19, 1)), InvalidInput);
  EXPECT_THROW(mixture_em(x, labels, 1, {}, Eigen::MatrixXd::Zero(19, 1)), InvalidInput);
  Eigen::MatrixXd nan = Eigen::MatrixXd::Zero(20, 1);
  nan(3, 0) = std::nan("");
  EXPECT_THROW(refine_clusters(x, labels, 1, {}, nan), InvalidInput);
  EXPECT_THROW(refine_clusters(x, labels, 1, {.covariate_ridge = -1.0}, Eigen::MatrixXd::Zero(20, 1)),
               InvalidInput);
  EXPECT_THROW(classification_log_likelihood(x, labels, 1, {}, Eigen::MatrixXd::Zero(19, 1)),
               InvalidInput);
}

// The classification log-likelihood written out: per cluster, its rows' Gaussian log densities
// (mean, covariance + regularisation I, prior = share), -p/2 log(2 pi) per row included, so it
// is on the scale of the mixture log-likelihood it is compared with.
TEST(RefineClusters, ClassificationLikelihoodIsTheSumOfOwnClusterLogDensities) {
  Eigen::VectorXi bayes;
  const Eigen::MatrixXd x = overlapping_clouds(bayes);
  const double reg = 1e-3;
  const double n = static_cast<double>(x.rows());
  std::vector<Eigen::MatrixXd> centred(2);
  Eigen::MatrixXd pooled = Eigen::MatrixXd::Zero(2, 2);  // within-cluster scatter / n
  for (int c = 0; c < 2; ++c) {
    std::vector<Eigen::Index> rows;
    for (Eigen::Index r = 0; r < x.rows(); ++r)
      if (bayes(r) == c) rows.push_back(r);
    const Eigen::MatrixXd xc = x(rows, Eigen::all);
    centred[c] = xc.rowwise() - xc.colwise().mean();
    pooled += centred[c].transpose() * centred[c] / n;
  }
  // With pooling s, each covariance takes k = s n / C pseudo-rows of the pooled one.
  for (const double pooling : {0.0, 0.5, 4.0}) {
    double expected = 0.0;
    for (int c = 0; c < 2; ++c) {
      const Eigen::MatrixXd& d = centred[c];
      const double size = static_cast<double>(d.rows()), k = pooling * n / 2.0;
      const Eigen::MatrixXd cov = (d.transpose() * d + k * pooled) / (size + k) +
                                  reg * Eigen::MatrixXd::Identity(2, 2);
      const Eigen::MatrixXd inverse = cov.inverse();
      for (Eigen::Index i = 0; i < d.rows(); ++i)
        expected += std::log(size / n) - std::log(2.0 * 3.14159265358979323846) -
                    0.5 * std::log(cov.determinant()) - 0.5 * d.row(i) * inverse * d.row(i).transpose();
    }
    EXPECT_NEAR(classification_log_likelihood(x, bayes, 2, {.regularisation = reg, .covariance_pooling = pooling}),
                expected, 1e-9 * std::abs(expected)) << "pooling " << pooling;
  }
}

// A part with fewer edges than the features have dimensions (a head of 4 edges per shape, 15
// quartile features) has no covariance of its own. Shrinking every covariance toward the
// pooled within-cluster covariance (Friedman 1989) lets it be fitted; without pooling the
// refinement cannot fit it and keeps the start.
TEST(RefineClusters, PoolingFitsAClusterSmallerThanItsDimension) {
  constexpr int p = 12, big = 300, small = 8;  // small < p + 1
  std::mt19937_64 rng(5);
  std::normal_distribution<double> unit(0.0, 1.0);
  Eigen::MatrixXd x(big + small, p);
  Eigen::VectorXi truth = Eigen::VectorXi::Zero(big + small);
  for (int i = 0; i < big + small; ++i)
    for (int j = 0; j < p; ++j) x(i, j) = unit(rng) + (i >= big ? 2.5 : 0.0);
  truth.tail(small).setOnes();
  Eigen::VectorXi start = truth;  // two of the small cluster's rows start in the big one
  start(big) = start(big + 1) = 0;
  start(2) = start(3) = 1;  // and two of the big one's in the small one
  const Eigen::VectorXi alone = refine_clusters(x, start, 2);
  EXPECT_EQ(alone, start) << "without pooling a cluster of 8 rows in 12 dimensions is not fitted";
  const Eigen::VectorXi pooled = refine_clusters(x, start, 2, {.covariance_pooling = 1.0});
  EXPECT_EQ(pooled, truth);
  const MixtureFit mixture = mixture_em(x, start, 2, {.covariance_pooling = 1.0});
  EXPECT_EQ(mixture.labels, truth);
  EXPECT_TRUE(std::isfinite(classification_log_likelihood(x, truth, 2, {.covariance_pooling = 1.0})));
  EXPECT_EQ(classification_log_likelihood(x, truth, 2), -std::numeric_limits<double>::infinity());
  EXPECT_THROW(refine_clusters(x, start, 2, {.covariance_pooling = -1.0}), InvalidInput);
  EXPECT_THROW(refine_clusters(x, start, 2, {.covariance_pooling = std::nan("")}), InvalidInput);
  // the pseudo-rows count toward the p + 1 rows: with k = 0.02 x 308 / 2 = 3 of them a cluster
  // needs 10 rows of its own, so the 8-row cluster is not fitted; infinite pooling is one
  // shared covariance
  EXPECT_EQ(refine_clusters(x, start, 2, {.covariance_pooling = 0.02}), start);
  EXPECT_EQ(refine_clusters(x, start, 2, {.covariance_pooling = std::numeric_limits<double>::infinity()}),
            truth);
}

// With covariates a pooled cluster needs 2 + q rows of its own: 3 rows with one covariate are
// scored, 2 are not.
TEST(RefineClusters, PooledClustersNeedTheirRegressionsRows) {
  std::mt19937_64 rng(9);
  std::normal_distribution<double> unit(0.0, 1.0);
  Eigen::MatrixXd x(43, 4), t(43, 1);
  Eigen::VectorXi labels = Eigen::VectorXi::Zero(43);
  for (int i = 0; i < 43; ++i) {
    t(i, 0) = 0.02 * i;
    for (int j = 0; j < 4; ++j) x(i, j) = unit(rng) + (i >= 40 ? 5.0 : 0.0);
  }
  labels.tail(3).setOnes();
  const RefineClustersParams pooled{.covariance_pooling = 1.0};
  EXPECT_TRUE(std::isfinite(classification_log_likelihood(x, labels, 2, pooled, t)));
  labels(40) = 0;
  EXPECT_EQ(classification_log_likelihood(x, labels, 2, pooled, t), -std::numeric_limits<double>::infinity());
}
