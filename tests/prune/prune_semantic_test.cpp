#include <cosk/core/errors.h>
#include <cosk/prune/prune_semantic.h>

#include "prune/skeleton_fixtures.h"

#include <gtest/gtest.h>

using namespace cosk;

TEST(PruneSemantic, FixesAnIsolatedWrongLabelOnAChain) {
  const Skeleton s = test::chain(20);
  Eigen::VectorXi labels = Eigen::VectorXi::Zero(20);
  labels(11) = 2;
  const Eigen::VectorXi out = prune_semantic(s, labels);
  EXPECT_EQ(out, Eigen::VectorXi::Zero(20));
}

TEST(PruneSemantic, KeepsACorrectTwoPartLabelling) {
  const Skeleton s = test::chain(20);
  Eigen::VectorXi labels(20);
  for (int i = 0; i < 20; ++i) labels(i) = i < 10 ? 0 : 1;
  EXPECT_EQ(prune_semantic(s, labels), labels);
  // also when far more edges than the default 10 % are processed
  EXPECT_EQ(prune_semantic(s, labels, {.fraction = 0.5}), labels);
}

TEST(PruneSemantic, FixesWrongLabelsOnEveryArmOfAStar) {
  const Skeleton s = test::star(4, 10);  // arm a = edges 10a .. 10a+9
  Eigen::VectorXi truth(40), labels(40);
  for (int e = 0; e < 40; ++e) truth(e) = e / 10;
  labels = truth;
  labels(5) = 3;
  labels(26) = 0;
  EXPECT_EQ(prune_semantic(s, labels), truth);
}

TEST(PruneSemantic, RepairsScatteredLabelNoiseOnAStar) {
  const Skeleton s = test::star(4, 25);  // arm a = edges 25a .. 25a+24
  Eigen::VectorXi truth(100);
  for (int e = 0; e < 100; ++e) truth(e) = e / 25;
  Eigen::VectorXi noisy = truth;
  for (int e : {3, 11, 19, 30, 41, 57, 66, 78, 85, 97}) noisy(e) = (truth(e) + 1 + e % 3) % 4;
  const Eigen::VectorXi out = prune_semantic(s, noisy);
  EXPECT_EQ((out.array() != truth.array()).count(), 0);
  // with fewer steps than noisy edges, every step still repairs one
  const Eigen::VectorXi part = prune_semantic(s, noisy, {.fraction = 0.05});
  EXPECT_EQ((part.array() != truth.array()).count(), 5);
}

TEST(PruneSemantic, FillsUnknownLabelsFromNeighboursAndRemovesNothing) {
  const Skeleton s = test::chain(10);
  Eigen::VectorXi labels(10);
  labels << 1, 1, 1, -1, -1, 1, 1, 2, 2, -1;
  const Eigen::VectorXi out = prune_semantic(s, labels, {.fraction = 0.0});
  ASSERT_EQ(out.size(), 10);
  Eigen::VectorXi expected(10);
  expected << 1, 1, 1, 1, 1, 1, 1, 2, 2, 2;
  EXPECT_EQ(out, expected);
}

TEST(PruneSemantic, ProcessesOnlyTheRequestedFraction) {
  const Skeleton s = test::chain(20);
  Eigen::VectorXi labels = Eigen::VectorXi::Zero(20);
  labels(4) = 1;
  labels(15) = 1;
  // one step fixes one of the two isolated labels, the default two steps fix both
  const Eigen::VectorXi one = prune_semantic(s, labels, {.fraction = 0.05});
  EXPECT_EQ((one.array() != 0).count(), 1);
  EXPECT_EQ(prune_semantic(s, labels), Eigen::VectorXi::Zero(20));
}

TEST(PruneSemantic, RejectsBadInput) {
  const Skeleton s = test::chain(5);
  EXPECT_THROW(prune_semantic(s, Eigen::VectorXi::Zero(4)), InvalidInput);
  EXPECT_THROW(prune_semantic(s, Eigen::VectorXi::Constant(5, -2)), InvalidInput);
  EXPECT_THROW(prune_semantic(s, Eigen::VectorXi::Zero(5), {.fraction = 1.5}), InvalidInput);
  Skeleton bad = s;
  bad.edges(2, 1) = 17;
  EXPECT_THROW(prune_semantic(bad, Eigen::VectorXi::Zero(5)), InvalidInput);
}
