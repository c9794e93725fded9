#pragma once
/// \file
/// Per skeleton edge, area-weighted histograms of the per-face descriptors.

#include <cosk/core/types.h>

#include <string>

namespace cosk {

/// Parameters of `edge_histograms`.
struct HistogramParams {
  int bins = 50;           ///< bins per descriptor over [0, 1] (count)
  /// Branch context beta in [0, 1]: each edge's histogram becomes (1 - beta) x its own + beta x
  /// that of its whole skeleton branch (`skeleton_branches`), so the edges of one limb look
  /// alike even where a descriptor drifts along it. 0 = the paper's per-edge histograms.
  double branch_context = 0.0;
  std::string name = {};   ///< shape name used in error messages
};

/// Skeleton-edge descriptors of the paper (Sec. 4, "Skeleton description"): for every skeleton
/// edge and each of the five descriptors, the normalised histogram of the descriptor over the
/// faces the feature transform maps to that edge, each face weighted by its area.
///
/// Value `v` in [0, 1] falls in bin `min(floor(v * bins), bins - 1)` (so 1 is in the last bin).
/// Every block of `bins` columns sums to 1; when the faces of an edge all have zero area they
/// count equally. An edge without faces has all-zero rows and `empty[e] = true`.
///
/// \param mesh the mesh the descriptors and feature transform refer to
/// \param skeleton its skeleton, `face_to_edge` (`#F`, values in [0, #E)) filled
/// \param descriptors `#F x 5` normalised descriptors, values in [0, 1]
/// \return `#E x (5 * bins)` histograms, the `#E` empty flags, the `#E`
///         `edge_tip_distance` of the skeleton and its number of independent cycles
/// \throws InvalidInput on mismatched sizes, an unmapped face, a value outside [0, 1] or NaN,
///         bins outside [1, 10000], or a skeleton edge that is a self-loop or names a missing node
EdgeHistograms edge_histograms(const Mesh& mesh, const Skeleton& skeleton,
                               const FaceDescriptors& descriptors,
                               const HistogramParams& params = {});

}  // namespace cosk
