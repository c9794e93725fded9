#pragma once
/// \file
/// Labelling accuracy of co-segmentations, the paper's Eq. 8: the area-weighted fraction of
/// faces whose predicted label equals the true one, after the best one-to-one matching of
/// predicted to true labels (Hungarian algorithm, `match_labels`). Per shape (each shape its own
/// matching) and per family (ONE matching for all shapes: the consistent score).

#include <cosk/core/types.h>

#include <string>
#include <vector>

namespace cosk {

/// A predicted and a true labelling of one shape's faces.
struct LabelledShape {
  std::string name{};          ///< shape name, used in error messages
  Eigen::VectorXi predicted{}; ///< `#F` predicted label (>= 0)
  Eigen::VectorXi truth{};     ///< `#F` true label (>= 0; -1: unlabelled, ignored)
  Eigen::VectorXd face_area{}; ///< `#F` face areas (>= 0); empty: every face weighs 1
};

/// Eq. 8 for one shape with its own best matching; in [0, 1]. Predicted labels without a
/// partner (more predicted than true labels) count as wrong, and so do unmatched true labels.
/// \throws InvalidInput on size mismatch, negative predicted labels or areas, or zero total
///         weight of labelled faces.
double segmentation_accuracy(const LabelledShape& shape);

/// The family score.
struct FamilyAccuracy {
  double accuracy = 0.0;              ///< mean over shapes of Eq. 8 under the family matching
  std::vector<double> shape_accuracy;  ///< per shape, Eq. 8 under the family matching
  std::vector<double> best_shape_accuracy;  ///< per shape, Eq. 8 with its own best matching
  double mean_best_shape_accuracy = 0.0;    ///< mean of `best_shape_accuracy`
  std::vector<int> predicted_labels;  ///< distinct predicted labels of the family, ascending
  std::vector<int> truth_labels;      ///< distinct true labels of the family, ascending
  std::vector<int> matched_truth;     ///< per entry of `predicted_labels`: matched true label,
                                      ///< or -1
};

/// Eq. 8 for a family with one matching of predicted to true labels for all shapes, chosen to
/// maximise the mean per-shape accuracy (confusions normalised by each shape's labelled area,
/// then summed). Labels are compared by value across shapes: a family-consistent labelling
/// must use the same ids for the same part in every shape.
/// \throws InvalidInput as `segmentation_accuracy`, naming the shape; or on an empty family.
FamilyAccuracy family_accuracy(const std::vector<LabelledShape>& shapes);

}  // namespace cosk
