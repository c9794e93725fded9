#include <cosk/segment/evaluate_segmentation.h>

#include <cosk/core/errors.h>
#include <cosk/segment/match_labels.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace cosk {
namespace {

std::string shape_context(const LabelledShape& shape) {
  return shape.name.empty() ? std::string("segmentation accuracy") : shape.name;
}

void check_shape(const LabelledShape& shape) {
  const std::string ctx = shape_context(shape);
  const Eigen::Index nf = shape.truth.size();
  if (shape.predicted.size() != nf)
    throw InvalidInput(with_context(ctx, std::to_string(shape.predicted.size()) +
                                             " predicted labels for " + std::to_string(nf) +
                                             " true labels"));
  if (shape.face_area.size() != 0 && shape.face_area.size() != nf)
    throw InvalidInput(with_context(ctx, std::to_string(shape.face_area.size()) +
                                             " face areas for " + std::to_string(nf) + " faces"));
  if (nf > 0 && shape.predicted.minCoeff() < 0)
    throw InvalidInput(with_context(ctx, "negative predicted label"));
  if (nf > 0 && shape.truth.minCoeff() < -1)
    throw InvalidInput(with_context(ctx, "true label below -1"));
  if (shape.face_area.size() > 0 &&
      (!shape.face_area.allFinite() || shape.face_area.minCoeff() < 0))
    throw InvalidInput(with_context(ctx, "negative or non-finite face area"));
}

double weight(const LabelledShape& shape, Eigen::Index f) {
  return shape.face_area.size() > 0 ? shape.face_area(f) : 1.0;
}

/// Sorted distinct values of `labels` that are >= 0.
void collect(const Eigen::VectorXi& labels, std::vector<int>& out) {
  for (Eigen::Index i = 0; i < labels.size(); ++i)
    if (labels(i) >= 0) out.push_back(labels(i));
}
void sort_unique(std::vector<int>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}
int index_of(const std::vector<int>& sorted, int value) {
  return static_cast<int>(std::lower_bound(sorted.begin(), sorted.end(), value) - sorted.begin());
}

/// `#pred x #truth` confusion (weights) of one shape, divided by its labelled weight.
Eigen::MatrixXd normalised_confusion(const LabelledShape& shape, const std::vector<int>& pred,
                                     const std::vector<int>& truth) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(pred.size()),
                                            static_cast<Eigen::Index>(truth.size()));
  double total = 0.0;
  for (Eigen::Index f = 0; f < shape.truth.size(); ++f) {
    if (shape.truth(f) < 0) continue;
    const double w = weight(shape, f);
    m(index_of(pred, shape.predicted(f)), index_of(truth, shape.truth(f))) += w;
    total += w;
  }
  if (!(total > 0.0))
    throw InvalidInput(with_context(shape_context(shape), "no labelled face with positive area"));
  return m / total;
}

double matched_fraction(const Eigen::MatrixXd& confusion, const std::vector<int>& row_to_col) {
  double sum = 0.0;
  for (size_t r = 0; r < row_to_col.size(); ++r)
    if (row_to_col[r] >= 0) sum += confusion(static_cast<Eigen::Index>(r), row_to_col[r]);
  return std::clamp(sum, 0.0, 1.0);
}

}  // namespace

double segmentation_accuracy(const LabelledShape& shape) {
  check_shape(shape);
  std::vector<int> pred, truth;
  collect(shape.predicted, pred);
  collect(shape.truth, truth);
  sort_unique(pred);
  sort_unique(truth);
  const Eigen::MatrixXd confusion = normalised_confusion(shape, pred, truth);
  return matched_fraction(confusion, match_labels(confusion).row_to_col);
}

FamilyAccuracy family_accuracy(const std::vector<LabelledShape>& shapes) {
  if (shapes.empty()) throw InvalidInput("family accuracy: no shapes");
  FamilyAccuracy result;
  for (const LabelledShape& s : shapes) {
    check_shape(s);
    collect(s.predicted, result.predicted_labels);
    collect(s.truth, result.truth_labels);
  }
  sort_unique(result.predicted_labels);
  sort_unique(result.truth_labels);

  std::vector<Eigen::MatrixXd> confusions;
  confusions.reserve(shapes.size());
  Eigen::MatrixXd summed = Eigen::MatrixXd::Zero(
      static_cast<Eigen::Index>(result.predicted_labels.size()),
      static_cast<Eigen::Index>(result.truth_labels.size()));
  for (const LabelledShape& s : shapes) {
    confusions.push_back(normalised_confusion(s, result.predicted_labels, result.truth_labels));
    summed += confusions.back();
  }
  const LabelMatching matching = match_labels(summed);
  result.matched_truth.assign(result.predicted_labels.size(), -1);
  for (size_t r = 0; r < matching.row_to_col.size(); ++r)
    if (matching.row_to_col[r] >= 0)
      result.matched_truth[r] = result.truth_labels[static_cast<size_t>(matching.row_to_col[r])];

  for (size_t s = 0; s < shapes.size(); ++s) {
    result.shape_accuracy.push_back(matched_fraction(confusions[s], matching.row_to_col));
    result.best_shape_accuracy.push_back(segmentation_accuracy(shapes[s]));
  }
  const auto n = static_cast<double>(shapes.size());
  result.accuracy =
      std::accumulate(result.shape_accuracy.begin(), result.shape_accuracy.end(), 0.0) / n;
  result.mean_best_shape_accuracy =
      std::accumulate(result.best_shape_accuracy.begin(), result.best_shape_accuracy.end(), 0.0) /
      n;
  return result;
}

}  // namespace cosk
