#include <cosk/core/errors.h>
#include <cosk/segment/evaluate_segmentation.h>
#include <cosk/segment/match_labels.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

using namespace cosk;

namespace {

double brute_force_assignment(const Eigen::MatrixXd& s) {
  // Maximum over injective maps of the smaller side into the larger one.
  const bool rows_small = s.rows() <= s.cols();
  const Eigen::MatrixXd m = rows_small ? s : Eigen::MatrixXd(s.transpose());
  std::vector<int> cols(static_cast<size_t>(m.cols()));
  std::iota(cols.begin(), cols.end(), 0);
  double best = -1e300;
  do {
    double total = 0;
    for (Eigen::Index r = 0; r < m.rows(); ++r) total += m(r, cols[static_cast<size_t>(r)]);
    best = std::max(best, total);
  } while (std::next_permutation(cols.begin(), cols.end()));
  return best;
}

Eigen::VectorXi vec(std::initializer_list<int> v) {
  Eigen::VectorXi out(static_cast<Eigen::Index>(v.size()));
  std::copy(v.begin(), v.end(), out.data());
  return out;
}

}  // namespace

TEST(MatchLabels, MatchesBruteForce) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> unit(-1.0, 3.0);
  for (int rows = 1; rows <= 6; ++rows)
    for (int cols = 1; cols <= 6; ++cols) {
      Eigen::MatrixXd s(rows, cols);
      for (int i = 0; i < rows; ++i)
        for (int j = 0; j < cols; ++j) s(i, j) = unit(rng);
      const LabelMatching m = match_labels(s);
      EXPECT_NEAR(m.total, brute_force_assignment(s), 1e-9) << rows << "x" << cols;
      // One-to-one, as many pairs as the smaller side.
      int matched = 0;
      std::vector<bool> used(static_cast<size_t>(cols), false);
      for (int r = 0; r < rows; ++r) {
        const int c = m.row_to_col[static_cast<size_t>(r)];
        if (c < 0) continue;
        ++matched;
        EXPECT_FALSE(used[static_cast<size_t>(c)]);
        used[static_cast<size_t>(c)] = true;
        EXPECT_EQ(m.col_to_row[static_cast<size_t>(c)], r);
      }
      EXPECT_EQ(matched, std::min(rows, cols));
    }
}

TEST(MatchLabels, RejectsNonFiniteScores) {
  Eigen::MatrixXd s = Eigen::MatrixXd::Zero(2, 2);
  s(0, 1) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(match_labels(s), InvalidInput);
}

TEST(SegmentationAccuracy, IsOneUnderAPermutation) {
  const Eigen::VectorXi truth = vec({0, 0, 1, 1, 2, 2, 2});
  const Eigen::VectorXi pred = vec({5, 5, 3, 3, 0, 0, 0});
  EXPECT_DOUBLE_EQ(segmentation_accuracy({.predicted = pred, .truth = truth}), 1.0);
}

TEST(SegmentationAccuracy, WeighsFacesByArea) {
  const Eigen::VectorXi truth = vec({0, 0, 1, 1});
  const Eigen::VectorXi pred = vec({0, 0, 0, 1});  // face 2 wrong
  Eigen::VectorXd area(4);
  area << 1, 1, 6, 2;
  EXPECT_DOUBLE_EQ(segmentation_accuracy({.predicted = pred, .truth = truth}), 0.75);
  // Best matching with areas: pred 0 -> truth 1 (area 6) beats pred 0 -> truth 0 (area 2).
  EXPECT_DOUBLE_EQ(segmentation_accuracy({.predicted = pred, .truth = truth, .face_area = area}),
                   0.6);
}

TEST(SegmentationAccuracy, HandlesMoreOrFewerPredictedLabels) {
  const Eigen::VectorXi truth = vec({0, 0, 0, 1, 1, 1});
  EXPECT_DOUBLE_EQ(segmentation_accuracy({.predicted = vec({0, 0, 0, 0, 0, 0}), .truth = truth}),
                   0.5);
  EXPECT_DOUBLE_EQ(segmentation_accuracy({.predicted = vec({0, 0, 2, 1, 1, 1}), .truth = truth}),
                   5.0 / 6.0);
}

