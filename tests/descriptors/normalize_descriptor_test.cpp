#include <cosk/core/errors.h>
#include <cosk/descriptors/normalize_descriptor.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace cosk;

TEST(NormalizeDescriptor, MapsToUnitIntervalAndKeepsOrder) {
  Eigen::VectorXd v(200);
  for (int i = 0; i < 200; ++i) v(i) = std::sin(0.37 * i) * 5.0 + 0.01 * i;
  const Eigen::VectorXd w = Eigen::VectorXd::Ones(200);
  const Eigen::VectorXd n = normalize_descriptor(v, w);
  EXPECT_GE(n.minCoeff(), 0.0);
  EXPECT_LE(n.maxCoeff(), 1.0);
  EXPECT_DOUBLE_EQ(n.minCoeff(), 0.0);
  EXPECT_DOUBLE_EQ(n.maxCoeff(), 1.0);
  for (int i = 0; i < 200; ++i)
    for (int j = 0; j < 200; ++j)
      if (v(i) < v(j)) {
        ASSERT_LE(n(i), n(j));
      }
}

TEST(NormalizeDescriptor, ClampsOutliersByAreaPercentiles) {
  // 98 faces with values 1..98, plus two far outliers of negligible area.
  Eigen::VectorXd v(100), w(100);
  for (int i = 0; i < 98; ++i) v(i) = i + 1, w(i) = 1.0;
  v(98) = -1e6, w(98) = 1e-6;
  v(99) = 1e6, w(99) = 1e-6;
  const Eigen::VectorXd n = normalize_descriptor(v, w);
  EXPECT_EQ(n(98), 0.0);
  EXPECT_EQ(n(99), 1.0);
  // The bulk spreads over [0, 1] instead of collapsing near 0.5.
  EXPECT_LT(n(10), 0.15);
  EXPECT_GT(n(88), 0.85);
}

TEST(NormalizeDescriptor, InvariantToAffineChangeOfTheRawValues) {
  Eigen::VectorXd v(50), w(50);
  for (int i = 0; i < 50; ++i) v(i) = std::exp(0.1 * i), w(i) = 1.0 + (i % 3);
  const Eigen::VectorXd a = normalize_descriptor(v, w);
  const Eigen::VectorXd b = normalize_descriptor((3.0 * v).array() + 11.0, w);
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(NormalizeDescriptor, ConstantMapsToOneHalf) {
  const Eigen::VectorXd n =
      normalize_descriptor(Eigen::VectorXd::Constant(10, 4.2), Eigen::VectorXd::Ones(10));
  EXPECT_EQ(n, Eigen::VectorXd::Constant(10, 0.5));
}

TEST(NormalizeDescriptor, NonFiniteValueThrowsSolverErrorNamingTheDescriptor) {
  Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(10, 0, 1);
  v(3) = std::nan("");
  try {
    normalize_descriptor(v, Eigen::VectorXd::Ones(10), {.name = "cow.off: sdf"});
    ADD_FAILURE() << "no exception";
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("sdf"), std::string::npos);
  }
}

TEST(NormalizeDescriptor, BadArgumentsThrowInvalidInput) {
  const Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(10, 0, 1);
  EXPECT_THROW(normalize_descriptor(v, Eigen::VectorXd::Ones(9)), InvalidInput);
  EXPECT_THROW(normalize_descriptor(v, -Eigen::VectorXd::Ones(10)), InvalidInput);
  EXPECT_THROW(normalize_descriptor(v, Eigen::VectorXd::Ones(10),
                                    {.lower_percentile = 0.6, .upper_percentile = 0.4}),
               InvalidInput);
}
