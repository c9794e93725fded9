#pragma once
/// \file
/// The Princeton segmentation benchmark's metrics (Chen, Golovinskiy, Funkhouser, "A benchmark
/// for 3D mesh segmentation", SIGGRAPH 2009) of one segmentation against one or more reference
/// (human) segmentations, averaged over the references like the benchmark. All are
/// dissimilarities: 0 is a perfect match. Segment ids are arbitrary integers; segments need not
/// be connected.

#include <cosk/core/types.h>

#include <vector>

namespace cosk {

struct BenchmarkParams {
  bool area_weighted = true;  ///< weigh faces (and face pairs) by area; false: every face is 1
};

/// The benchmark's scores, each averaged over the reference segmentations.
struct BenchmarkScores {
  double cut_discrepancy = 0.0;  ///< CD: mean distance between cut boundaries (both ways, see
                                 ///< `benchmark_metrics`) / mean distance of the surface to its
                                 ///< centroid; NaN when no reference gives a defined value
  double hamming = 0.0;          ///< HD = (Rm + Rf) / 2
  double hamming_rm = 0.0;       ///< missing rate Rm = D_H(pred => ref) / |S|
  double hamming_rf = 0.0;       ///< false-alarm rate Rf = D_H(ref => pred) / |S|
  double rand_index = 0.0;       ///< 1 - RI (pairs of faces labelled inconsistently)
  double gce = 0.0;              ///< global consistency error (Martin et al. 2001)
  double lce = 0.0;              ///< local consistency error
  int references = 0;            ///< reference segmentations compared with
  int cut_references = 0;        ///< references for which CD was defined
};

/// Scores `segmentation` (`#F` segment ids) against every reference (`#F` ids each) on `mesh`.
/// Cut discrepancy follows the benchmark's definition with graph distances: the cut of a
/// segmentation is the set of mesh edges between faces of different segments;
/// DCD(A => B) is the length-weighted mean, over A's cut edges, of the shortest-path distance
/// along mesh edges (Dijkstra) from the edge's end points to B's cut vertices;
/// CD = (DCD(A => B) + DCD(B => A)) / avg radius. CD is 0 when neither has a cut and undefined
/// (skipped) when exactly one has none.
/// \throws InvalidInput on size mismatch, no reference, or an empty mesh.
BenchmarkScores benchmark_metrics(const Mesh& mesh, const Eigen::VectorXi& segmentation,
                                  const std::vector<Eigen::VectorXi>& references,
                                  const BenchmarkParams& params = {});

}  // namespace cosk