TEST(SegmentationAccuracy, IgnoresUnlabelledFaces) {
  EXPECT_DOUBLE_EQ(
      segmentation_accuracy({.predicted = vec({0, 1, 1, 0}), .truth = vec({0, 1, -1, -1})}), 1.0);
}

TEST(SegmentationAccuracy, RejectsBadInput) {
  EXPECT_THROW(segmentation_accuracy({.predicted = vec({0, 1}), .truth = vec({0})}),
               InvalidInput);
  EXPECT_THROW(segmentation_accuracy({.predicted = vec({-1}), .truth = vec({0})}), InvalidInput);
  EXPECT_THROW(segmentation_accuracy({.predicted = vec({0}), .truth = vec({-1})}), InvalidInput);
  EXPECT_THROW(family_accuracy({}), InvalidInput);
}

TEST(FamilyAccuracy, UsesOneMatchingForAllShapes) {
  // Shape a: predicted ids equal truth ids; shape b: ids swapped. Each alone is perfect, but a
  // consistent (family) matching can only be right on one of them.
  const LabelledShape a{.name = "a", .predicted = vec({0, 0, 1, 1}), .truth = vec({0, 0, 1, 1})};
  const LabelledShape b{.name = "b", .predicted = vec({1, 1, 1, 0}), .truth = vec({0, 0, 0, 1})};
  const FamilyAccuracy r = family_accuracy({a, b});
  EXPECT_DOUBLE_EQ(r.best_shape_accuracy[0], 1.0);
  EXPECT_DOUBLE_EQ(r.best_shape_accuracy[1], 1.0);
  EXPECT_DOUBLE_EQ(r.mean_best_shape_accuracy, 1.0);
  // Identity matching: a = 1, b = 0 -> mean 0.5; swapped: a = 0, b = 1 -> 0.5. Either way 0.5.
  EXPECT_DOUBLE_EQ(r.accuracy, 0.5);
  EXPECT_DOUBLE_EQ(r.shape_accuracy[0] + r.shape_accuracy[1], 1.0);
}

TEST(FamilyAccuracy, IsOneForAConsistentPermutation) {
  const LabelledShape a{.predicted = vec({2, 2, 0, 1}), .truth = vec({0, 0, 1, 2})};
  const LabelledShape b{.predicted = vec({0, 1, 2, 2, 2}), .truth = vec({1, 2, 0, 0, 0})};
  const FamilyAccuracy r = family_accuracy({a, b});
  EXPECT_DOUBLE_EQ(r.accuracy, 1.0);
  ASSERT_EQ(r.matched_truth.size(), 3u);
  EXPECT_EQ(r.matched_truth[0], 1);  // predicted 0 is truth 1
  EXPECT_EQ(r.matched_truth[1], 2);
  EXPECT_EQ(r.matched_truth[2], 0);
}

TEST(FamilyAccuracy, NeverExceedsPerShapeAccuracy) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> label(0, 2);
  std::vector<LabelledShape> family;
  for (int s = 0; s < 5; ++s) {
    LabelledShape shape;
    shape.truth.resize(30);
    shape.predicted.resize(30);
    shape.face_area = Eigen::VectorXd::LinSpaced(30, 0.5, 2.0);
    for (int f = 0; f < 30; ++f) {
      shape.truth(f) = f / 10;
      shape.predicted(f) = f % 7 == 0 ? label(rng) : (shape.truth(f) + s) % 3;
    }
    family.push_back(shape);
  }
  const FamilyAccuracy r = family_accuracy(family);
  for (size_t s = 0; s < family.size(); ++s)
    EXPECT_LE(r.shape_accuracy[s], r.best_shape_accuracy[s] + 1e-12);
  EXPECT_LE(r.accuracy, r.mean_best_shape_accuracy + 1e-12);
  EXPECT_LT(r.accuracy, 0.7);  // the per-shape rotation of ids is inconsistent
  EXPECT_GT(r.mean_best_shape_accuracy, 0.8);
}
