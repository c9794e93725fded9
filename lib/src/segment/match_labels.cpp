#include <cosk/segment/match_labels.h>

#include <cosk/core/errors.h>

#include <algorithm>
#include <limits>

namespace cosk {

LabelMatching match_labels(const Eigen::MatrixXd& score) {
  if (!score.allFinite()) throw InvalidInput("match_labels: non-finite score");
  const auto rows = static_cast<int>(score.rows()), cols = static_cast<int>(score.cols());
  LabelMatching matching;
  matching.row_to_col.assign(static_cast<size_t>(rows), -1);
  matching.col_to_row.assign(static_cast<size_t>(cols), -1);
  if (rows == 0 || cols == 0) return matching;

  // Square cost matrix (minimisation), padded with zero-score dummies.
  const int n = std::max(rows, cols);
  const double top = score.maxCoeff();
  Eigen::MatrixXd cost = Eigen::MatrixXd::Constant(n, n, top);
  cost.topLeftCorner(rows, cols) = (top - score.array()).matrix();

  // Shortest augmenting paths with potentials u (rows) and v (columns); 1-based, column 0 is
  // the virtual start.
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(static_cast<size_t>(n + 1), 0.0), v(static_cast<size_t>(n + 1), 0.0);
  std::vector<int> p(static_cast<size_t>(n + 1), 0), way(static_cast<size_t>(n + 1), 0);
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::vector<double> minv(static_cast<size_t>(n + 1), inf);
    std::vector<bool> used(static_cast<size_t>(n + 1), false);
    do {
      used[static_cast<size_t>(j0)] = true;
      const int i0 = p[static_cast<size_t>(j0)];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= n; ++j) {
        if (used[static_cast<size_t>(j)]) continue;
        const double cur = cost(i0 - 1, j - 1) - u[static_cast<size_t>(i0)] -
                           v[static_cast<size_t>(j)];
        if (cur < minv[static_cast<size_t>(j)]) {
          minv[static_cast<size_t>(j)] = cur;
          way[static_cast<size_t>(j)] = j0;
        }
        if (minv[static_cast<size_t>(j)] < delta) {
          delta = minv[static_cast<size_t>(j)];
          j1 = j;
        }
      }
      for (int j = 0; j <= n; ++j) {
        if (used[static_cast<size_t>(j)]) {
          u[static_cast<size_t>(p[static_cast<size_t>(j)])] += delta;
          v[static_cast<size_t>(j)] -= delta;
        } else {
          minv[static_cast<size_t>(j)] -= delta;
        }
      }
      j0 = j1;
    } while (p[static_cast<size_t>(j0)] != 0);
    do {
      const int j1 = way[static_cast<size_t>(j0)];
      p[static_cast<size_t>(j0)] = p[static_cast<size_t>(j1)];
      j0 = j1;
    } while (j0 != 0);
  }
  for (int j = 1; j <= n; ++j) {
    const int i = p[static_cast<size_t>(j)] - 1, c = j - 1;
    if (i < rows && c < cols) {
      matching.row_to_col[static_cast<size_t>(i)] = c;
      matching.col_to_row[static_cast<size_t>(c)] = i;
    }
  }
  for (int r = 0; r < rows; ++r)
    if (const int c = matching.row_to_col[static_cast<size_t>(r)]; c >= 0)
      matching.total += score(r, c);
  return matching;
}

}  // namespace cosk
