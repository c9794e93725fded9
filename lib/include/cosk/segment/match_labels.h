#pragma once
/// \file
/// Best one-to-one matching of predicted to true labels: a maximum-weight assignment solved by
/// the Hungarian algorithm (Kuhn 1955; Munkres 1957; O(n^3) shortest-augmenting-path form).

#include <Eigen/Core>

#include <vector>

namespace cosk {

/// An assignment of rows (predicted labels) to columns (true labels).
struct LabelMatching {
  std::vector<int> row_to_col;  ///< `#rows`: matched column, or -1 when #rows > #cols
  std::vector<int> col_to_row;  ///< `#cols`: matched row, or -1 when #cols > #rows
  double total = 0.0;           ///< sum of the matched scores
};

/// Maximum-weight one-to-one matching on a rectangular `#rows x #cols` score matrix: every row
/// is matched to a distinct column when rows <= cols (and vice versa). Ties are broken
/// deterministically.
/// \param score `#rows x #cols` finite scores (e.g. area of faces with predicted label r and
///        true label c)
/// \throws InvalidInput on a non-finite score.
LabelMatching match_labels(const Eigen::MatrixXd& score);

}  // namespace cosk
