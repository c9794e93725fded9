#include <cosk/core/errors.h>
#include <cosk/family/compute_affinities.h>

#include "family/detail/emd.h"
#include "family/detail/huge_pages.h"

#include <nanoflann.hpp>
#include <tbb/blocked_range.h>
#include <cosk/core/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace cosk {
namespace {

// Row-major `m x bins` block of scaled cumulative histograms of one descriptor, read by nanoflann.
struct CumulativeBlock {
  std::vector<double> data;
  int rows = 0;
  int bins = 0;

  [[nodiscard]] size_t kdtree_get_point_count() const { return static_cast<size_t>(rows); }
  [[nodiscard]] double kdtree_get_pt(size_t idx, size_t dim) const {
    return data[idx * static_cast<size_t>(bins) + dim];
  }
  template <class BBox>
  bool kdtree_get_bbox(BBox& /*bb*/) const {
    return false;
  }
  [[nodiscard]] const double* row(int r) const {
    return data.data() + static_cast<size_t>(r) * static_cast<size_t>(bins);
  }
};

void check_input(const Eigen::MatrixXd& H, const AffinityParams& params) {
  if (H.rows() < 2)
    throw InvalidInput("compute_affinities: need at least 2 edges, got " +
                       std::to_string(H.rows()));
  if (H.cols() == 0 || H.cols() % descriptor_count != 0)
    throw InvalidInput("compute_affinities: " + std::to_string(H.cols()) +
                       " histogram columns is not a positive multiple of 5");
  if (params.dense_max_rows < 0 || params.neighbours < 1 || params.local_neighbour < 1)
    throw InvalidInput("compute_affinities: dense_max_rows must be >= 0, neighbours and "
                       "local_neighbour >= 1");
  const Eigen::Index bins = H.cols() / descriptor_count;
  for (Eigen::Index r = 0; r < H.rows(); ++r) {
    for (int k = 0; k < descriptor_count; ++k) {
      double sum = 0.0;
      for (Eigen::Index b = 0; b < bins; ++b) {
        const double v = H(r, k * bins + b);
        if (!std::isfinite(v) || v < 0.0)
          throw InvalidInput("compute_affinities: row " + std::to_string(r) + ", descriptor " +
                             descriptor_names[k] + ": negative or non-finite histogram value");
        sum += v;
      }
      if (std::abs(sum - 1.0) > 1e-6)
        throw InvalidInput("compute_affinities: row " + std::to_string(r) + ", descriptor " +
                           descriptor_names[k] + ": histogram sums to " + std::to_string(sum) +
                           ", not 1 (empty edges must be left out)");
    }
  }
}

// Mean of |x_a - x_b| summed over the block's columns, over all pairs a < b: exact, by sorting.
// Columns are sorted a few at a time in parallel; the sum runs over them in column order, so the
// result does not depend on the thread count.
double mean_pairwise_l1(const CumulativeBlock& block) {
  constexpr int batch = 8;  // columns sorted at once (scratch: batch x m doubles)
  const size_t m = static_cast<size_t>(block.rows);
  const size_t bins = static_cast<size_t>(block.bins);
  std::vector<double> columns(static_cast<size_t>(std::min(batch, block.bins)) * m);
  double total = 0.0;
  for (int j0 = 0; j0 < block.bins; j0 += batch) {
    const int count = std::min(batch, block.bins - j0);
    cosk::parallel_for(0, count, [&](int t) {
      double* column = columns.data() + static_cast<size_t>(t) * m;
      for (size_t r = 0; r < m; ++r) column[r] = block.data[r * bins + static_cast<size_t>(j0 + t)];
      std::sort(column, column + m);
    });
    for (int t = 0; t < count; ++t)
      for (size_t i = 0; i < m; ++i)
        total += columns[static_cast<size_t>(t) * m + i] *
                 (2.0 * static_cast<double>(i) - static_cast<double>(m - 1));
  }
  return total / (0.5 * static_cast<double>(m) * static_cast<double>(m - 1));
}

// 1 / (2 sigma^2), or 0 when sigma = 0 (then every distance is 0 and the kernel is 1).
double kernel_scale(double sigma) { return sigma > 1e-12 ? 1.0 / (2.0 * sigma * sigma) : 0.0; }

// exp(-d^2 / (sa sb)); rows whose sigma is 0 (duplicates) count as infinitely close to equals.
double local_scaling_weight(double d, double sa, double sb) {
  const double denom = sa * sb;
  if (denom > 1e-300) return std::exp(-d * d / denom);
  return d > 0.0 ? 0.0 : 1.0;
}

// The kernel's exponent argument for distance d (times the scale gives -log w).
double kernel_power(double d, AffinityKernel kernel) {
  return kernel == AffinityKernel::squared ? d * d : d;
}

// W(i, j) = W(j, i) below the diagonal, in tiles: a plain transpose reads one cache line per
// entry (column stride m). Every entry is written by one task, so any thread count gives the
// same matrix.
void mirror_upper_to_lower(Eigen::MatrixXd& W) {
  constexpr int tile = 64;
  const int m = static_cast<int>(W.rows());
  const int tiles = (m + tile - 1) / tile;
  cosk::parallel_for(tbb::blocked_range<int>(0, tiles), [&](const tbb::blocked_range<int>& range) {
    for (int jt = range.begin(); jt < range.end(); ++jt) {
      const int j0 = jt * tile, j1 = std::min(m, j0 + tile);
      for (int i0 = j0; i0 < m; i0 += tile) {
        const int i1 = std::min(m, i0 + tile);
        for (int j = j0; j < j1; ++j)
          for (int i = std::max(i0, j + 1); i < i1; ++i) W(i, j) = W(j, i);
      }
    }
  });
}

Eigen::MatrixXd dense_affinity(const CumulativeBlock& block, double scale, AffinityKernel kernel,
                               int local_neighbour) {
  const int m = block.rows;
  Eigen::MatrixXd W(m, m);  // every entry is written below
  detail::advise_huge_pages(W.data(), static_cast<size_t>(W.size()) * sizeof(double));
  // Column a (contiguous) gets entry (b, a) for b < a, each computed once and independently of
  // the thread count; the upper triangle is then mirrored, so W is exactly symmetric. The
  // global kernels are applied right away (half the exp calls of weighting both triangles);
  // local scaling needs every distance first.
  const bool weight_now = kernel != AffinityKernel::local_scaling;
  cosk::parallel_for(tbb::blocked_range<int>(0, m, 16), [&](const tbb::blocked_range<int>& range) {
    for (int a = range.begin(); a < range.end(); ++a) {
      const double* ca = block.row(a);
      double* col = W.col(a).data();
      for (int b = 0; b < a; ++b) {
        const double d = detail::emd_from_cumulative(ca, block.row(b), block.bins);
        col[b] = weight_now ? std::exp(-kernel_power(d, kernel) * scale) : d;
      }
      col[a] = 0.0;
    }
  });
  mirror_upper_to_lower(W);
  if (weight_now) return W;
  // local scaling. sigma_a: distance to the local_neighbour-th nearest other row (column a,
  // diagonal skipped)
  const int k = std::min(local_neighbour, m - 1);
  Eigen::VectorXd local(m);
  cosk::parallel_for(tbb::blocked_range<int>(0, m, 16), [&](const tbb::blocked_range<int>& range) {
    std::vector<double> d(static_cast<size_t>(m) - 1);
    for (int a = range.begin(); a < range.end(); ++a) {
      size_t j = 0;
      for (int b = 0; b < m; ++b)
        if (b != a) d[j++] = W(b, a);
      std::nth_element(d.begin(), d.begin() + (k - 1), d.end());
      local(a) = d[static_cast<size_t>(k - 1)];
    }
  });
  cosk::parallel_for(tbb::blocked_range<int>(0, m, 16), [&](const tbb::blocked_range<int>& range) {
    for (int a = range.begin(); a < range.end(); ++a)
      for (int b = 0; b < m; ++b)
        W(b, a) = b == a ? 0.0 : local_scaling_weight(W(b, a), local(a), local(b));
  });
  return W;
}

Eigen::SparseMatrix<double, Eigen::RowMajor> knn_affinity(const CumulativeBlock& block,
                                                          double scale, int neighbours,
                                                          AffinityKernel kernel,
                                                          int local_neighbour) {
  using Tree = nanoflann::KDTreeSingleIndexAdaptor<
      nanoflann::L1_Adaptor<double, CumulativeBlock, double, uint32_t>, CumulativeBlock, -1,
      uint32_t>;
  const int m = block.rows;
  const int k = std::min(neighbours, m - 1);
  const Tree tree(block.bins, block, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  // neighbour lists per row, filled independently per row
  std::vector<uint32_t> nn(static_cast<size_t>(m) * static_cast<size_t>(k));
  std::vector<double> local(static_cast<size_t>(m), 0.0);  // local_scaling sigma per row
  const int kl = std::min(local_neighbour, k);
  cosk::parallel_for(tbb::blocked_range<int>(0, m), [&](const tbb::blocked_range<int>& range) {
    std::vector<uint32_t> idx(static_cast<size_t>(k) + 1);
    std::vector<double> dist(static_cast<size_t>(k) + 1);
    for (int a = range.begin(); a < range.end(); ++a) {
      const size_t found = tree.knnSearch(block.row(a), static_cast<size_t>(k) + 1, idx.data(),
                                          dist.data());
      int written = 0;
      for (size_t i = 0; i < found && written < k; ++i) {
        if (static_cast<int>(idx[i]) == a) continue;
        if (written == kl - 1) local[static_cast<size_t>(a)] = dist[i];
        nn[static_cast<size_t>(a) * static_cast<size_t>(k) + static_cast<size_t>(written++)] =
            idx[i];
      }
      // the query itself may be missing (duplicates at distance 0): take the last one found
      for (; written < k; ++written)
        nn[static_cast<size_t>(a) * static_cast<size_t>(k) + static_cast<size_t>(written)] =
            idx[found - 1];
    }
  });
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(nn.size() * 2);
  for (int a = 0; a < m; ++a) {
    for (int i = 0; i < k; ++i) {
      const int b = static_cast<int>(nn[static_cast<size_t>(a) * static_cast<size_t>(k) +
                                        static_cast<size_t>(i)]);
      if (b == a) continue;
      const double d = detail::emd_from_cumulative(block.row(std::min(a, b)),
                                                   block.row(std::max(a, b)), block.bins);
      const double w = kernel == AffinityKernel::local_scaling
                           ? local_scaling_weight(d, local[static_cast<size_t>(a)],
                                                  local[static_cast<size_t>(b)])
                           : std::exp(-kernel_power(d, kernel) * scale);
      triplets.emplace_back(a, b, w);
      triplets.emplace_back(b, a, w);
    }
  }
  Eigen::SparseMatrix<double, Eigen::RowMajor> W(m, m);
  // duplicates (b in kNN(a) and a in kNN(b)) carry the same value: keep one
  W.setFromTriplets(triplets.begin(), triplets.end(), [](double x, double) { return x; });
  W.makeCompressed();
  return W;
}

}  // namespace

Affinities compute_affinities(const Eigen::MatrixXd& histograms, const AffinityParams& params) {
  check_input(histograms, params);
  const int m = static_cast<int>(histograms.rows());
  const int bins = static_cast<int>(histograms.cols() / descriptor_count);

  Affinities out;
  out.rows = m;
  out.is_sparse = m > params.dense_max_rows;
  for (int k = 0; k < descriptor_count; ++k) {
    CumulativeBlock block;
    block.rows = m;
    block.bins = bins;
    block.data.resize(static_cast<size_t>(m) * static_cast<size_t>(bins));
    const double width = 1.0 / static_cast<double>(bins);
    for (int r = 0; r < m; ++r) {
      double acc = 0.0;
      for (int b = 0; b < bins; ++b) {
        acc += histograms(r, k * bins + b);
        block.data[static_cast<size_t>(r) * static_cast<size_t>(bins) + static_cast<size_t>(b)] =
            acc * width;
      }
    }
    out.sigma[k] = mean_pairwise_l1(block);
    const double scale = kernel_scale(params.sigma_scale * out.sigma[k]);
    if (out.is_sparse)
      out.sparse[k] =
          knn_affinity(block, scale, params.neighbours, params.kernel, params.local_neighbour);
    else
      out.dense[k] = dense_affinity(block, scale, params.kernel, params.local_neighbour);
  }
  return out;
}

}  // namespace cosk
